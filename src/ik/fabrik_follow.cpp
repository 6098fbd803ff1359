#include "fabrik_follow.hpp"

#include "ccd_turn.hpp"

namespace rigforge::heuristic {

using Eigen::Quaterniond;
using Eigen::Vector3d;

void enforceLimits(ChainState& state) {
  if (!state.hasConstraints()) return;
  for (int i = 0; i < state.size(); ++i) state.applyConstraints(i);
  state.updateFrom(0);
}

bool targetMet(const ChainState& state, const IkTarget& target, const SolveParameters& parameters) {
  if ((state.effectorPosition() - target.position.cast<double>()).norm() > parameters.tolerance) return false;
  return !target.orientation || state.effectorRotation().angularDistance(
                                    target.orientation->cast<double>()) <= parameters.orientationTolerance;
}

void followPoints(ChainState& state, std::span<const Vector3d> points, const IkTarget& target) {
  const int n = state.size();
  Quaterniond parentNew = state.parentWorldRotation(0);
  Vector3d placed = state.position(0);
  for (int i = 0; i + 1 < n; ++i) {
    const Quaterniond& oldWorld = state.worldRotation(i);
    const Vector3d oldBone = state.position(i + 1) - state.position(i);
    const Quaterniond turn = limitedTurn(oldBone, points[i + 1] - placed);
    state.setLocalRotation(i, parentNew.conjugate() * turn * oldWorld);
    if (state.constraints(i).empty()) {
      // Unlimited, the joint's new orientation is the turn applied to its old one.
      placed += turn * oldBone;
      parentNew = parentNew * state.localRotation(i);
      continue;
    }
    state.applyConstraints(i);
    const Quaterniond newWorld = parentNew * state.localRotation(i);
    placed += (newWorld * oldWorld.conjugate()) * oldBone;
    parentNew = newWorld;
  }
  if (target.orientation) {
    state.setLocalRotation(n - 1, parentNew.conjugate() * target.orientation->cast<double>());
  }
  state.applyConstraints(n - 1);
  state.updateFrom(0);
}

void straightPoints(const ChainState& state, const Vector3d& goal, std::span<Vector3d> points) {
  const int n = state.size();
  const Vector3d root = state.position(0);
  Vector3d direction = goal - root;
  if (direction.norm() < kTinyLength) direction = state.effectorPosition() - root;
  if (direction.norm() < kTinyLength) direction = state.worldRotation(0) * state.boneAxis(0);
  direction.normalize();
  points[0] = root;
  for (int i = 0; i + 1 < n; ++i) points[i + 1] = points[i] + state.boneLength(i) * direction;
}

void orientEffector(ChainState& state, const Quaterniond& orientation) {
  const int e = state.effector();
  state.setLocalRotation(e, state.parentWorldRotation(e).conjugate() * orientation);
  state.applyConstraints(e);
  state.updateFrom(e);
}

}  // namespace rigforge::heuristic
