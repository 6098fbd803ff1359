#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "chain_state.hpp"
#include "jacobian_layout.hpp"
#include "jacobian_step.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "solver_families.hpp"

namespace rigforge {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// The position error one iteration aims to remove is shortened to this fraction of the chain's reach
// (Buss's clamp of the target step), and the orientation error to this many radians.
constexpr double kPositionStepFraction = 0.4;
constexpr double kOrientationStep = 1.0;
// A step that does not lower the weighted error is halved at most this many times before the solve stops.
constexpr int kBacktracks = 6;
// A step whose largest joint turn is below this (radians) means the chain is singular for the error; a
// stuck chain is bent once by kSingularBend per joint to get out.
constexpr double kSingularStep = 1e-9;
constexpr double kSingularBend = 0.2;
// A hinge joint within this many radians of a limit counts as pinned there.
constexpr double kPinSlack = 1e-6;

// One solver of the Jacobian family (the method is `kind`): the chain's frames live in a ChainState, its
// Jacobian in a bind-sized 6 × columns matrix, and each iteration takes one step of the method, projects
// the joints onto their limits and keeps the step only when it lowers the weighted task error (halving it
// otherwise), so that error never grows and an unreachable target cannot make the chain spin. A target at or
// beyond the reach is met by stretching the chain straight towards it first.
class JacobianSolver final : public ChainSolver {
 public:
  JacobianSolver(SolverKind kind, const SolverSettings& settings) : kind_(kind), settings_(settings) {}

  SolverKind kind() const override { return kind_; }

  Status bind(const Skeleton& skeleton, const IkChain& chain) override {
    bound_ = false;
    if (Status status = state_.bind(skeleton, chain); !status) return status;
    layout_.build(state_, skeleton);
    const int columns = layout_.columns();
    jacobian_.setZero(6, columns);
    step_.setZero(columns);
    dropped_.setZero(columns);
    stepper_.bind(columns);
    saved_.assign(state_.size(), Quaterniond::Identity());
    unbent_.assign(state_.size(), Quaterniond::Identity());
    hasHinges_ = false;
    for (int i = 0; i < state_.size(); ++i) hasHinges_ = hasHinges_ || layout_.isHinge(i);
    bound_ = true;
    return {};
  }

  Result<SolveResult> solve(Pose& pose, const IkTarget& target, const SolveParameters& parameters) override {
    if (!bound_) {
      return makeError(ErrorCode::kUsage,
                       "expected a solver bound to a chain (call bind first), found an unbound " +
                           std::string(toString(kind_)) + " solver");
    }
    if (Status status = state_.checkInputs(pose, target); !status) return status.error();
    state_.load(pose);
    layout_.loadScales(pose);
    project();
    int iterations = 0;
    bool finished = false;
    const bool done = state_.measure(target, parameters, 0).converged;
    if (!done && atOrBeyondReach(target, parameters)) {
      finished = stretchTowards(target) || state_.measure(target, parameters, 1).converged;
      iterations = 1;
    }
    if (!done && !finished) iterations += iterate(target, parameters, parameters.maxIterations - iterations);
    state_.store(pose);
    return state_.measure(target, parameters, iterations);
  }

 private:
  bool atOrBeyondReach(const IkTarget& target, const SolveParameters& parameters) const {
    if (state_.reach() <= 0.0 || target.positionWeight <= 0.0f) return false;
    const double distance = (target.position.cast<double>() - state_.position(0)).norm();
    return distance >= state_.reach() - parameters.tolerance;
  }

  // Stretches the chain at the target (and turns the effector onto the target orientation); returns whether
  // that is the final answer (no limits to respect, and uniform scales so that the stretch is exact).
  bool stretchTowards(const IkTarget& target) {
    if (!state_.hasConstraints() && !layout_.nonUniform()) {
      straightenTowards(state_, target.position.cast<double>());
      if (target.orientation) orientEffector(state_, target.orientation->cast<double>());
      return true;
    }
    const double before = residual(target);
    save();
    straightenTowards(state_, target.position.cast<double>());
    if (target.orientation) orientEffector(state_, target.orientation->cast<double>());
    project();
    if (residual(target) > before) restore();
    return false;
  }

  // Runs up to `budget` iterations from a pose that does not meet the target; returns how many ran. When the
  // chain gets stuck short of a reachable target (a singular pose such as a straight chain asked to fold back
  // along itself, where the error is orthogonal to every column, or a stall), it is bent once out of that
  // pose and the iterations go on.
  int iterate(const IkTarget& target, const SolveParameters& parameters, int budget) {
    double error = residual(target);
    bool bent = false;
    unbentError_ = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < budget; ++iteration) {
      if (iteration > 0 && state_.measure(target, parameters, iteration).converged) {
        return finish(target, iteration);
      }
      computeStep(target);
      bool stuck = layout_.largestJointAngle(step_) < kSingularStep;
      double next = error;
      if (!stuck) {
        save();
        bool improved = false;
        for (int attempt = 0; attempt <= kBacktracks && !improved; ++attempt) {
          if (attempt > 0) {
            restore();
            step_ *= 0.5;
          }
          layout_.apply(state_, step_);
          project();
          next = residual(target);
          improved = next < error;
        }
        if (!improved) restore();
        stuck = !improved || error - next < parameters.minProgress;
      }
      if (stuck) {
        if (bent || !bendOutOfSingularity(target, std::min(error, next))) {
          return finish(target, iteration + 1);
        }
        bent = true;
        next = residual(target);
      }
      error = next;
    }
    return finish(target, budget);
  }

