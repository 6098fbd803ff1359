#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_chain.hpp"

namespace rigforge {

// How an armature moves several chains towards their targets at once.
enum class ArmatureMode {
  kSequential,   // each chain by its own solver, in the solve order, repeated while chains share joints
  kMultiFabrik,  // FABRIK on the tree of all chains, weighted centroids at sub-bases (Aristidou et al. 2016)
  kJacobian,     // one damped least-squares Jacobian over every chain, optional null-space pull to a pose
  kPriority,     // priority levels in turn (spine first), joints of earlier levels held fixed (Hecker 2008)
};

// The names used in armature files and on the command line: "sequential", "multi-fabrik", "jacobian",
// "priority".
const char* toString(ArmatureMode mode);
std::optional<ArmatureMode> parseArmatureMode(std::string_view name);
std::span<const ArmatureMode> allArmatureModes();

// One chain of an armature with its place among the others: chains of a lower priority level are solved
// first in kPriority mode (0 for the spine, 1 for the limbs); other modes ignore it.
struct ArmatureChain {
  IkChain chain;
  int priority = 0;  // ≥ 0, lower first
};

// Tuning of the armature modes themselves (each chain's own solver keeps its IkChain::settings).
struct ArmatureSettings {
  int passes = 4;              // kSequential/kPriority: passes over the chains when they share joints, ≥ 1
  double damping = 0.1;        // kJacobian: λ of the damped least squares, metres, > 0
  double maxStepAngle = 0.3;   // kJacobian: largest rotation of one joint per iteration, radians, > 0
  double nullSpaceGain = 0.0;  // kJacobian: strength of the pull towards the reference pose, [0, 1]
};

// A set of IK chains on one skeleton solved together: the retargeting clean-up and the editor's multi-handle
// drag both use one. Chains may share joints (a spine chain and two arm chains from the chest) and form a
// tree; `order` lists chain indices in the user's solve order (empty: declaration order).
struct IkArmature {
  std::string name;
  std::vector<ArmatureChain> chains;
  std::vector<int> order;  // indices into `chains`, each once; empty = 0, 1, 2, …
  ArmatureMode mode = ArmatureMode::kSequential;
  ArmatureSettings settings;
};

// Checks an armature against a skeleton: every chain valid (validateChain) with a unique non-empty name, a
// priority ≥ 0, `order` a permutation of the chain indices (or empty), settings in range. Errors name the
// chain ("chains/2") or the setting.
Status validateArmature(const Skeleton& skeleton, const IkArmature& armature);

// The solve order actually used: `armature.order`, or the declaration order when it is empty.
std::vector<int> solveOrder(const IkArmature& armature);

}  // namespace rigforge
