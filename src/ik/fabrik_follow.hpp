#pragma once

#include <Eigen/Geometry>
#include <span>

#include "chain_state.hpp"
#include "rigforge/ik/ik_target.hpp"
#include "rigforge/ik/solve_types.hpp"

// Steps shared by the heuristic solvers (CCD, FABRIK, two-bone, hybrid): turning a chain so that it follows
// model-space joint positions, the straight pose for an unreachable target, limits and the stopping test.
namespace rigforge::heuristic {

// Projects every joint of a loaded `state` onto its limits and updates the frames (nothing when the chain has
// no constraints), so that a solve starting from a pose outside the limits still ends inside them.
void enforceLimits(ChainState& state);

// True when the effector of `state` is within the tolerances of `parameters` of `target`.
bool targetMet(const ChainState& state, const IkTarget& target, const SolveParameters& parameters);

// Rotates joints 0..n-2 of `state` so that each bone points from its joint's new position towards
// points[i + 1] (one model-space point per chain joint, metres; points[0] is ignored, the root stays). Each
// joint's model orientation turns by the shortest rotation from its old bone direction to the new one, so it
// keeps its twist, and is projected onto its limits right after, before its children are placed. The
// effector takes the target's orientation when it has one (within its limits) and otherwise keeps its local
// rotation. Updates the frames. Does not allocate.
void followPoints(ChainState& state, std::span<const Eigen::Vector3d> points, const IkTarget& target);

// Fills `points` (one per chain joint) with the chain stretched straight from its root towards `goal`: the
// answer to an unreachable target. Bones keep their lengths; a goal on the root keeps the current direction
// of the chain.
void straightPoints(const ChainState& state, const Eigen::Vector3d& goal, std::span<Eigen::Vector3d> points);

// Turns the effector joint of `state` to the model-space `orientation`, projects it onto its limits and
// updates its frame.
void orientEffector(ChainState& state, const Eigen::Quaterniond& orientation);

}  // namespace rigforge::heuristic
