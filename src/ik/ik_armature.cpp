#include "rigforge/ik/ik_armature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>

namespace rigforge {
namespace {

constexpr std::array<ArmatureMode, 4> kModes = {ArmatureMode::kSequential, ArmatureMode::kMultiFabrik,
                                                ArmatureMode::kJacobian, ArmatureMode::kPriority};

Status settingError(const std::string& key, const std::string& message) {
  return makeError(ErrorCode::kUsage, message, {}, "settings/" + key);
}

}  // namespace

const char* toString(ArmatureMode mode) {
  switch (mode) {
    case ArmatureMode::kSequential:
      return "sequential";
    case ArmatureMode::kMultiFabrik:
      return "multi-fabrik";
    case ArmatureMode::kJacobian:
      return "jacobian";
    case ArmatureMode::kPriority:
      return "priority";
  }
  return "sequential";
}

std::optional<ArmatureMode> parseArmatureMode(std::string_view name) {
  for (const ArmatureMode mode : kModes) {
    if (toString(mode) == name) return mode;
  }
  return std::nullopt;
}

std::span<const ArmatureMode> allArmatureModes() { return kModes; }

Status validateArmature(const Skeleton& skeleton, const IkArmature& armature) {
  if (armature.chains.empty()) {
    return makeError(ErrorCode::kUsage, "expected at least one chain, found none", skeleton.name, "chains");
  }
  std::set<std::string> names;
  for (size_t c = 0; c < armature.chains.size(); ++c) {
    const ArmatureChain& entry = armature.chains[c];
    const std::string place = "chains/" + std::to_string(c);
    if (entry.chain.name.empty()) {
      return makeError(ErrorCode::kUsage, "expected a chain name, found an empty one", skeleton.name,
                       place + "/name");
    }
    if (!names.insert(entry.chain.name).second) {
      return makeError(ErrorCode::kUsage,
                       "expected unique chain names, found \"" + entry.chain.name + "\" twice", skeleton.name,
                       place + "/name");
    }
    if (entry.priority < 0) {
      return makeError(ErrorCode::kUsage, "expected a priority ≥ 0, found " + std::to_string(entry.priority),
                       skeleton.name, place + "/priority");
    }
    if (Status status = validateChain(skeleton, entry.chain); !status) {
      Error error = status.error();
      error.location = place + ": " + error.location;
      return error;
    }
  }
  if (!armature.order.empty()) {
    std::vector<int> sorted = armature.order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> expected(armature.chains.size());
    std::iota(expected.begin(), expected.end(), 0);
    if (sorted != expected) {
      return makeError(ErrorCode::kUsage,
                       "expected the solve order to list each of the " +
                           std::to_string(armature.chains.size()) + " chains once, found " +
                           std::to_string(armature.order.size()) + " entries",
                       skeleton.name, "order");
    }
  }
  const ArmatureSettings& settings = armature.settings;
  if (settings.passes < 1 || settings.passes > 1000) {
    return settingError("passes", "expected passes in [1, 1000], found " + std::to_string(settings.passes));
  }
  if (!std::isfinite(settings.damping) || settings.damping <= 0.0) {
    return settingError("damping", "expected a damping > 0, found " + std::to_string(settings.damping));
  }
  if (!std::isfinite(settings.maxStepAngle) || settings.maxStepAngle <= 0.0) {
    return settingError("maxStepAngle",
                        "expected a step angle > 0 radians, found " + std::to_string(settings.maxStepAngle));
  }
  if (!std::isfinite(settings.nullSpaceGain) || settings.nullSpaceGain < 0.0 ||
      settings.nullSpaceGain > 1.0) {
    return settingError("nullSpaceGain",
                        "expected a gain in [0, 1], found " + std::to_string(settings.nullSpaceGain));
  }
  return {};
}

std::vector<int> solveOrder(const IkArmature& armature) {
  if (!armature.order.empty()) return armature.order;
  std::vector<int> order(armature.chains.size());
  std::iota(order.begin(), order.end(), 0);
  return order;
}

}  // namespace rigforge
