#pragma once

// The rigger a user names: `rigforge rig --rigger`, a batch's rig jobs.

#include <memory>
#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/rig/auto_rigger.hpp"
#include "rigforge/rig/humanoid_fitter.hpp"

namespace rigforge {

// "native" is RigForge's humanoid fitter with `fit`; any other name is an external rigger listed in the
// config file at `configPath` (loadRiggerConfig). Errors (kUsage): another name without a config file, or a
// name the config does not list (the message lists the names it has).
Result<std::unique_ptr<AutoRigger>> makeRigger(const std::string& name, const std::string& configPath,
                                               const HumanoidFitOptions& fit = {});

}  // namespace rigforge
