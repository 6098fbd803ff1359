#include <algorithm>
#include <cmath>
#include <string>

#include "ccd_turn.hpp"
#include "chain_state.hpp"
#include "fabrik_follow.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "solver_families.hpp"

namespace rigforge {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// Analytic passes at most: one suffices when the frames follow the rotations rigidly; more only help when
// limits or non-uniform scales move the joints away from the analytic answer.
constexpr int kMaxPasses = 4;

// The analytic two-bone solution (law of cosines) for a root, middle and effector joint: the distance from
// the root to the target fixes the angle at the root, the bend plane is spanned by the root–target line and
// a bend direction (towards settings.poleVector, a model-space point, when it is non-zero; otherwise the
// current bend of the middle joint, or a direction across the middle bone when the chain is straight). Near
// full extension the reached distance eases out exponentially over settings.softReach × reach (soft IK), so
// the middle joint does not snap straight. The root and middle joints turn by shortest rotations (keeping
// their twist) and are projected onto their limits; an orientation target sets the effector's rotation.
class TwoBoneSolver final : public ChainSolver {
 public:
  explicit TwoBoneSolver(const SolverSettings& settings)
      : pole_(settings.poleVector.cast<double>()),
        usePole_(settings.poleVector.squaredNorm() > 0.0f),
        softReach_(std::clamp(settings.softReach, 0.0, 0.5)) {}

  SolverKind kind() const override { return SolverKind::kTwoBone; }

  Status bind(const Skeleton& skeleton, const IkChain& chain) override {
    if (Status status = state_.bind(skeleton, chain); !status) return status;
    if (chain.joints.size() != 3) {
      state_ = ChainState();
      return makeError(
          ErrorCode::kUsage,
          "expected a chain of 3 joints (root, middle, effector) for the two-bone solver, found " +
              std::to_string(chain.joints.size()),
          skeleton.name, "chain " + chain.name);
    }
    return {};
  }

  Result<SolveResult> solve(Pose& pose, const IkTarget& target, const SolveParameters& parameters) override {
    if (Status status = state_.checkInputs(pose, target); !status) return status.error();
    state_.load(pose);
    heuristic::enforceLimits(state_);
    int iterations = 0;
    double previous = state_.weightedError(target);
    while (iterations < parameters.maxIterations && !heuristic::targetMet(state_, target, parameters)) {
      ++iterations;
      const Vector3d aimed = pass(target);
      const bool rigid = (state_.effectorPosition() - aimed).norm() < 1e-9 * (1.0 + state_.reach());
      const double error = state_.weightedError(target);
      if ((rigid && !state_.hasConstraints()) || iterations == kMaxPasses ||
          previous - error < parameters.minProgress) {
        break;
      }
      previous = error;
    }
    state_.store(pose);
    return state_.measure(target, parameters, iterations);
  }

 private:
  // The distance the chain reaches for a target at `distance` from the root: the distance itself, eased
  // out near full extension, within [|a − b|, a + b].
  double reachedDistance(double distance, double a, double b) const {
    const double full = a + b;
    const double soft = softReach_ * full;
    const double start = full - soft;
    if (soft > 0.0 && distance > start)
      distance = start + soft * (1.0 - std::exp(-(distance - start) / soft));
    return std::clamp(distance, std::abs(a - b), full);
  }

