#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/joint_constraint.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/ik/solver_settings.hpp"

namespace rigforge {

// An unbranched run of joints from a chain root to an end effector, with the solver that moves it, that
// solver's settings, the chain's weight among several chains and the limits of its joints. Solvers rotate
// the chain's joints only; the root's parent frame and everything outside the chain stay as they are.
struct IkChain {
  std::string name;
  std::vector<int>
      joints;  // skeleton indices, root first, effector last; each joint is the parent of the next
  SolverKind solver = SolverKind::kFabrik;
  SolverSettings settings;
  float weight = 1.0f;                       // importance against other chains, ≥ 0
  std::vector<JointConstraint> constraints;  // limits on joints of this chain (any order, several per joint)
};

// The chain from `rootName` down to `effectorName` (the effector must be a descendant of the root, or the
// root itself for a one-joint chain). Errors name the joint that is missing or not below the root.
Result<IkChain> makeChain(const Skeleton& skeleton, std::string_view rootName, std::string_view effectorName);

// Checks a chain against a skeleton: at least one joint, every index valid, each joint the parent of the next
// (a chain given in the wrong order or with a branch is rejected, naming the pair), every constraint valid
// and on a joint of the chain, a finite non-negative weight.
Status validateChain(const Skeleton& skeleton, const IkChain& chain);

}  // namespace rigforge
