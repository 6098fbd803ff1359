#include <cstdio>

#include "rig_evaluation_motion.hpp"
#include "rig_evaluation_steps.hpp"
#include "rigforge/eval/rig_evaluation.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/humanoid_fitter.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights.hpp"
#include "rigforge/rig/weights_skin.hpp"

namespace rigforge {

namespace {

std::string describeHumanoid(const SyntheticHumanoidParams& p) {
  char text[200];
  std::snprintf(text, sizeof(text),
                "%.2f m, legs %.2f, arms %.2f at %.0f°, elbows %.0f°, knees %.0f°, spread %.0f°, girth %.2f",
                p.height, p.legRatio, p.armRatio, p.armAngle, p.elbowBend, p.kneeBend, p.legSpread, p.girth);
  std::string described = text;
  if (p.fingers != SyntheticFingers::kNone) described += std::string(", ") + toString(p.fingers) + " fingers";
  if (p.separateParts) described += ", separate pieces";
  return described;
}

// The ground-truth rig of a rigged humanoid: its true joints moved like the mesh, the fitter's skeleton
// construction (same names and axes as the fit), and weights by the same method on the same mesh.
Result<Character> groundTruthRig(const Character& rigged, const std::vector<Vec3>& truthJoints,
                                 const std::vector<Vec3>& truthFingers, const RigEvaluationOptions& options) {
  Result<Skeleton> skeleton = humanoidSkeleton(truthJoints, truthFingers);
  if (!skeleton) return skeleton.error();
  Character reference = rigged;
  reference.skeletons = {std::move(*skeleton)};
  Primitive& body = reference.meshes.front().primitives.front();
  WeightsOptions weightsOptions;
  weightsOptions.method = options.weights;
  weightsOptions.influences = options.influences;
  Result<SkinWeights> weights = computeSkinWeights(WeightsMesh{body.positions, body.indices},
                                                   reference.skeletons.front(), weightsOptions);
  if (!weights) return weights.error();
  std::vector<int> allJoints;
  for (int j = 0; j < reference.skeletons.front().jointCount(); ++j) allJoints.push_back(j);
  Result<Skin> skin = makeRestPoseSkin(reference.skeletons.front(), 0, allJoints, "truth");
  if (!skin) return skin.error();
  body.influences = std::move(weights->influences);
  reference.skins = {std::move(*skin)};
  return reference;
}

}  // namespace

namespace rig_eval {

RigCaseResult evaluateSynthetic(std::uint32_t seed, const RigEvaluationOptions& options,
                                const EvaluationMotion* motion) {
  const auto start = std::chrono::steady_clock::now();
  RigCaseResult result;
  result.name = "seed " + std::to_string(seed);
  result.kind = "synthetic";
  SyntheticHumanoidParams params = randomHumanoidParams(seed, options.voxelSize);
  params.fingers = options.fingers;
  params.separateParts = options.separateParts;
  result.setup = describeHumanoid(params);
  const auto finish = [&](std::string error) {
    if (!error.empty()) result.error = std::move(error);
    result.seconds = secondsSince(start);
    return result;
  };
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  if (!humanoid) return finish("generator: " + humanoid.error().toString());
  Character input;
  input.name = result.name;
  input.source.file = "synthetic seed " + std::to_string(seed);
  Mesh mesh;
  mesh.primitives.push_back(humanoid->mesh);
  input.meshes.push_back(std::move(mesh));
  Result<CharacterRig> rig = rigForEvaluation(input, options);
  if (!rig) return finish("rig: " + rig.error().toString());
  const Character& rigged = rig->character;
  measureRigShape(rigged, result);
  for (const std::string& warning : rig->report.warnings) result.notes.push_back(warning);
  if (!result.valid) return finish("");

  // Ground truth moved into the rig's frame.
  const Mat4 toRig =
      fittedSimilarity(humanoid->mesh.positions, rigged.meshes.front().primitives.front().positions);
  const auto moved = [&toRig](const std::vector<Vec3>& points) {
    std::vector<Vec3> out;
    for (const Vec3& p : points) out.push_back((toRig * p.homogeneous()).head<3>());
    return out;
  };
  const std::vector<Vec3> truth = moved(humanoid->jointPositions);
  const std::vector<Vec3> truthFingers = moved(humanoid->fingerJoints);
  std::vector<Vec3> truthAll = truth;
  truthAll.insert(truthAll.end(), truthFingers.begin(), truthFingers.end());
  const Skeleton& fitted = rigged.skeletons.front();
  const std::vector<Vec3> joints = computeJointPositions(fitted, Pose::rest(fitted));
  result.hasReferenceJoints = true;
  result.joints = jointPositionError(fitted, joints, humanoid->skeleton, truthAll, result.height);
  result.fingers = splitFingerJointErrors(result.joints, result.height);
  result.hasFingerTruth = !truthFingers.empty();
  result.fingerJointsFitted = std::max(0, fitted.jointCount() - kHumanoidJointCount);
  // The body's joints alone: the fingers have their own error, and 40 finger joints would crowd the
  // Chamfer distance.
  const std::vector<Vec3> fittedBody(joints.begin(),
                                     joints.begin() + std::min<size_t>(joints.size(), kHumanoidJointCount));
  result.chamfer = chamferJointDistance(fittedBody, truth);
  result.chamferPercent = 100.0 * result.chamfer / result.height;
  keepRiggedCharacter(rigged, "seed_" + std::to_string(seed), options, result);

  if (motion != nullptr) {
    Result<Character> reference = groundTruthRig(rigged, truth, truthFingers, options);
    if (!reference) return finish("ground-truth rig: " + reference.error().toString());
    const Skeleton& truthSkeleton = reference->skeletons.front();
    Result<AnimationClip> clip = retargetMotionOnto(*motion, truthSkeleton);
    if (!clip) return finish("retarget onto the ground truth: " + clip.error().toString());
    const RotationTransfer transfer =
        makeRotationTransfer(truthSkeleton, computeModelMatrices(truthSkeleton, Pose::rest(truthSkeleton)),
                             fitted, pairJointsByName(fitted, truthSkeleton));
    ClipSampler sampler(truthSkeleton, *clip);
    Pose pose = Pose::rest(truthSkeleton);
    std::vector<Pose> referencePoses;
    std::vector<Pose> evaluatedPoses;
    for (float t : evaluationSampleTimes(*clip, options.skinFrames)) {
      sampler.sample(t, pose);
      referencePoses.push_back(rotationsOnly(truthSkeleton, pose));
      evaluatedPoses.push_back(transfer.apply(referencePoses.back()));
    }
    result.skinReference = "ground-truth skeleton, same weights method, " + motion->path + " retargeted";
    if (Status status =
            compareSkins(rigged, evaluatedPoses, *reference, 0, referencePoses, Mat4::Identity(), result);
        !status)
      return finish("skin comparison: " + status.error().toString());
  }
  return finish("");
}

}  // namespace rig_eval

RigCaseResult evaluateSyntheticHumanoid(std::uint32_t seed, const RigEvaluationOptions& options) {
  Result<rig_eval::EvaluationMotion> motion = rig_eval::loadEvaluationMotion(options);
  RigCaseResult result = rig_eval::evaluateSynthetic(seed, options, motion ? &*motion : nullptr);
  if (!motion) result.notes.push_back("no skin check: " + motion.error().toString());
  return result;
}

}  // namespace rigforge
