#pragma once

// The building blocks of the rig evaluation (rig_evaluation.hpp), shared by its synthetic and real cases.

#include <chrono>
#include <span>
#include <string>
#include <vector>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/core/character.hpp"
#include "rigforge/eval/rig_evaluation.hpp"
#include "rigforge/rig/character_rigging.hpp"

namespace rigforge::rig_eval {

// The motion every skin check plays, loaded once per run: the clip file's character, its analysed skeleton
// and its first clip resampled to 10 fps (enough for the sampled frames, and retargeting stays quick).
struct EvaluationMotion {
  Character character;
  int skeleton = 0;
  ArmatureAnalysis analysis;
  AnimationClip clip;
  std::string path;
};

Result<EvaluationMotion> loadEvaluationMotion(const RigEvaluationOptions& options);

// The motion retargeted onto `target` (in place, no foot contacts: only the limbs' motion matters here).
Result<AnimationClip> retargetMotionOnto(const EvaluationMotion& motion, const Skeleton& target);

// The built-in name profiles and the evaluation's own (data/profiles/eval/: the naming of BCN_Epileptic.X,
// B_Hip_Left, B_Knee_Left, …, which no built-in profile covers: its hips are the joint both legs and the
// spine hang from, as Mixamo's Hips, its spine counts up from B_Spine1, and B_Neck carries the head and
// face), for pairing a fit with a real file's own joints and for naming a reference skin's regions.
std::vector<NameProfile> profilesWithEvaluationOnes();

// `count` sample times spread evenly over the clip, ends excluded.
std::vector<float> evaluationSampleTimes(const AnimationClip& clip, int count);

// The similarity (rotation, uniform scale, translation) that best maps `from` onto `to` (same vertex order):
// how rigCharacter moved a mesh into RigForge's frame.
Mat4 fittedSimilarity(std::span<const Vec3> from, std::span<const Vec3> to);

// Rigs `input` with the options' rigger (native unless an external one is set), weights method and
// influences.
Result<CharacterRig> rigForEvaluation(const Character& input, const RigEvaluationOptions& options);

// Fills what needs no reference: size, topology, labels, joints inside, symmetry; sets `valid`.
void measureRigShape(const Character& rigged, RigCaseResult& result);

// The rigged mesh as one triangle list (gathered), for the inside test and skin comparisons.
struct FlatMesh {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
};
FlatMesh flattenCharacterMesh(const Character& character);

// Skins `evaluated` and `reference` at every pose pair and compares them; fills result.skin and hasSkin.
Status compareSkins(const Character& evaluated, const std::vector<Pose>& evaluatedPoses,
                    const Character& reference, int referenceSkeleton,
                    const std::vector<Pose>& referencePoses, const Mat4& referenceToEvaluated,
                    RigCaseResult& result);

// Writes the rigged character as <keepDir>/<stem>.glb when options.keepDir is set (notes a failure).
void keepRiggedCharacter(const Character& rigged, const std::string& stem,
                         const RigEvaluationOptions& options, RigCaseResult& result);

// Wall-clock helper: seconds since `start`.
double secondsSince(std::chrono::steady_clock::time_point start);

// The three kinds of case, with the motion loaded once by the caller (nullptr: no skin check). See
// evaluateSyntheticHumanoid, evaluateStaticMesh and evaluateAgainstOwnRig in rig_evaluation.hpp.
RigCaseResult evaluateSynthetic(std::uint32_t seed, const RigEvaluationOptions& options,
                                const EvaluationMotion* motion);
RigCaseResult evaluateStatic(const std::string& path, const RigEvaluationOptions& options,
                             const EvaluationMotion* motion);
RigCaseResult evaluateOwnRig(const std::string& path, const RigEvaluationOptions& options);

}  // namespace rigforge::rig_eval
