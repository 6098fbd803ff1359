#include "rigforge/rig/rigger_choice.hpp"

#include "rigforge/rig/external_rigger.hpp"
#include "rigforge/rig/native_rigger.hpp"

namespace rigforge {

Result<std::unique_ptr<AutoRigger>> makeRigger(const std::string& name, const std::string& configPath,
                                               const HumanoidFitOptions& fit) {
  if (name == "native") return std::unique_ptr<AutoRigger>(std::make_unique<NativeHumanoidRigger>(fit));
  if (configPath.empty()) {
    return makeError(ErrorCode::kUsage,
                     "rigger " + name + ": expected a config file naming the external riggers, found none");
  }
  Result<std::vector<ExternalRiggerConfig>> riggers = loadRiggerConfig(configPath);
  if (!riggers) return riggers.error();
  std::string known = "native";
  for (const ExternalRiggerConfig& config : *riggers) {
    if (config.name == name) return std::unique_ptr<AutoRigger>(std::make_unique<ExternalRigger>(config));
    known += ", " + config.name;
  }
  return makeError(ErrorCode::kUsage, "rigger: expected one of " + known + ", found '" + name + "'",
                   configPath);
}

}  // namespace rigforge
