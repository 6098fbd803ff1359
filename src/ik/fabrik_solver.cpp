#include <limits>
#include <vector>

#include "ccd_turn.hpp"
#include "chain_state.hpp"
#include "fabrik_follow.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "solver_families.hpp"

namespace rigforge {
namespace {

using Eigen::Vector3d;

// How often a stalled solve on a reachable target bends the chain's points out of a dead end (a chain lying
// straight along the root–target line, where reaching passes only slide the joints along it), and by how
// much, as a fraction of each bone's length.
constexpr int kMaxFabrikKicks = 2;
constexpr double kKickSize = 0.3;
// Rounds of "iterate on positions, then turn the joints" at most: more than one only when the frames do
// not follow the points exactly (non-uniform scales), each round starting again from the real joints.
constexpr int kMaxRounds = 4;

// The point at distance `length` from `anchor` in the direction of `towards`, or along `fallback` when
// `towards` coincides with `anchor` (a zero-length bone or a joint on the target).
Vector3d placeFrom(const Vector3d& anchor, const Vector3d& towards, double length, const Vector3d& fallback) {
  const Vector3d direction = towards - anchor;
  const double distance = direction.norm();
  if (distance < heuristic::kTinyLength) return anchor + length * fallback;
  return anchor + (length / distance) * direction;
}

// FABRIK (Aristidou & Lasenby 2011): iterates on the chain's model-space joint positions, a forward reaching
// pass (effector put on the target, each joint pulled back onto its bone towards its child) and a backward
// reaching pass (root put back, each joint pulled onto its bone from its parent), then recovers the joint
// rotations from the points, each as the shortest rotation from the old to the new bone direction so that
// every joint keeps its twist. An unreachable target gives the straight chain at once. With limits, the
// backward pass is done on rotations: each joint is turned towards its reached point and projected onto its
// limits (cone, hinge, twist) right after, so its children are placed from its limited frame, as in
// Aristidou's constrained FABRIK; the result meets the limits exactly. When reaching stalls on a limited
// chain, the rest of the iteration budget goes to backward CCD sweeps (Kenwright's limits), which cope with
// hinges and cones better than reaching with limits only in one pass. An orientation target orients the
// effector joint after the positions. Points live in buffers sized at bind.
class FabrikSolver final : public ChainSolver {
 public:
  explicit FabrikSolver(const SolverSettings& settings) : settings_(settings) {}

  SolverKind kind() const override { return SolverKind::kFabrik; }

  Status bind(const Skeleton& skeleton, const IkChain& chain) override {
    if (Status status = state_.bind(skeleton, chain); !status) return status;
    points_.assign(chain.joints.size(), Vector3d::Zero());
    saved_.assign(chain.joints.size(), Vector3d::Zero());
    fallback_.assign(chain.joints.size(), Vector3d::UnitY());
    lengths_.assign(chain.joints.size(), 0.0);
    finisher_.reset();
    if (!chain.constraints.empty()) {
      finisher_ = createCcdSolver(SolverKind::kCcdBackward, settings_);
      if (Status status = finisher_->bind(skeleton, chain); !status) return status;
    }
    return {};
  }

  Result<SolveResult> solve(Pose& pose, const IkTarget& target, const SolveParameters& parameters) override {
    if (Status status = state_.checkInputs(pose, target); !status) return status.error();
    state_.load(pose);
    heuristic::enforceLimits(state_);
    int iterations = 0;
    if (!heuristic::targetMet(state_, target, parameters) && parameters.maxIterations > 0) {
      const Vector3d goal = target.position.cast<double>();
      if (state_.size() == 1 || (goal - state_.position(0)).norm() >= state_.reach() - parameters.tolerance) {
        heuristic::straightPoints(state_, goal, points_);
        heuristic::followPoints(state_, points_, target);
        iterations = 1;
      } else {
        iterations = iterate(target, parameters);
      }
    }
    state_.store(pose);
    if (finisher_ && iterations < parameters.maxIterations &&
        !heuristic::targetMet(state_, target, parameters)) {
      SolveParameters rest = parameters;
      rest.maxIterations = parameters.maxIterations - iterations;
      const Result<SolveResult> finished = finisher_->solve(pose, target, rest);
      if (!finished) return finished.error();
      iterations += finished->iterations;
      state_.load(pose);
    }
    return state_.measure(target, parameters, iterations);
  }

