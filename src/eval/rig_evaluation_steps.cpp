#include "rig_evaluation_steps.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "rig_evaluation_motion.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/clip_resample.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/native_rigger.hpp"

namespace rigforge::embedded {
extern const std::size_t evalProfilesCount;
extern const char* const evalProfilesNames[];
extern const char* const evalProfilesTexts[];
}  // namespace rigforge::embedded

namespace rigforge::rig_eval {

Result<EvaluationMotion> loadEvaluationMotion(const RigEvaluationOptions& options) {
  EvaluationMotion motion;
  motion.path = options.motion.empty() ? options.modelsDir + "/BVH/01_01.bvh" : options.motion;
  Result<Character> loaded = loadCharacter(motion.path);
  if (!loaded) return loaded.error();
  motion.character = std::move(*loaded);
  if (motion.character.clips.empty())
    return makeError(ErrorCode::kInvalidData, "expected a motion file with a clip, found none", motion.path);
  const AnimationClip& clip = motion.character.clips.front();
  motion.skeleton = clip.skeleton;
  Result<ArmatureAnalysis> analysis = analyzeArmature(motion.character, motion.skeleton);
  if (!analysis) return analysis.error();
  motion.analysis = std::move(*analysis);
  Result<AnimationClip> resampled =
      resampleClip(motion.character.skeletons[static_cast<size_t>(motion.skeleton)], clip, 10.0f);
  if (!resampled) return resampled.error();
  motion.clip = std::move(*resampled);
  return motion;
}

Result<AnimationClip> retargetMotionOnto(const EvaluationMotion& motion, const Skeleton& target) {
  Result<ArmatureAnalysis> targetAnalysis = analyzeSkeleton(target);
  if (!targetAnalysis) return targetAnalysis.error();
  RetargetOptions options;
  options.root.inPlace = true;
  options.contacts.enabled = false;
  Result<Retargeter> retargeter =
      Retargeter::create(motion.character.skeletons[static_cast<size_t>(motion.skeleton)], motion.analysis,
                         target, *targetAnalysis, matchSkeletons(motion.analysis, *targetAnalysis), options);
  if (!retargeter) return retargeter.error();
  Result<RetargetResult> result = retargeter->run(motion.clip, 0);
  if (!result) return result.error();
  return std::move(result->clip);
}

std::vector<NameProfile> profilesWithEvaluationOnes() {
  std::vector<NameProfile> profiles(builtinNameProfiles().begin(), builtinNameProfiles().end());
  for (size_t i = 0; i < embedded::evalProfilesCount; ++i) {
    if (Result<NameProfileFile> file =
            parseNameProfile(embedded::evalProfilesTexts[i], embedded::evalProfilesNames[i]))
      profiles.push_back(std::move(file->profile));
  }
  return profiles;
}

std::vector<float> evaluationSampleTimes(const AnimationClip& clip, int count) {
  std::vector<float> times;
  const float start = clip.startTime();
  const float duration = clip.duration();
  for (int i = 0; i < count; ++i) times.push_back(start + duration * (static_cast<float>(i) + 0.5f) / count);
  return times;
}

Mat4 fittedSimilarity(std::span<const Vec3> from, std::span<const Vec3> to) {
  const size_t n = std::min(from.size(), to.size());
  Eigen::Matrix3Xd a(3, n);
  Eigen::Matrix3Xd b(3, n);
  for (size_t i = 0; i < n; ++i) {
    a.col(static_cast<Eigen::Index>(i)) = from[i].cast<double>();
    b.col(static_cast<Eigen::Index>(i)) = to[i].cast<double>();
  }
  return Eigen::umeyama(a, b, true).cast<float>();
}

Result<CharacterRig> rigForEvaluation(const Character& input, const RigEvaluationOptions& options) {
  CharacterRigOptions rigOptions;
  rigOptions.rig.weights.method = options.weights;
  rigOptions.rig.weights.influences = options.influences;
  if (options.rigger) {
    ExternalRigger rigger(*options.rigger);
    return rigCharacter(input, rigger, rigOptions);
  }
  NativeHumanoidRigger rigger;
  return rigCharacter(input, rigger, rigOptions);
}

FlatMesh flattenCharacterMesh(const Character& character) {
  GatheredMesh gathered = gatherCharacterMesh(character);
  return FlatMesh{std::move(gathered.positions), std::move(gathered.indices)};
}

void measureRigShape(const Character& rigged, RigCaseResult& result) {
  const Skeleton& skeleton = rigged.skeletons.front();
  const FlatMesh mesh = flattenCharacterMesh(rigged);
  result.vertices = static_cast<int>(mesh.positions.size());
  result.triangles = static_cast<int>(mesh.indices.size() / 3);
  float low = INFINITY;
  float high = -INFINITY;
  for (const Vec3& p : mesh.positions) {
    low = std::min(low, p.y());
    high = std::max(high, p.y());
  }
  result.height = high > low ? high - low : 0.0f;
  const std::vector<Vec3> joints = computeJointPositions(skeleton, Pose::rest(skeleton));
  const bool finite = std::all_of(joints.begin(), joints.end(), [](const Vec3& p) { return p.allFinite(); });
  result.topology = checkHumanoidTopology(skeleton);
  if (Result<ArmatureAnalysis> analysis = analyzeArmature(rigged, 0)) {
    result.labels = checkLimbLabels(*analysis);
  } else {
    result.labels.problems.push_back("armature analysis failed: " + analysis.error().toString());
  }
  result.inside = jointsInsideMesh(skeleton.jointNames, joints, mesh.positions, mesh.indices);
  result.symmetry = symmetryError(skeleton, joints, result.height);
  const Status validCharacter = rigged.validate();
  result.valid = validCharacter.ok() && finite && result.topology.ok;
  if (!validCharacter.ok()) result.error = validCharacter.error().toString();
  if (!finite) result.error = "a joint position is not finite";
  if (!result.topology.ok) result.error = "not the humanoid topology";
}

Status compareSkins(const Character& evaluated, const std::vector<Pose>& evaluatedPoses,
                    const Character& reference, int referenceSkeleton,
                    const std::vector<Pose>& referencePoses, const Mat4& referenceToEvaluated,
                    RigCaseResult& result) {
  const FlatMesh rest = flattenCharacterMesh(evaluated);
  std::vector<Vec3> evaluatedFrames;
  std::vector<Vec3> referenceFrames;
  for (size_t f = 0; f < evaluatedPoses.size() && f < referencePoses.size(); ++f) {
    Result<std::vector<Vec3>> e = posedCharacterPositions(evaluated, 0, evaluatedPoses[f]);
    if (!e) return e.error();
    Result<std::vector<Vec3>> r = posedCharacterPositions(reference, referenceSkeleton, referencePoses[f]);
    if (!r) return r.error();
    if (e->size() != rest.positions.size() || r->size() != rest.positions.size())
      return makeError(ErrorCode::kInvalidData, "expected " + std::to_string(rest.positions.size()) +
                                                    " vertices in both skins, found " +
                                                    std::to_string(e->size()) + " and " +
                                                    std::to_string(r->size()));
    evaluatedFrames.insert(evaluatedFrames.end(), e->begin(), e->end());
    for (const Vec3& p : *r) referenceFrames.push_back((referenceToEvaluated * p.homogeneous()).head<3>());
  }
  result.skin =
      compareSkinnedMotion(rest.positions, rest.indices, evaluatedFrames, referenceFrames, result.height);
  result.hasSkin = result.skin.frames > 0;
  return {};
}

void keepRiggedCharacter(const Character& rigged, const std::string& stem,
                         const RigEvaluationOptions& options, RigCaseResult& result) {
  if (options.keepDir.empty()) return;
  std::error_code ignored;
  std::filesystem::create_directories(options.keepDir, ignored);
  const std::string path = (std::filesystem::path(options.keepDir) / (stem + ".glb")).string();
  if (Status status = saveCharacter(rigged, path); !status) {
    result.notes.push_back("could not keep the rig: " + status.error().toString());
    return;
  }
  result.kept = path;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace rigforge::rig_eval