  // The unit bend direction, perpendicular to the unit root–target direction `along`: towards the pole, or
  // in the chain's current bend plane on the side the middle joint bends to now, or (straight chain) across
  // the middle joint's bone.
  Vector3d bendDirection(const Vector3d& along) const {
    const Vector3d& root = state_.position(0);
    const double small = 1e-9 * (1.0 + state_.reach());
    // A bend below this (a few micrometres per metre of reach) is rounding, not a plane: both signs of it
    // come from the same pose computed two ways, so it would flip the knee.
    const double straight = 1e-5 * state_.reach();
    if (usePole_) {
      const Vector3d hint = pole_ - root;
      const Vector3d across = hint - along.dot(hint) * along;
      if (across.norm() > small) return across.normalized();
    } else {
      const Vector3d line = state_.position(2) - root;
      Vector3d bend = state_.position(1) - root;
      if (line.norm() > heuristic::kTinyLength) {
        const Vector3d unitLine = line.normalized();
        bend -= unitLine.dot(bend) * unitLine;
        if (bend.norm() > straight) {
          const Vector3d turned = unitLine.cross(bend.normalized()).cross(along);
          if (turned.norm() > 1e-6) return turned.normalized();
        }
      }
      bend -= along.dot(bend) * along;
      if (bend.norm() > straight) return bend.normalized();
    }
    Vector3d hint = state_.worldRotation(1) * heuristic::anyPerpendicular(state_.boneAxis(1));
    hint -= along.dot(hint) * along;
    if (hint.norm() > 1e-6) return hint.normalized();
    return heuristic::anyPerpendicular(along);
  }

  // One analytic placement; returns the model-space point the effector was aimed at.
  Vector3d pass(const IkTarget& target) {
    const Vector3d root = state_.position(0);
    const Vector3d middle = state_.position(1);
    const Vector3d end = state_.position(2);
    const double a = (middle - root).norm();
    const double b = (end - middle).norm();
    const Vector3d toTarget = target.position.cast<double>() - root;
    const double distance = toTarget.norm();
    Vector3d along = toTarget;
    if (distance < heuristic::kTinyLength) along = end - root;
    if (along.norm() < heuristic::kTinyLength) along = middle - root;
    if (along.norm() < heuristic::kTinyLength) along = state_.worldRotation(0) * state_.boneAxis(0);
    along.normalize();
    const double reached = reachedDistance(distance, a, b);
    Vector3d newMiddle = middle;
    if (a > heuristic::kTinyLength && reached > heuristic::kTinyLength) {
      const double cosRoot = std::clamp((a * a + reached * reached - b * b) / (2.0 * a * reached), -1.0, 1.0);
      const double sinRoot = std::sqrt(1.0 - cosRoot * cosRoot);
      newMiddle = root + a * (cosRoot * along + sinRoot * bendDirection(along));
    }
    const Vector3d aimed = root + reached * along;

    const Quaterniond& base = state_.parentWorldRotation(0);
    const Quaterniond rootWorld = state_.worldRotation(0);
    const Quaterniond middleWorld = state_.worldRotation(1);
    state_.setLocalRotation(
        0, base.conjugate() * heuristic::limitedTurn(middle - root, newMiddle - root) * rootWorld);
    state_.applyConstraints(0);
    const Quaterniond newRootWorld = (base * state_.localRotation(0)).normalized();
    const Quaterniond rootTurn = newRootWorld * rootWorld.conjugate();
    const Vector3d placedMiddle = root + rootTurn * (middle - root);
    const Vector3d placedEnd = root + rootTurn * (end - root);
    const Quaterniond turn = heuristic::limitedTurn(placedEnd - placedMiddle, aimed - placedMiddle);
    state_.setLocalRotation(1, newRootWorld.conjugate() * turn * rootTurn * middleWorld);
    state_.applyConstraints(1);
    if (target.orientation) {
      const Quaterniond newMiddleWorld = newRootWorld * state_.localRotation(1);
      state_.setLocalRotation(2, newMiddleWorld.conjugate() * target.orientation->cast<double>());
    }
    state_.applyConstraints(2);
    state_.updateFrom(0);
    return aimed;
  }

  Vector3d pole_;  // model space, metres
  bool usePole_;
  double softReach_;  // fraction of the reach, [0, 0.5]
  ChainState state_;
};

}  // namespace

std::unique_ptr<ChainSolver> createTwoBoneSolver(const SolverSettings& settings) {
  return std::make_unique<TwoBoneSolver>(settings);
}

}  // namespace rigforge
