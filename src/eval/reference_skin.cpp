#include "rigforge/eval/reference_skin.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "rig_evaluation_motion.hpp"
#include "rig_evaluation_steps.hpp"
#include "rigforge/eval/rig_metrics_joints.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights_character.hpp"

namespace rigforge {

namespace {

// The skeleton of the first placed skin with weighted vertices, or −1.
int skinnedSkeletonOf(const Character& character) {
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0 || static_cast<size_t>(instance.skin) >= character.skins.size()) continue;
    if (instance.mesh < 0 || static_cast<size_t>(instance.mesh) >= character.meshes.size()) continue;
    for (const Primitive& primitive : character.meshes[static_cast<size_t>(instance.mesh)].primitives)
      if (!primitive.influences.empty()) return character.skins[static_cast<size_t>(instance.skin)].skeleton;
  }
  return -1;
}

// Per vertex, in the order posedCharacterPositions lists them: the skeleton joint of `skeleton` that weighs
// most on it (a rigid mesh: the joint it hangs from; a mesh placed on nothing: −1).
std::vector<int> dominantJoints(const Character& character, int skeleton) {
  std::vector<int> out;
  std::vector<bool> placed(character.meshes.size(), false);
  for (const MeshInstance& instance : character.instances) {
    if (instance.mesh < 0 || static_cast<size_t>(instance.mesh) >= character.meshes.size()) continue;
    placed[static_cast<size_t>(instance.mesh)] = true;
    const bool hasSkin = instance.skin >= 0 && static_cast<size_t>(instance.skin) < character.skins.size();
    const Skin* skin = hasSkin ? &character.skins[static_cast<size_t>(instance.skin)] : nullptr;
    for (const Primitive& primitive : character.meshes[static_cast<size_t>(instance.mesh)].primitives) {
      const VertexInfluences& influences = primitive.influences;
      for (size_t v = 0; v < primitive.positions.size(); ++v) {
        if (skin == nullptr || influences.empty()) {
          out.push_back(instance.skeleton == skeleton ? instance.node : -1);
          continue;
        }
        const size_t first = v * static_cast<size_t>(influences.perVertex);
        size_t best = first;
        for (size_t k = first; k < first + static_cast<size_t>(influences.perVertex); ++k)
          if (influences.weights[k] > influences.weights[best]) best = k;
        const std::uint16_t entry = influences.joints[best];
        out.push_back(skin->skeleton == skeleton && entry < skin->joints.size() ? skin->joints[entry] : -1);
      }
    }
  }
  for (size_t m = 0; m < character.meshes.size(); ++m) {
    if (placed[m]) continue;
    for (const Primitive& primitive : character.meshes[m].primitives)
      out.insert(out.end(), primitive.positions.size(), -1);
  }
  return out;
}

// The region of every joint: its own canonical joint's, else its nearest ancestor's that has one.
std::vector<int> jointRegions(const Skeleton& skeleton) {
  const std::vector<std::optional<CanonicalJoint>> canonical =
      canonicalJointsOf(skeleton, rig_eval::profilesWithEvaluationOnes());
  std::vector<int> region(static_cast<size_t>(skeleton.jointCount()), static_cast<int>(BodyRegion::kOther));
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    for (int a = j; a >= 0; a = skeleton.parents[static_cast<size_t>(a)]) {
      if (canonical[static_cast<size_t>(a)]) {
        region[static_cast<size_t>(j)] = static_cast<int>(bodyRegionOf(*canonical[static_cast<size_t>(a)]));
        break;
      }
    }
  }
  return region;
}

int deformingJointCount(const Character& character, int skeleton) {
  std::set<int> joints;
  for (const Skin& skin : character.skins)
    if (skin.skeleton == skeleton) joints.insert(skin.joints.begin(), skin.joints.end());
  return static_cast<int>(joints.size());
}

// Every pose the skins are compared in: framesPerClip times of each clip of `skeleton`.
std::vector<Pose> comparisonPoses(const Character& character, int skeleton, int framesPerClip,
                                  ReferenceSkinEvaluation& evaluation) {
  const Skeleton& bones = character.skeletons[static_cast<size_t>(skeleton)];
  std::vector<Pose> poses;
  for (const AnimationClip& clip : character.clips) {
    if (clip.skeleton != skeleton) continue;
    evaluation.clips.push_back(clip.name);
    ClipSampler sampler(bones, clip);
    Pose pose = Pose::rest(bones);
    for (float t : rig_eval::evaluationSampleTimes(clip, framesPerClip)) {
      sampler.sample(t, pose);
      poses.push_back(pose);
    }
  }
  return poses;
}

