#include <algorithm>
#include <limits>
#include <vector>

#include "ccd_turn.hpp"
#include "chain_state.hpp"
#include "fabrik_follow.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "solver_families.hpp"

namespace rigforge {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using heuristic::limitedTurn;

// How often a stalled solve on a reachable target bends the chain out of a straight, aligned dead end (the
// local minimum of a CCD sweep whose joints all see the effector and the target in one direction), and by
// how much, radians per joint.
constexpr int kMaxCcdKicks = 2;
constexpr double kKickAngle = 0.35;

// Cyclic coordinate descent (Wang & Chen; Kenwright 2012): each sweep turns one joint at a time so that the
// direction from that joint to the effector meets the direction to the target, from the effector towards
// the root (backward) or from the root towards the effector (forward). Every turn is capped at
// settings.ccdMaxAngle (damping) and projected onto the joint's limits right after it is made. An
// orientation target is met by a final turn of the effector joint in each sweep. Frames below the turned
// joint are tracked as one rigid motion during a sweep and recomputed once at its end, so a sweep costs
// O(n). Unreachable targets, and targets so near full reach that the straight chain meets them within
// tolerance, get the straight chain directly.
class CcdSolver final : public ChainSolver {
 public:
  CcdSolver(SolverKind kind, const SolverSettings& settings)
      : kind_(kind), limit_(heuristic::TurnLimit::of(settings.ccdMaxAngle)) {}

  SolverKind kind() const override { return kind_; }

  Status bind(const Skeleton& skeleton, const IkChain& chain) override {
    if (Status status = state_.bind(skeleton, chain); !status) return status;
    points_.assign(chain.joints.size(), Vector3d::Zero());
    saved_.assign(chain.joints.size(), Quaterniond::Identity());
    return {};
  }

  Result<SolveResult> solve(Pose& pose, const IkTarget& target, const SolveParameters& parameters) override {
    if (Status status = state_.checkInputs(pose, target); !status) return status.error();
    state_.load(pose);
    heuristic::enforceLimits(state_);
    const Vector3d goal = target.position.cast<double>();
    int iterations = 0;
    if (!heuristic::targetMet(state_, target, parameters) && parameters.maxIterations > 0) {
      const bool reachable = (goal - state_.position(0)).norm() < state_.reach() - parameters.tolerance;
      if (!reachable) {
        heuristic::straightPoints(state_, goal, points_);
        heuristic::followPoints(state_, points_, target);
        iterations = 1;
      }
      if (reachable || state_.hasConstraints())
        iterations = iterate(target, parameters, iterations, reachable);
    }
    state_.store(pose);
    return state_.measure(target, parameters, iterations);
  }

 private:
  int iterate(const IkTarget& target, const SolveParameters& parameters, int iterations, bool reachable) {
    double previous = state_.weightedError(target);
    double best = previous;
    int kicks = 0;
    while (iterations < parameters.maxIterations) {
      ++iterations;
      sweep(target, parameters.tolerance);
      if (heuristic::targetMet(state_, target, parameters)) break;
      const double error = state_.weightedError(target);
      if (previous - error < parameters.minProgress) {
        if (!reachable || kicks == kMaxCcdKicks) break;
        if (kicks == 0 || error < best) save(error, best);
        kick(target.position.cast<double>(), ++kicks);
        previous = std::numeric_limits<double>::infinity();
        continue;
      }
      previous = error;
    }
    if (kicks > 0 && state_.weightedError(target) > best) restore();
    return iterations;
  }

  // One pass over the chain; it ends early once the effector is within `tolerance` of the target.
  void sweep(const IkTarget& target, double tolerance) {
    if (kind_ == SolverKind::kCcdBackward) {
      sweepBackward(target.position.cast<double>(), tolerance);
    } else {
      sweepForward(target.position.cast<double>(), tolerance);
    }
    if (target.orientation) heuristic::orientEffector(state_, target.orientation->cast<double>());
  }