 private:
  int iterate(const IkTarget& target, const SolveParameters& parameters) {
    const Vector3d goal = target.position.cast<double>();
    int iterations = 0;
    double previous = std::numeric_limits<double>::infinity();
    for (int round = 0; round < kMaxRounds && iterations < parameters.maxIterations; ++round) {
      loadPoints();
      iterations = reach(goal, target, parameters, iterations);
      if (state_.hasConstraints()) break;
      heuristic::followPoints(state_, points_, target);
      const double error = (state_.effectorPosition() - goal).norm();
      if (heuristic::targetMet(state_, target, parameters) || previous - error < parameters.minProgress)
        break;
      previous = error;
    }
    return iterations;
  }

  // Copies the joints' model positions into the point buffer, with each bone's current direction as the
  // fallback for coincident points.
  void loadPoints() {
    const int n = state_.size();
    for (int i = 0; i < n; ++i) points_[i] = state_.position(i);
    for (int i = 0; i + 1 < n; ++i) {
      const Vector3d bone = points_[i + 1] - points_[i];
      lengths_[i] = bone.norm();
      fallback_[i] = bone.norm() > heuristic::kTinyLength ? Vector3d(bone.normalized())
                                                          : state_.worldRotation(i) * state_.boneAxis(i);
    }
  }

  // Reaching iterations on the points until the effector point is within tolerance, progress stalls or the
  // budget (counted from `iterations`) is spent. Returns the iteration count so far.
  int reach(const Vector3d& goal, const IkTarget& target, const SolveParameters& parameters, int iterations) {
    const int n = state_.size();
    const Vector3d root = points_[0];
    double previous = (points_[n - 1] - goal).norm();
    double best = previous;
    int kicks = 0;
    while (iterations < parameters.maxIterations) {
      ++iterations;
      points_[n - 1] = goal;
      for (int i = n - 2; i >= 0; --i) {
        points_[i] = placeFrom(points_[i + 1], points_[i], lengths_[i], -fallback_[i]);
      }
      if (state_.hasConstraints()) {
        heuristic::followPoints(state_, points_, target);
        for (int i = 0; i < n; ++i) points_[i] = state_.position(i);
      } else {
        points_[0] = root;
        for (int i = 0; i + 1 < n; ++i) {
          points_[i + 1] = placeFrom(points_[i], points_[i + 1], lengths_[i], fallback_[i]);
        }
      }
      const double error = (points_[n - 1] - goal).norm();
      if (error <= parameters.tolerance) break;
      if (previous - error < parameters.minProgress) {
        if (kicks == kMaxFabrikKicks) break;
        if (kicks == 0 || error < best) save(error, best);
        kick(goal, ++kicks);
        previous = std::numeric_limits<double>::infinity();
        continue;
      }
      previous = error;
    }
    if (kicks > 0 && (points_[n - 1] - goal).norm() > best) restore(target);
    return iterations;
  }

  // Pushes the inner points sideways, across the root–target line, so that the next passes can fold the
  // chain.
  void kick(const Vector3d& goal, int round) {
    const int n = state_.size();
    Vector3d line = goal - points_[0];
    if (line.norm() < heuristic::kTinyLength) line = points_[n - 1] - points_[0];
    if (line.norm() < heuristic::kTinyLength) line = fallback_[0];
    Vector3d across = heuristic::anyPerpendicular(line.normalized());
    if (round % 2 == 0) across = line.normalized().cross(across);
    for (int i = 1; i < n; ++i) {
      points_[i] += (i % 2 == 1 ? 1.0 : -0.5) * kKickSize * lengths_[i - 1] * across;
    }
  }

  void save(double error, double& best) {
    best = error;
    for (int i = 0; i < state_.size(); ++i) saved_[i] = points_[i];
  }

  void restore(const IkTarget& target) {
    for (int i = 0; i < state_.size(); ++i) points_[i] = saved_[i];
    if (state_.hasConstraints()) heuristic::followPoints(state_, points_, target);
  }

  ChainState state_;
  std::vector<Vector3d> points_;    // per chain joint, model space, metres: the reaching iterate
  std::vector<Vector3d> saved_;     // per chain joint: the points before the first kick
  std::vector<Vector3d> fallback_;  // per bone, unit, model space: direction used for coincident points
  std::vector<double> lengths_;     // per bone, metres, measured when the points were loaded
  SolverSettings settings_;
  std::unique_ptr<ChainSolver> finisher_;  // backward CCD, bound for limited chains only
};

}  // namespace

std::unique_ptr<ChainSolver> createFabrikSolver(const SolverSettings& settings) {
  return std::make_unique<FabrikSolver>(settings);
}

}  // namespace rigforge