  // Ends `iterate` after `iterations`: when a bend out of a singular pose led nowhere better, the pose
  // before the bend comes back.
  int finish(const IkTarget& target, int iterations) {
    if (unbentError_ < std::numeric_limits<double>::infinity() && residual(target) > unbentError_) {
      for (int i = 0; i < state_.size(); ++i) state_.setLocalRotation(i, unbent_[i]);
      state_.updateFrom(0);
    }
    return iterations;
  }

  // Bends every bone of a chain stuck at residual `error` by a small deterministic angle, all the same way,
  // so the next Jacobian sees the error; only for a reachable position target. Remembers the pose before
  // the bend for `finish`. Returns whether it bent the chain.
  bool bendOutOfSingularity(const IkTarget& target, double error) {
    const Vector3d goal = target.position.cast<double>();
    const Vector3d span = state_.effectorPosition() - state_.position(0);
    if (target.positionWeight <= 0.0f || state_.size() < 3 || span.squaredNorm() < 1e-24 ||
        (goal - state_.position(0)).norm() >= state_.reach()) {
      return false;
    }
    for (int i = 0; i < state_.size(); ++i) unbent_[i] = state_.localRotation(i);
    unbentError_ = error;
    const Vector3d direction = span.normalized();
    const Vector3d reference = std::abs(direction.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    const Quaterniond bend(Eigen::AngleAxisd(kSingularBend, direction.cross(reference).normalized()));
    for (int i = 0; i + 1 < state_.size(); ++i) state_.rotateWorld(i, bend);
    project();
    return true;
  }

  // The length of the whole weighted task error (position × positionWeight and orientation rotation vector ×
  // orientationWeight, unclamped): the least-squares objective every method of the family descends, so a
  // step that lowers it is progress. For a position-only target it is the position error in metres.
  double residual(const IkTarget& target) {
    constexpr double kUnclamped = std::numeric_limits<double>::infinity();
    taskError(state_, target, kUnclamped, kUnclamped, residual_);
    return residual_.norm();
  }

  void computeStep(const IkTarget& target) {
    const double reach = state_.reach();
    const int rows = taskError(state_, target, kPositionStepFraction * reach, kOrientationStep, error_);
    const double errorNorm = (target.position.cast<double>() - state_.effectorPosition()).norm();
    const double positionWeight = target.positionWeight;
    const double orientationWeight = target.orientationWeight;
    dropped_.setZero();
    layout_.fill(state_, rows, positionWeight, orientationWeight, dropped_, jacobian_);
    stepper_.compute(kind_, settings_, layout_, jacobian_, rows, error_, errorNorm, reach, step_);
    if (hasHinges_ && layout_.markPinnedHinges(state_, step_, kPinSlack, dropped_)) {
      layout_.fill(state_, rows, positionWeight, orientationWeight, dropped_, jacobian_);
      stepper_.compute(kind_, settings_, layout_, jacobian_, rows, error_, errorNorm, reach, step_);
    }
  }

  // Projects every joint onto its limits (Hauser-style clamping between iterations).
  void project() {
    if (!state_.hasConstraints()) return;
    for (int i = 0; i < state_.size(); ++i) state_.applyConstraints(i);
    state_.updateFrom(0);
  }

  void save() {
    for (int i = 0; i < state_.size(); ++i) saved_[i] = state_.localRotation(i);
  }

  void restore() {
    for (int i = 0; i < state_.size(); ++i) state_.setLocalRotation(i, saved_[i]);
    state_.updateFrom(0);
  }

  SolverKind kind_;
  SolverSettings settings_;
  ChainState state_;
  JacobianLayout layout_;
  JacobianStep stepper_;
  JacobianMatrix jacobian_;
  TaskVector error_ = TaskVector::Zero();     // clamped task error of the current step
  TaskVector residual_ = TaskVector::Zero();  // unclamped task error, for the progress test
  Eigen::VectorXd step_;
  Eigen::VectorXi dropped_;
  std::vector<Quaterniond> saved_;   // local rotations before the current step
  std::vector<Quaterniond> unbent_;  // local rotations before a bend out of a singular pose
  double unbentError_ = std::numeric_limits<double>::infinity();  // residual before that bend
  bool hasHinges_ = false;
  bool bound_ = false;
};

}  // namespace

std::unique_ptr<ChainSolver> createJacobianSolver(SolverKind kind, const SolverSettings& settings) {
  switch (kind) {
    case SolverKind::kJacobianTranspose:
    case SolverKind::kPseudoInverse:
    case SolverKind::kDampedLeastSquares:
    case SolverKind::kSelectivelyDamped:
      return std::make_unique<JacobianSolver>(kind, settings);
    default:
      return nullptr;
  }
}

}  // namespace rigforge