  // Effector → root: the joints above the one being turned have not moved yet, so only the effector's
  // position needs tracking.
  void sweepBackward(const Vector3d& goal, double tolerance) {
    Vector3d effector = state_.effectorPosition();
    for (int i = state_.size() - 2; i >= 0; --i) {
      const Vector3d& pivot = state_.position(i);
      const Quaterniond turn = limitedTurn(effector - pivot, goal - pivot, limit_);
      const Quaterniond& parent = state_.parentWorldRotation(i);
      const Quaterniond& oldWorld = state_.worldRotation(i);
      state_.setLocalRotation(i, parent.conjugate() * turn * oldWorld);
      state_.applyConstraints(i);
      const Quaterniond applied = parent * state_.localRotation(i) * oldWorld.conjugate();
      effector = pivot + applied * (effector - pivot);
      if ((effector - goal).norm() <= tolerance) break;
    }
    state_.updateFrom(0);
  }

  // Root → effector: every turn moves all joints below it, tracked as one accumulated rigid motion
  // x ↦ moved·x + offset applied to the frames loaded at the start of the sweep.
  void sweepForward(const Vector3d& goal, double tolerance) {
    Quaterniond moved = Quaterniond::Identity();
    Vector3d offset = Vector3d::Zero();
    const Vector3d effectorStart = state_.effectorPosition();
    for (int i = 0; i + 1 < state_.size(); ++i) {
      const Vector3d pivot = moved * state_.position(i) + offset;
      const Vector3d effector = moved * effectorStart + offset;
      const Quaterniond turn = limitedTurn(effector - pivot, goal - pivot, limit_);
      const Quaterniond parent = moved * state_.parentWorldRotation(i);
      const Quaterniond oldWorld = moved * state_.worldRotation(i);
      state_.setLocalRotation(i, parent.conjugate() * turn * oldWorld);
      state_.applyConstraints(i);
      const Quaterniond applied = (parent * state_.localRotation(i) * oldWorld.conjugate()).normalized();
      offset = pivot + applied * (offset - pivot);
      moved = (applied * moved).normalized();
      if ((moved * effectorStart + offset - goal).norm() <= tolerance) break;
    }
    state_.updateFrom(0);
  }

  // Bends every bone by a fixed angle about an axis across the root–target line, so that a chain lying
  // straight along that line can fold.
  void kick(const Vector3d& goal, int round) {
    Vector3d line = goal - state_.position(0);
    if (line.norm() < heuristic::kTinyLength) line = state_.effectorPosition() - state_.position(0);
    if (line.norm() < heuristic::kTinyLength) line = Vector3d::UnitY();
    Vector3d across = heuristic::anyPerpendicular(line.normalized());
    if (round % 2 == 0) across = line.normalized().cross(across);
    for (int i = 0; i + 1 < state_.size(); ++i) {
      const Quaterniond& parent = state_.parentWorldRotation(i);
      const double angle = (i % 2 == 0 ? 1.0 : -0.5) * kKickAngle;
      state_.setLocalRotation(
          i, parent.conjugate() * Quaterniond(AngleAxisd(angle, across)) * parent * state_.localRotation(i));
      state_.applyConstraints(i);
      state_.updateFrom(i);
    }
  }

  void save(double error, double& best) {
    best = error;
    for (int i = 0; i < state_.size(); ++i) saved_[i] = state_.localRotation(i);
  }

  void restore() {
    for (int i = 0; i < state_.size(); ++i) state_.setLocalRotation(i, saved_[i]);
    state_.updateFrom(0);
  }

  SolverKind kind_;
  heuristic::TurnLimit limit_;
  ChainState state_;
  std::vector<Vector3d> points_;    // per chain joint, model space, metres: the straight pose
  std::vector<Quaterniond> saved_;  // per chain joint: local rotations before the first kick
};

}  // namespace

std::unique_ptr<ChainSolver> createCcdSolver(SolverKind kind, const SolverSettings& settings) {
  if (kind != SolverKind::kCcdBackward && kind != SolverKind::kCcdForward) return nullptr;
  return std::make_unique<CcdSolver>(kind, settings);
}

}  // namespace rigforge
