#include <algorithm>
#include <vector>

#include "chain_state.hpp"
#include "fabrik_follow.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "solver_families.hpp"

namespace rigforge {
namespace {

// The thesis's future-work idea: two solvers (settings.hybridFirst and hybridSecond) run from the same
// start pose, their chain rotations are interpolated joint by joint (slerp, factor settings.hybridBlend: 0
// is the first solver's pose, 1 the second's), the blend is projected onto the joint limits, and a few
// iterations of the second solver (settings.hybridCleanupIterations) pull the effector back onto the target.
// The two working poses are sized at bind, so a solve does not allocate beyond what the two solvers do.
class HybridSolver final : public ChainSolver {
 public:
  explicit HybridSolver(const SolverSettings& settings) : settings_(settings) {}

  SolverKind kind() const override { return SolverKind::kHybrid; }

  Status bind(const Skeleton& skeleton, const IkChain& chain) override {
    state_ = ChainState();  // unbound until every part is bound
    for (const SolverKind part : {settings_.hybridFirst, settings_.hybridSecond}) {
      if (part == SolverKind::kHybrid) {
        return makeError(ErrorCode::kUsage,
                         "expected hybridFirst and hybridSecond to name non-hybrid solvers, found hybrid",
                         skeleton.name, "chain " + chain.name + " settings");
      }
    }
    first_ = createSolver(settings_.hybridFirst, settings_);
    second_ = createSolver(settings_.hybridSecond, settings_);
    if (!first_ || !second_) {
      return makeError(ErrorCode::kUnsupported,
                       "expected both hybrid solvers to be available, found one missing", skeleton.name,
                       "chain " + chain.name + " settings");
    }
    if (Status status = first_->bind(skeleton, chain); !status) return status;
    if (Status status = second_->bind(skeleton, chain); !status) return status;
    if (Status status = state_.bind(skeleton, chain); !status) return status;
    joints_ = chain.joints;
    firstPose_.local.assign(skeleton.restPose.size(), Transform{});
    secondPose_.local.assign(skeleton.restPose.size(), Transform{});
    return {};
  }

  Result<SolveResult> solve(Pose& pose, const IkTarget& target, const SolveParameters& parameters) override {
    if (Status status = state_.checkInputs(pose, target); !status) return status.error();
    const float blend = static_cast<float>(std::clamp(settings_.hybridBlend, 0.0, 1.0));
    int iterations = 0;
    if (blend < 1.0f) {
      std::copy(pose.local.begin(), pose.local.end(), firstPose_.local.begin());
      Result<SolveResult> result = first_->solve(firstPose_, target, parameters);
      if (!result) return result.error();
      iterations += result->iterations;
    }
    if (blend > 0.0f) {
      std::copy(pose.local.begin(), pose.local.end(), secondPose_.local.begin());
      Result<SolveResult> result = second_->solve(secondPose_, target, parameters);
      if (!result) return result.error();
      iterations += result->iterations;
    }
    for (const int joint : joints_) {
      const Quat& a = firstPose_.local[joint].rotation;
      const Quat& b = secondPose_.local[joint].rotation;
      pose.local[joint].rotation = blend == 0.0f ? a : blend == 1.0f ? b : slerpShortest(a, b, blend);
    }
    if (state_.hasConstraints()) {
      state_.load(pose);
      heuristic::enforceLimits(state_);
      state_.store(pose);
    }
    if (settings_.hybridCleanupIterations > 0) {
      SolveParameters cleanup = parameters;
      cleanup.maxIterations = std::min(parameters.maxIterations, settings_.hybridCleanupIterations);
      Result<SolveResult> result = second_->solve(pose, target, cleanup);
      if (!result) return result.error();
      iterations += result->iterations;
      state_.load(pose);
    }
    return state_.measure(target, parameters, iterations);
  }

 private:
  SolverSettings settings_;
  ChainState state_;
  std::unique_ptr<ChainSolver> first_;
  std::unique_ptr<ChainSolver> second_;
  std::vector<int> joints_;  // skeleton indices of the chain, root first
  Pose firstPose_;           // working copy for the first solver, one transform per skeleton joint
  Pose secondPose_;          // working copy for the second solver
};

}  // namespace

std::unique_ptr<ChainSolver> createHybridSolver(const SolverSettings& settings) {
  return std::make_unique<HybridSolver>(settings);
}

}  // namespace rigforge
