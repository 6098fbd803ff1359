#include "rigforge/ik/armature_solver.hpp"

#include <algorithm>

#include "chain_state.hpp"
#include "multi_mode.hpp"

namespace rigforge {

struct ArmatureSolver::Impl {
  std::unique_ptr<MultiModeSolver> mode;
  std::vector<ChainState> measure;  // per chain, to measure the final pose
  std::vector<float> weight;        // per chain
  std::vector<std::string> names;   // per chain, for error messages
  int jointCount = 0;
};

ArmatureSolver::ArmatureSolver() = default;
ArmatureSolver::~ArmatureSolver() = default;
ArmatureSolver::ArmatureSolver(ArmatureSolver&&) noexcept = default;
ArmatureSolver& ArmatureSolver::operator=(ArmatureSolver&&) noexcept = default;

Status ArmatureSolver::bind(const Skeleton& skeleton, const IkArmature& armature) {
  impl_.reset();
  if (Status status = validateArmature(skeleton, armature); !status) return status;
  auto impl = std::make_unique<Impl>();
  switch (armature.mode) {
    case ArmatureMode::kSequential:
    case ArmatureMode::kPriority:
      impl->mode = createSequentialMode();
      break;
    case ArmatureMode::kMultiFabrik:
      impl->mode = createMultiFabrikMode();
      break;
    case ArmatureMode::kJacobian:
      impl->mode = createJacobianMode();
      break;
  }
  if (Status status = impl->mode->bind(skeleton, armature); !status) return status;
  impl->measure.resize(armature.chains.size());
  for (size_t c = 0; c < armature.chains.size(); ++c) {
    if (Status status = impl->measure[c].bind(skeleton, armature.chains[c].chain); !status) return status;
    impl->weight.push_back(armature.chains[c].chain.weight);
    impl->names.push_back(armature.chains[c].chain.name);
  }
  impl->jointCount = skeleton.jointCount();
  impl_ = std::move(impl);
  return {};
}

Status ArmatureSolver::setReferencePose(const Pose& reference) {
  if (!impl_) {
    return makeError(ErrorCode::kUsage, "expected a bound armature solver, found it unbound", {},
                     "setReferencePose");
  }
  if (reference.jointCount() != impl_->jointCount) {
    return makeError(ErrorCode::kUsage,
                     "expected a reference pose of " + std::to_string(impl_->jointCount) + " joints, found " +
                         std::to_string(reference.jointCount()),
                     {}, "setReferencePose");
  }
  for (const Transform& local : reference.local) {
    if (!isFinite(local)) {
      return makeError(ErrorCode::kUsage, "expected a finite reference pose, found NaN or Inf", {},
                       "setReferencePose");
    }
  }
  impl_->mode->setReferencePose(reference);
  return {};
}

int ArmatureSolver::chainCount() const { return impl_ ? static_cast<int>(impl_->measure.size()) : 0; }

Result<ArmatureSolveSummary> ArmatureSolver::solve(Pose& pose, std::span<const IkTarget> targets,
                                                   const SolveParameters& parameters,
                                                   std::span<SolveResult> results) {
  if (!impl_) {
    return makeError(ErrorCode::kUsage, "expected a bound armature solver, found it unbound", {}, "solve");
  }
  const size_t chains = impl_->measure.size();
  if (targets.size() != chains || results.size() != chains) {
    return makeError(ErrorCode::kUsage,
                     "expected " + std::to_string(chains) + " targets and results (one per chain), found " +
                         std::to_string(targets.size()) + " and " + std::to_string(results.size()),
                     {}, "solve");
  }
  for (size_t c = 0; c < chains; ++c) {
    if (Status status = impl_->measure[c].checkInputs(pose, targets[c]); !status) {
      Error error = status.error();
      error.location = "chain " + impl_->names[c] + " target " + error.location;
      return error;
    }
  }
  Result<int> iterations = impl_->mode->solve(pose, targets, parameters);
  if (!iterations) return iterations.error();

  ArmatureSolveSummary summary;
  summary.iterations = *iterations;
  summary.converged = true;
  for (size_t c = 0; c < chains; ++c) {
    ChainState& state = impl_->measure[c];
    state.load(pose);
    results[c] =
        state.measure(targets[c], parameters, impl_->mode->chainIterations(static_cast<int>(c), *iterations));
    if (impl_->weight[c] <= 0.0f) continue;
    summary.maxPositionError = std::max(summary.maxPositionError, results[c].positionError);
    summary.maxOrientationError = std::max(summary.maxOrientationError, results[c].orientationError);
    summary.converged = summary.converged && results[c].converged;
  }
  return summary;
}

}  // namespace rigforge