Result<std::vector<Vec3>> posedFrames(const Character& character, int skeleton,
                                      const std::vector<Pose>& poses) {
  std::vector<Vec3> frames;
  for (const Pose& pose : poses) {
    Result<std::vector<Vec3>> positions = posedCharacterPositions(character, skeleton, pose);
    if (!positions) return positions.error();
    frames.insert(frames.end(), positions->begin(), positions->end());
  }
  return frames;
}

struct ReferenceSetup {
  int skeleton = 0;
  std::vector<Pose> poses;
  rig_eval::FlatMesh rest;
  std::vector<Vec3> referenceFrames;
  std::vector<int> regionOfVertex;
};

ReferenceSkinMethodResult measureMethod(const Character& character, const ReferenceSetup& setup,
                                        const ReferenceSkinMethod& method, float height,
                                        const SkinComparisonOptions& comparison) {
  ReferenceSkinMethodResult result;
  result.method = method.name;
  Character reweighted = character;
  CharacterWeightsOptions options;
  options.weights = method.weights;
  options.jointSource = WeightsJointSource::kBind;
  const auto start = std::chrono::steady_clock::now();
  Result<CharacterWeightsReport> report = recomputeCharacterWeights(reweighted, options);
  result.seconds = rig_eval::secondsSince(start);
  if (!report) {
    result.error = report.error().toString();
    return result;
  }
  for (const SkeletonWeightsReport& skeleton : report->skeletons)
    for (const std::string& sentence : skeleton.weights.sentences()) result.notes.push_back(sentence);
  for (const std::string& warning : report->warnings) result.notes.push_back(warning);
  Result<std::vector<Vec3>> frames = posedFrames(reweighted, setup.skeleton, setup.poses);
  if (!frames) {
    result.error = "posing the new skin: " + frames.error().toString();
    return result;
  }
  if (frames->size() != setup.referenceFrames.size()) {
    result.error = "expected " + std::to_string(setup.rest.positions.size()) +
                   " vertices in the new skin, found another count";
    return result;
  }
  result.whole = compareSkinnedMotion(setup.rest.positions, setup.rest.indices, *frames,
                                      setup.referenceFrames, height, comparison);
  const std::vector<SkinComparison> regions =
      compareSkinnedMotionByGroup(setup.rest.positions, setup.rest.indices, *frames, setup.referenceFrames,
                                  height, setup.regionOfVertex, kBodyRegionCount, comparison);
  std::copy(regions.begin(), regions.end(), result.regions.begin());
  return result;
}

std::string percentText(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", value);
  return text;
}

}  // namespace

std::vector<ReferenceSkinMethod> defaultReferenceSkinMethods() {
  std::vector<ReferenceSkinMethod> methods;
  for (WeightsMethod method : {WeightsMethod::kHeat, WeightsMethod::kVoxel, WeightsMethod::kNearest}) {
    ReferenceSkinMethod entry;
    entry.name = toString(method);
    entry.weights.method = method;
    methods.push_back(std::move(entry));
  }
  return methods;
}

