// libFuzzer target for the chain-map JSON reader: any bytes give a ChainMap or an Error, never a crash or a
// sanitizer report. A map that parses is written back and must parse again to the same number of pairs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rigforge/armature/chain_map_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const rigforge::Result<rigforge::ChainMapFile> map = rigforge::parseChainMap(text, "fuzz.json");
  if (!map.ok()) return 0;
  const rigforge::Result<std::string> written = rigforge::chainMapToText(map->map);
  if (!written.ok()) __builtin_trap();
  const rigforge::Result<rigforge::ChainMapFile> back = rigforge::parseChainMap(*written, "fuzz-back.json");
  if (!back.ok() || back->map.pairs.size() != map->map.pairs.size()) __builtin_trap();
  return 0;
}
