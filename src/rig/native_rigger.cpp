#include "rigforge/rig/native_rigger.hpp"

#include <chrono>

#include "rigforge/rig/weights.hpp"

namespace rigforge {
namespace {

// The share of fitting in a native rig's progress; the weights get the rest. The fit works on a grid of a
// fixed resolution (about 0.5 s on a synthetic humanoid, 70 % of its rig), bone heat grows with the mesh.
constexpr float kNativeRigFitShare = 0.5f;

}  // namespace

NativeHumanoidRigger::NativeHumanoidRigger(HumanoidFitOptions fitOptions) : fitOptions_(fitOptions) {}

Result<RigResult> NativeHumanoidRigger::rig(const RigMesh& mesh, const AutoRigOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (!reportProgress(options.progress, 0.0f, "fitting the skeleton"))
    return cancelledError("fitting the skeleton");
  // The mesh alone first: what no fitted skeleton could make humanoid enough is refused before the fit
  // (which takes seconds on a solid that fills its box).
  Result<HumanoidCheck> check = HumanoidCheck::build(mesh.positions, mesh.indices);
  if (!check) return check.error();
  if (check->bestWithJoints() < kHumanoidThreshold && !options.force)
    return makeError(ErrorCode::kInvalidData, check->meshOnly().refusal() + "; --force rigs anyway");
  Result<HumanoidFit> fit = fitHumanoid(mesh.positions, mesh.indices, fitOptions_);
  HumanoidConfidence humanoid = fit ? check->withJoints(fit->joints) : check->meshOnly();
  const bool refused = humanoid.score < kHumanoidThreshold;
  if (refused && (!options.force || !fit)) {
    return makeError(
        ErrorCode::kInvalidData,
        humanoid.refusal() + (fit ? "; --force rigs anyway" : "; the fitter: " + fit.error().message));
  }
  if (!fit) {
    return makeError(fit.error().code,
                     fit.error().message + " (the humanoid check found " + humanoid.found() +
                         ", confidence " + humanoid.summary() + ")",
                     fit.error().file, fit.error().location);
  }
  Result<Skeleton> skeleton = humanoidSkeleton(fit->joints, fit->fingerJoints);
  if (!skeleton) return skeleton.error();
  if (!reportProgress(options.progress, kNativeRigFitShare, "fitting the skeleton"))
    return cancelledError("fitting the skeleton");
  WeightsOptions weightsOptions = options.weights;
  if (options.progress) weightsOptions.progress = progressRange(options.progress, kNativeRigFitShare, 1.0f);
  const WeightsMesh weightsMesh{mesh.positions, mesh.indices};
  Result<SkinWeights> weights = computeSkinWeights(weightsMesh, *skeleton, weightsOptions);
  if (!weights) return weights.error();

  RigResult result;
  result.skeleton = std::move(*skeleton);
  result.influences = std::move(weights->influences);
  result.report.rigger = name();
  result.report.detected = std::move(fit->detected);
  result.report.detected.push_back("height " + std::to_string(fit->height) + " m");
  result.report.assumptions = std::move(fit->assumptions);
  result.report.jointSources = std::move(fit->foundFrom);
  result.report.warnings = std::move(fit->warnings);
  if (refused) {
    result.report.warnings.insert(result.report.warnings.begin(),
                                  "rigged as forced although " + humanoid.refusal());
  }
  result.report.humanoid = std::move(humanoid);
  for (std::string& sentence : weights->report.sentences())
    result.report.warnings.push_back(std::move(sentence));
  result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rigforge
