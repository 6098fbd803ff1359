// libFuzzer target for the rigger config reader (`rigforge rig --config`): any bytes give a list of external
// riggers or an Error, never a crash or a sanitizer report. Nothing is run: only the document is read.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "rigforge/rig/external_rigger.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto riggers = rigforge::parseRiggerConfig(text, "fuzz.json");
  if (!riggers.ok()) return 0;
  for (const rigforge::ExternalRiggerConfig& rigger : *riggers) {
    if (rigger.name.empty() || rigger.command.empty() || !std::isfinite(rigger.timeoutSeconds))
      __builtin_trap();
  }
  return 0;
}
