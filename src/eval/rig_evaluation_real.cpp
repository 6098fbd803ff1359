#include <filesystem>

#include "rig_evaluation_motion.hpp"
#include "rig_evaluation_steps.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/eval/rig_evaluation.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights.hpp"

namespace rigforge {

namespace {

// The same rig with nearest-bone weights (computed on the whole gathered mesh): the reference a static
// mesh's skin is checked against. rigCharacter's output places mesh m by instance m with the one skin
// over every joint in order, so gathered order is mesh by mesh and skin indices are skeleton indices.
Result<Character> withNearestBoneWeights(const Character& rigged) {
  Character reference = rigged;
  const rig_eval::FlatMesh mesh = rig_eval::flattenCharacterMesh(rigged);
  WeightsOptions options;
  options.method = WeightsMethod::kNearest;
  Result<SkinWeights> weights =
      computeSkinWeights(WeightsMesh{mesh.positions, mesh.indices}, rigged.skeletons.front(), options);
  if (!weights) return weights.error();
  const VertexInfluences& all = weights->influences;
  const size_t k = static_cast<size_t>(all.perVertex);
  size_t next = 0;
  for (Mesh& each : reference.meshes) {
    for (Primitive& primitive : each.primitives) {
      const size_t count = primitive.positions.size();
      if ((next + count) * k > all.weights.size())
        return makeError(ErrorCode::kInvalidData,
                         "expected one nearest-bone influence set per vertex, found fewer");
      primitive.influences.perVertex = all.perVertex;
      primitive.influences.joints.assign(
          all.joints.begin() + static_cast<std::ptrdiff_t>(next * k),
          all.joints.begin() + static_cast<std::ptrdiff_t>((next + count) * k));
      primitive.influences.weights.assign(
          all.weights.begin() + static_cast<std::ptrdiff_t>(next * k),
          all.weights.begin() + static_cast<std::ptrdiff_t>((next + count) * k));
      next += count;
    }
  }
  return reference;
}

// The static mesh of a rigged file: every placed primitive gathered into one model-space primitive (bind
// space for skinned ones), no skeleton, skin or clip.
Character strippedMesh(const Character& rigged) {
  GatheredMesh gathered = gatherCharacterMesh(rigged);
  Character stripped;
  stripped.name = rigged.name;
  stripped.source = rigged.source;
  Primitive body;
  body.positions = std::move(gathered.positions);
  body.indices = std::move(gathered.indices);
  body.normals = computeVertexNormals(body.positions, body.indices);
  Mesh mesh;
  mesh.name = "body";
  mesh.primitives.push_back(std::move(body));
  stripped.meshes.push_back(std::move(mesh));
  return stripped;
}

std::string rigCaseFileStem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

namespace rig_eval {

RigCaseResult evaluateStatic(const std::string& path, const RigEvaluationOptions& options,
                             const EvaluationMotion* motion) {
  const auto start = std::chrono::steady_clock::now();
  RigCaseResult result;
  result.name = std::filesystem::path(path).filename().string();
  result.kind = "real";
  result.setup = "static mesh, no reference joints; skin against nearest-bone weights on the same skeleton";
  const auto finish = [&](std::string error) {
    if (!error.empty()) result.error = std::move(error);
    result.seconds = secondsSince(start);
    return result;
  };
  Result<Character> input = loadCharacter(path);
  if (!input) return finish("load: " + input.error().toString());
  Result<CharacterRig> rig = rigForEvaluation(*input, options);
  if (!rig) return finish("rig: " + rig.error().toString());
  const Character& rigged = rig->character;
  measureRigShape(rigged, result);
  for (const std::string& warning : rig->report.warnings) result.notes.push_back(warning);
  keepRiggedCharacter(rigged, rigCaseFileStem(path), options, result);
  if (!result.valid || motion == nullptr) return finish("");

  const Skeleton& fitted = rigged.skeletons.front();
  Result<AnimationClip> clip = retargetMotionOnto(*motion, fitted);
  if (!clip) return finish("retarget onto the rig: " + clip.error().toString());
  Result<Character> reference = withNearestBoneWeights(rigged);
  if (!reference) return finish("nearest-bone reference: " + reference.error().toString());
  ClipSampler sampler(fitted, *clip);
  Pose pose = Pose::rest(fitted);
  std::vector<Pose> poses;
  for (float t : evaluationSampleTimes(*clip, options.skinFrames)) {
    sampler.sample(t, pose);
    poses.push_back(rotationsOnly(fitted, pose));
  }
  result.skinReference =
      "same skeleton with nearest-bone weights, " + motion->path + " retargeted onto the rig";
  if (Status status = compareSkins(rigged, poses, *reference, 0, poses, Mat4::Identity(), result); !status)
    return finish("skin comparison: " + status.error().toString());
  return finish("");
}

RigCaseResult evaluateOwnRig(const std::string& path, const RigEvaluationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RigCaseResult result;
  result.name = std::filesystem::path(path).filename().string();
  result.kind = "real";
  const auto finish = [&](std::string error) {
    if (!error.empty()) result.error = std::move(error);
    result.seconds = secondsSince(start);
    return result;
  };
  Result<Character> original = loadCharacter(path);
  if (!original) return finish("load: " + original.error().toString());
  const int skeletonIndex = mainSkeletonIndex(*original);
  if (skeletonIndex < 0 || original->skins.empty()) return finish("expected a skinned character, found none");
  const Skeleton& own = original->skeletons[static_cast<size_t>(skeletonIndex)];
  result.setup = "skin stripped, mesh rigged natively; reference: the file's own " +
                 std::to_string(own.jointCount()) + "-joint skeleton and skin";

  const Character stripped = strippedMesh(*original);
  Result<CharacterRig> rig = rigForEvaluation(stripped, options);
  if (!rig) return finish("rig: " + rig.error().toString());
  const Character& rigged = rig->character;
  measureRigShape(rigged, result);
  for (const std::string& warning : rig->report.warnings) result.notes.push_back(warning);
  keepRiggedCharacter(rigged, rigCaseFileStem(path), options, result);
  if (!result.valid) return finish("");

  // The file's own joints at bind time, moved like the mesh into the rig's frame.
  const Mat4 toRig = fittedSimilarity(stripped.meshes.front().primitives.front().positions,
                                      rigged.meshes.front().primitives.front().positions);
  const std::vector<Mat4> bind = bindModelMatrices(*original, skeletonIndex);
  std::vector<Vec3> reference;
  for (const Mat4& m : bind) reference.push_back((toRig * m.col(3)).head<3>());
  const Skeleton& fitted = rigged.skeletons.front();
  const std::vector<Vec3> joints = computeJointPositions(fitted, Pose::rest(fitted));
  result.hasReferenceJoints = true;
  const std::vector<NameProfile> profiles = rig_eval::profilesWithEvaluationOnes();
  const std::vector<JointPairing> pairs = pairJointsByName(fitted, own, profiles);
  result.joints = jointPositionError(fitted, joints, own, reference, result.height, profiles);
  std::vector<Vec3> bodyJoints;
  for (const JointPairing& pair : pairs) bodyJoints.push_back(reference[static_cast<size_t>(pair.reference)]);
  result.chamfer = chamferJointDistance(joints, bodyJoints);
  result.chamferPercent = 100.0 * result.chamfer / result.height;
  result.notes.push_back("Chamfer against the " + std::to_string(bodyJoints.size()) +
                         " reference joints with a humanoid counterpart (face and finger bones left out)");

  if (original->clips.empty()) return finish("");
  const AnimationClip& clip = original->clips.front();
  const Quat rotation = Transform::fromMatrix(toRig).rotation.normalized();
  const RotationTransfer transfer = makeRotationTransfer(own, bind, fitted, pairs, rotation);
  ClipSampler sampler(own, clip);
  Pose pose = Pose::rest(own);
  std::vector<Pose> referencePoses;
  std::vector<Pose> evaluatedPoses;
  for (float t : evaluationSampleTimes(clip, options.skinFrames)) {
    sampler.sample(t, pose);
    referencePoses.push_back(rotationsOnly(own, pose));
    evaluatedPoses.push_back(transfer.apply(referencePoses.back()));
  }
  result.skinReference = "the file's own skin playing its clip '" + clip.name + "' (in place)";
  if (Status status =
          compareSkins(rigged, evaluatedPoses, *original, skeletonIndex, referencePoses, toRig, result);
      !status)
    return finish("skin comparison: " + status.error().toString());
  return finish("");
}

}  // namespace rig_eval

RigCaseResult evaluateStaticMesh(const std::string& path, const RigEvaluationOptions& options) {
  Result<rig_eval::EvaluationMotion> motion = rig_eval::loadEvaluationMotion(options);
  RigCaseResult result = rig_eval::evaluateStatic(path, options, motion ? &*motion : nullptr);
  if (!motion) result.notes.push_back("no skin check: " + motion.error().toString());
  return result;
}

RigCaseResult evaluateAgainstOwnRig(const std::string& path, const RigEvaluationOptions& options) {
  return rig_eval::evaluateOwnRig(path, options);
}

}  // namespace rigforge
