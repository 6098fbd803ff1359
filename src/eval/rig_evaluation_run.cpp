#include <algorithm>

#include "rig_evaluation_steps.hpp"
#include "rigforge/eval/rig_evaluation.hpp"

namespace rigforge {

RigEvaluationSummary summarizeRigCases(const std::vector<RigCaseResult>& synthetic) {
  RigEvaluationSummary summary;
  summary.cases = static_cast<int>(synthetic.size());
  double errorSum = 0.0;
  int errorCount = 0;
  int skinCases = 0;
  double caseMaxSum = 0.0;
  double chamferSum = 0.0;
  double symmetrySum = 0.0;
  double fingerSum = 0.0;
  int fingerCount = 0;
  for (const RigCaseResult& c : synthetic) {
    if (!c.valid) continue;
    ++summary.valid;
    summary.jointsOutside += c.inside.outside;
    symmetrySum += c.symmetry.meanPercent;
    if (c.hasReferenceJoints) {
      for (const JointErrorEntry& joint : c.joints.joints) errorSum += 100.0 * joint.error / c.height;
      errorCount += c.joints.paired;
      caseMaxSum += c.joints.maxPercent;
      chamferSum += c.chamferPercent;
      if (c.joints.maxPercent >= summary.maxErrorPercent) {
        summary.maxErrorPercent = c.joints.maxPercent;
        summary.worstCase = c.name;
      }
      if (c.joints.maxPercent > 5.0) ++summary.casesOverMax;
    }
    if (c.hasFingerTruth) {
      ++summary.fingerCases;
      if (c.fingers.paired > 0) {
        ++summary.fingerCasesFitted;
        for (const JointErrorEntry& joint : c.fingers.joints) fingerSum += 100.0 * joint.error / c.height;
        fingerCount += c.fingers.paired;
        summary.fingerMaxPercent = std::max(summary.fingerMaxPercent, c.fingers.maxPercent);
      }
    }
    if (c.hasSkin) {
      ++skinCases;
      summary.skinMeanPercent += c.skin.meanPercent;
      summary.skinP95Percent += c.skin.p95Percent;
      summary.skinMaxPercent = std::max(summary.skinMaxPercent, c.skin.maxPercent);
      summary.tornVertices += c.skin.tornVertices;
      summary.referenceTornVertices += c.skin.referenceTornVertices;
      summary.tornBeyondReference += c.skin.tornBeyondReference;
      summary.stuckVertices += c.skin.stuckVertices;
    }
  }
  if (errorCount > 0) summary.meanErrorPercent = errorSum / errorCount;
  if (fingerCount > 0) summary.fingerMeanPercent = fingerSum / fingerCount;
  if (summary.valid > 0) {
    summary.meanOfCaseMaxPercent = caseMaxSum / summary.valid;
    summary.chamferPercent = chamferSum / summary.valid;
    summary.symmetryMeanPercent = symmetrySum / summary.valid;
  }
  if (skinCases > 0) {
    summary.skinMeanPercent /= skinCases;
    summary.skinP95Percent /= skinCases;
  }
  summary.validTargetMet = summary.cases > 0 && summary.valid == summary.cases;
  summary.meanTargetMet = summary.valid > 0 && summary.meanErrorPercent <= 2.0;
  summary.maxTargetMet = summary.valid > 0 && summary.maxErrorPercent <= 5.0;
  return summary;
}

Result<RigEvaluation> runRigEvaluation(const RigEvaluationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.count < 0 || options.count > 100000)
    return makeError(ErrorCode::kUsage,
                     "--count: expected 0 to 100000 humanoids, found " + std::to_string(options.count));
  if (options.skinFrames < 1 || options.skinFrames > 1000)
    return makeError(ErrorCode::kUsage,
                     "skin frames: expected 1 to 1000, found " + std::to_string(options.skinFrames));
  if (!(options.voxelSize >= 0.004f && options.voxelSize <= 0.05f))
    return makeError(ErrorCode::kUsage,
                     "voxel size: expected 0.004 to 0.05 m, found " + std::to_string(options.voxelSize));
  const bool separateFingers =
      options.fingers == SyntheticFingers::kSpread || options.fingers == SyntheticFingers::kTogether;
  if (separateFingers && options.voxelSize > 0.005f)
    return makeError(ErrorCode::kUsage, std::string("voxel size: expected at most 0.005 m for ") +
                                            toString(options.fingers) + " fingers, found " +
                                            std::to_string(options.voxelSize));
  Result<rig_eval::EvaluationMotion> motion = rig_eval::loadEvaluationMotion(options);
  if (!motion) return motion.error();

  RigEvaluation evaluation;
  evaluation.options = options;
  const int total = options.count + (options.real ? 2 : 0);
  int done = 0;
  const auto report = [&](const std::string& next) {
    if (options.progress) options.progress(done, total, next);
  };
  for (int i = 0; i < options.count; ++i) {
    const std::uint32_t seed = options.seed + static_cast<std::uint32_t>(i);
    report("seed " + std::to_string(seed));
    evaluation.synthetic.push_back(rig_eval::evaluateSynthetic(seed, options, &*motion));
    ++done;
  }
  if (options.real) {
    report("HUMAN.blend");
    evaluation.real.push_back(
        rig_eval::evaluateStatic(options.modelsDir + "/BLEND/HUMAN.blend", options, &*motion));
    ++done;
    report("BCN_Epileptic.X");
    evaluation.real.push_back(rig_eval::evaluateOwnRig(options.modelsDir + "/X/BCN_Epileptic.X", options));
    ++done;
  }
  evaluation.summary = summarizeRigCases(evaluation.synthetic);
  evaluation.seconds = rig_eval::secondsSince(start);
  return evaluation;
}

}  // namespace rigforge