Result<ReferenceSkinEvaluation> evaluateAgainstReferenceSkin(const Character& character,
                                                             const ReferenceSkinOptions& options) {
  const std::string& file = character.source.file;
  if (Status status = character.validate(); !status) return status.error();
  if (options.framesPerClip < 1)
    return makeError(ErrorCode::kUsage,
                     "frames per clip: expected at least 1, found " + std::to_string(options.framesPerClip));
  ReferenceSkinEvaluation evaluation;
  evaluation.name = character.name.empty() ? file : character.name;
  ReferenceSetup setup;
  setup.skeleton = skinnedSkeletonOf(character);
  if (setup.skeleton < 0)
    return makeError(ErrorCode::kInvalidData, "expected a skinned mesh to compare with, found no skin", file);
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(setup.skeleton)];
  evaluation.skeleton = setup.skeleton;
  evaluation.joints = skeleton.jointCount();
  evaluation.deformingJoints = deformingJointCount(character, setup.skeleton);
  setup.poses = comparisonPoses(character, setup.skeleton, options.framesPerClip, evaluation);
  if (setup.poses.empty())
    return makeError(ErrorCode::kInvalidData,
                     "expected a clip of skeleton '" + skeleton.name + "' to play the skins, found none",
                     file);
  evaluation.frames = static_cast<int>(setup.poses.size());
  setup.rest = rig_eval::flattenCharacterMesh(character);
  evaluation.vertices = static_cast<int>(setup.rest.positions.size());
  evaluation.triangles = static_cast<int>(setup.rest.indices.size() / 3);
  float low = INFINITY, high = -INFINITY;
  for (const Vec3& p : setup.rest.positions) {
    low = std::min(low, p.y());
    high = std::max(high, p.y());
  }
  evaluation.height = high > low ? high - low : 0.0f;
  if (!(evaluation.height > 0.0f))
    return makeError(ErrorCode::kInvalidData, "expected a mesh with a height, found a flat one", file);

  Result<std::vector<Vec3>> reference = posedFrames(character, setup.skeleton, setup.poses);
  if (!reference) return reference.error();
  setup.referenceFrames = std::move(*reference);
  const std::vector<int> dominant = dominantJoints(character, setup.skeleton);
  if (dominant.size() != setup.rest.positions.size() ||
      setup.referenceFrames.size() != setup.rest.positions.size() * setup.poses.size())
    return makeError(ErrorCode::kInvalidData, "expected one posed position per gathered vertex", file);
  const std::vector<int> regionOfJoint = jointRegions(skeleton);
  for (int joint : dominant) {
    const int region = joint >= 0 && joint < skeleton.jointCount() ? regionOfJoint[static_cast<size_t>(joint)]
                                                                   : static_cast<int>(BodyRegion::kOther);
    setup.regionOfVertex.push_back(region);
    ++evaluation.regionVertices[static_cast<size_t>(region)];
  }

  const std::vector<ReferenceSkinMethod> methods =
      options.methods.empty() ? defaultReferenceSkinMethods() : options.methods;
  for (const ReferenceSkinMethod& method : methods)
    evaluation.methods.push_back(
        measureMethod(character, setup, method, evaluation.height, options.comparison));
  return evaluation;
}

Result<ReferenceSkinEvaluation> evaluateSyntheticReferenceSkin(std::uint32_t seed, float voxelSize,
                                                               const std::string& motionPath,
                                                               const std::string& modelsDir,
                                                               const ReferenceSkinOptions& options) {
  RigEvaluationOptions source;
  source.motion = motionPath;
  source.modelsDir = modelsDir;
  Result<rig_eval::EvaluationMotion> motion = rig_eval::loadEvaluationMotion(source);
  if (!motion) return motion.error();
  Result<SyntheticHumanoid> humanoid = generateHumanoid(randomHumanoidParams(seed, voxelSize));
  if (!humanoid) return humanoid.error();
  Result<Character> character = toCharacterWithReferenceSkin(*humanoid);
  if (!character) return character.error();
  Result<AnimationClip> clip = rig_eval::retargetMotionOnto(*motion, humanoid->skeleton);
  if (!clip) return clip.error();
  clip->name = std::filesystem::path(motion->path).stem().string();
  character->clips.push_back(std::move(*clip));
  Result<ReferenceSkinEvaluation> evaluation = evaluateAgainstReferenceSkin(*character, options);
  if (evaluation) evaluation->name = "seed " + std::to_string(seed);
  return evaluation;
}

std::vector<std::string> referenceSkinTargetLines(const ReferenceSkinMethodResult& result,
                                                  const ReferenceSkinTargets& targets) {
  const SkinComparison& skin = result.whole;
  const auto line = [](const std::string& what, double value, const std::string& unit, double target) {
    return what + " " + percentText(value) + unit + " (target ≤ " + percentText(target) + unit +
           "): " + (value <= target ? "met" : "not met");
  };
  std::vector<std::string> lines;
  lines.push_back(line("mean", skin.meanPercent, " %", targets.meanPercent));
  lines.push_back(line("p95", skin.p95Percent, " %", targets.p95Percent));
  lines.push_back(line("max", skin.maxPercent, " %", targets.maxPercent));
  lines.push_back(
      line("vertices beyond 2 %", skin.verticesBeyondPercent, " %", targets.verticesBeyondPercent));
  lines.push_back("torn vertices " + std::to_string(skin.tornVertices) + " (target ≤ the reference's " +
                  std::to_string(skin.referenceTornVertices) +
                  "): " + (skin.tornVertices <= skin.referenceTornVertices ? "met" : "not met"));
  return lines;
}

}  // namespace rigforge
