// libFuzzer target for the chain-map JSON reader: any bytes give a ChainMap or an Error, never a crash or a
// sanitizer report. A map that parses is written back and must parse again to the same number of pairs.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rigforge/armature/chain_map_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  const rigforge::Result<rigforge::ChainMap> map = rigforge::parseChainMap(text, "fuzz.json", &warnings);
  if (!map.ok()) return 0;
  const rigforge::Result<rigforge::ChainMap> back =
      rigforge::parseChainMap(rigforge::chainMapToJson(*map), "fuzz-back.json");
  if (!back.ok() || back->pairs.size() != map->pairs.size()) __builtin_trap();
  return 0;
}
