#pragma once

#include <array>
#include <string>
#include <vector>

#include "chain_state.hpp"
#include "ik_test_chains.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "solver_families.hpp"
#include "support/test_math.hpp"

// Helpers shared by the Jacobian-family tests: the four kinds, a solver bound to a chain, and measurements
// of a solved pose taken independently of the solver (through forward kinematics or a fresh ChainState).
namespace rigforge::testing {

inline constexpr std::array<SolverKind, 4> kJacobianKinds = {
    SolverKind::kJacobianTranspose, SolverKind::kPseudoInverse, SolverKind::kDampedLeastSquares,
    SolverKind::kSelectivelyDamped};

inline std::string kindName(SolverKind kind) {
  std::string name(toString(kind));
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

// A solver of `kind` bound to `chain`; fails the test when binding fails.
inline std::unique_ptr<ChainSolver> boundSolver(SolverKind kind, const Skeleton& skeleton,
                                                const IkChain& chain, const SolverSettings& settings = {}) {
  std::unique_ptr<ChainSolver> solver = createJacobianSolver(kind, settings);
  if (solver == nullptr) return nullptr;
  if (!solver->bind(skeleton, chain)) return nullptr;
  return solver;
}

// Model-space positions of the chain's joints in `pose`, by forward kinematics.
inline std::vector<Vec3> chainPositions(const Skeleton& skeleton, const IkChain& chain, const Pose& pose) {
  const std::vector<Vec3> all = computeJointPositions(skeleton, pose);
  std::vector<Vec3> out;
  for (int joint : chain.joints) out.push_back(all[joint]);
  return out;
}

// The chain's reach in `pose` (sum of bone lengths).
inline double chainReach(const Skeleton& skeleton, const IkChain& chain, const Pose& pose) {
  const std::vector<Vec3> p = chainPositions(skeleton, chain, pose);
  double reach = 0.0;
  for (size_t i = 0; i + 1 < p.size(); ++i) reach += (p[i + 1] - p[i]).norm();
  return reach;
}

// The largest limit violation of `pose`, measured by a fresh ChainState, radians.
inline double violationOf(const Skeleton& skeleton, const IkChain& chain, const Pose& pose) {
  ChainState state;
  if (!state.bind(skeleton, chain)) return 1e9;
  state.load(pose);
  return state.maxConstraintViolation();
}

// The effector's model-space orientation in `pose` (the product of the rotations along the hierarchy).
inline Quat effectorOrientation(const Skeleton& skeleton, const IkChain& chain, const Pose& pose) {
  Quat q = Quat::Identity();
  std::vector<int> path;
  for (int joint = chain.joints.back(); joint != kNoParent; joint = skeleton.parents[joint])
    path.push_back(joint);
  for (auto it = path.rbegin(); it != path.rend(); ++it) q = q * pose.local[*it].rotation;
  return q.normalized();
}

}  // namespace rigforge::testing
