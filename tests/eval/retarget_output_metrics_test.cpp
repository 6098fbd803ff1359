#include "rigforge/eval/retarget_output_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "retarget_output_metrics_parts.hpp"
#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/clip_resample.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "rigforge/retarget/joint_indexing.hpp"
#include "support/skinned_humanoid.hpp"
#include "support/test_paths.hpp"

// A named namespace: the eval tests are compiled in unity batches, where helpers of other files' anonymous
// namespaces would clash.
namespace rigforge::retarget_output_test {

// A file of Debian's test models, its first clip cut to `keys` keys per track when keys > 0.
Character loadModel(const std::string& relative, int keys = 0) {
  Result<Character> loaded = loadCharacter(testing::modelPath(relative));
  EXPECT_TRUE(loaded.ok()) << loaded.error().toString();
  if (keys <= 0) return *loaded;
  for (JointTracks& tracks : loaded->clips.front().tracks) {
    const auto cut = [&](auto& track) {
      if (track.keyCount() <= keys) return;
      track.times.resize(static_cast<size_t>(keys));
      track.values.resize(static_cast<size_t>(keys));
    };
    cut(tracks.translation);
    cut(tracks.rotation);
    cut(tracks.scale);
  }
  return *loaded;
}

// A generated A-pose humanoid with nearest-bone weights, feet on y = 0.
Character aPoseHumanoid() {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.02f;
  return testing::skinnedSyntheticHumanoid(params);
}

// Clip 0 of `source` retargeted onto `target` as `rigforge retarget` does it.
CharacterRetarget retargetForMeasure(const Character& source, const Character& target,
                                     const RetargetOptions& options = {}) {
  const int skeleton = mainSkeletonIndex(target);
  const AnimationClip* clip = nullptr;
  for (const AnimationClip& each : target.clips) {
    if (each.skeleton == skeleton && !clip) clip = &each;
  }
  Result<RetargetSide> side = prepareRetargetSide(target, skeleton, clip, {}, "target");
  EXPECT_TRUE(side.ok()) << side.error().toString();
  CharacterRetargetOptions characterOptions;
  characterOptions.retarget = options;
  Result<CharacterRetarget> run = retargetCharacter(source, 0, target, *side, characterOptions);
  EXPECT_TRUE(run.ok()) << run.error().toString();
  return std::move(*run);
}

RetargetOutputMetrics measured(const Character& source, const Character& output) {
  Result<RetargetOutputMetrics> metrics = measureRetargetOutput(source, 0, output, 0);
  EXPECT_TRUE(metrics.ok()) << metrics.error().toString();
  return metrics.ok() ? *metrics : RetargetOutputMetrics{};
}

ArmatureAnalysis analysisOf(const Character& character) {
  Result<ArmatureAnalysis> analysis = analyzeArmature(character, character.clips[0].skeleton);
  EXPECT_TRUE(analysis.ok()) << analysis.error().toString();
  return *analysis;
}

// The segments the divergence is averaged over (two per limb and the spine).
size_t segmentCount(const Character& source, const Character& output) {
  return matchParts(analysisOf(source), analysisOf(output)).segments.size();
}

// Every key of clip 0's rotation track of `limb`'s upper joint (shoulder or hip) turned by 90° about the
// normal of the limb's plane at that key, so that both bones of its two-bone core point 90° away from where
// they did. Needs the limb's joints keyed at the same times (a BVH or a baked clip).
void turnLimb(Character& character, LimbLabel label) {
  const ArmatureAnalysis analysis = analysisOf(character);
  const Limb& limb = analysis.limbs.limbs[static_cast<size_t>(analysis.limbs.find(label))];
  const std::optional<std::array<int, 3>> core =
      findTwoBoneCore(limb, analysis.restPositions, canonicalJointNames(analysis));
  ASSERT_TRUE(core);
  const int upper = limb.joints[static_cast<size_t>((*core)[0])];
  const int middle = limb.joints[static_cast<size_t>((*core)[1])];
  const int end = limb.joints[static_cast<size_t>((*core)[2])];
  AnimationClip& clip = character.clips[0];
  const AnimationClip original = clip;
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(clip.skeleton)];
  Track<Quat>& rotation = clip.tracksFor(upper).rotation;
  ASSERT_EQ(rotation.interpolation, Interpolation::kLinear);
  ASSERT_EQ(rotation.keyCount(), original.maxKeyCount());
  std::vector<Transform> world(static_cast<size_t>(skeleton.jointCount()));
  for (int k = 0; k < rotation.keyCount(); ++k) {
    computeWorldTransforms(skeleton.parents, samplePose(skeleton, original, rotation.times[k]).local, world);
    const Vec3 bone =
        world[static_cast<size_t>(middle)].translation - world[static_cast<size_t>(upper)].translation;
    Vec3 normal = bone.cross(world[static_cast<size_t>(end)].translation -
                             world[static_cast<size_t>(middle)].translation);
    if (normal.norm() < 1e-4f * bone.norm())
      normal =
          bone.cross(Vec3::UnitX()).norm() > 1e-3f ? bone.cross(Vec3::UnitX()) : bone.cross(Vec3::UnitY());
    const Vec3 axis = parentWorldRotation(skeleton.parents, world, upper).conjugate() * normal.normalized();
    rotation.values[static_cast<size_t>(k)] =
        (Quat(Eigen::AngleAxisf(0.5f * std::numbers::pi_v<float>, axis)) *
         rotation.values[static_cast<size_t>(k)])
            .normalized();
  }
}

// Clip 0's rotation tracks of the left and right legs exchanged, joint for joint.
void swapLegs(Character& character) {
  const ArmatureAnalysis analysis = analysisOf(character);
  const Limb& left = analysis.limbs.limbs[static_cast<size_t>(analysis.limbs.find(LimbLabel::kLegL))];
  const Limb& right = analysis.limbs.limbs[static_cast<size_t>(analysis.limbs.find(LimbLabel::kLegR))];
  ASSERT_EQ(left.jointCount(), right.jointCount());
  AnimationClip& clip = character.clips[0];
  for (int i = 0; i < left.jointCount(); ++i)
    std::swap(clip.tracksFor(left.joints[static_cast<size_t>(i)]).rotation,
              clip.tracksFor(right.joints[static_cast<size_t>(i)]).rotation);
}

// The joint carrying root motion lowered by `drop` metres along +Y (model space) at every key.
void lowerRoot(Character& character, int pelvis, float drop) {
  AnimationClip& clip = character.clips[0];
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(clip.skeleton)];
  std::vector<Transform> world(static_cast<size_t>(skeleton.jointCount()));
  computeWorldTransforms(skeleton.parents, skeleton.restPose, world);
  const int parent = skeleton.parents[static_cast<size_t>(pelvis)];
  Vec3 shift = -drop * Vec3::UnitY();
  if (parent != kNoParent)
    shift = (world[static_cast<size_t>(parent)].rotation.conjugate() * shift)
                .cwiseQuotient(world[static_cast<size_t>(parent)].scale);
  Track<Vec3>& translation = clip.tracksFor(pelvis).translation;
  ASSERT_FALSE(translation.empty());
  for (Vec3& value : translation.values) value += shift;
}

// CMU's walk onto the artist-skinned BCN_Epileptic, with and without contacts: on a native run the figures
// measured from the output agree with computeRetargetMetrics' from the record. Measured on 400 frames:
// divergence 6.1° (3.0° without contacts, 0.06° without IK: the IK bends knees to pinned feet and elbows to
// rescaled wrists), sliding 0.012 cm against 0.065 without contacts and the source's 0.058; planted gaps
// 0.0 and 3.1 cm (median) as the record's; penetration and acceleration equal to the record's; 344 contact
// frames against its 339 (clipFootContacts tests the toes, the retargeter the ankles).
TEST(RetargetOutputMetrics, CmuWalkOntoBcnAgreesWithTheRecord) {
  const Character walk = loadModel("BVH/01_01.bvh", 400);
  const Character bcn = loadModel("X/BCN_Epileptic.X");
  const CharacterRetarget run = retargetForMeasure(walk, bcn);
  RetargetOptions noContacts;
  noContacts.contacts.enabled = false;
  const CharacterRetarget free = retargetForMeasure(walk, bcn, noContacts);
  const RetargetMetrics record = computeRetargetMetrics(run.retargeter, run.record);
  const RetargetMetrics freeRecord = computeRetargetMetrics(free.retargeter, free.record);
  const RetargetOutputMetrics m = measured(walk, run.character);
  const RetargetOutputMetrics f = measured(walk, free.character);

  EXPECT_EQ(m.frames, record.frames);
  EXPECT_NEAR(m.contactFrames, record.contactFrames, 0.05 * record.contactFrames);
  EXPECT_LT(m.divergenceMeanDeg, 10.0);
  EXPECT_LT(m.footSlidingCm, f.footSlidingCm);
  EXPECT_LT(m.footSlidingCm, m.sourceFootSlidingCm);
  for (const auto& [output, expected] : {std::pair{&m, &record}, std::pair{&f, &freeRecord}}) {
    EXPECT_NEAR(output->plantedFootGapMedianCm, 100.0 * expected->plantedFootGapMedian, 0.2);
    EXPECT_NEAR(output->floorPenetrationMaxCm, 100.0 * expected->floorPenetrationMax, 0.01);
    EXPECT_NEAR(output->accelerationMean, expected->jitter, 1e-3 * expected->jitter);
    EXPECT_LT(output->boneLengthChangeMaxMm, 0.01);
  }
  EXPECT_GT(f.plantedFootGapMedianCm, 1.0) << "without contacts the planted feet leave the floor";
}

// The retargeter aligns rest poses: CMU's T-pose walk on an A-pose humanoid, imitated without IK, keeps every
// segment's direction; with IK and contacts the feet stand on the humanoid's floor. Measured: 0.0009° without
// IK, 2.7° with it; planted gap 0.0 cm, penetration 0.05 cm.
TEST(RetargetOutputMetrics, TPoseWalkOntoAnAPoseHumanoid) {
  const Character walk = loadModel("BVH/01_01.bvh", 400);
  const Character humanoid = aPoseHumanoid();
  RetargetOptions imitation;
  imitation.ik.enabled = false;
  const RetargetOutputMetrics imitated =
      measured(walk, retargetForMeasure(walk, humanoid, imitation).character);
  EXPECT_LT(imitated.divergenceMeanDeg, 1.0);
  const RetargetOutputMetrics m = measured(walk, retargetForMeasure(walk, humanoid).character);
  EXPECT_LT(m.divergenceMeanDeg, 10.0);
  EXPECT_LT(m.plantedFootGapMedianCm, 0.5);
  EXPECT_LT(m.floorPenetrationMaxCm, 1.0);
}

// The source measured against itself: nothing diverges, and its ankles slide as much as its own.
TEST(RetargetOutputMetrics, TheSourceAgainstItself) {
  const Character walk = loadModel("BVH/01_01.bvh", 400);
  const RetargetOutputMetrics m = measured(walk, walk);
  EXPECT_EQ(m.frames, 400);
  EXPECT_GT(m.contactFrames, 100);
  EXPECT_EQ(m.divergenceMeanDeg, 0.0);
  EXPECT_EQ(m.divergenceMaxDeg, 0.0);
  EXPECT_GT(m.footSlidingCm, 0.0);
  EXPECT_DOUBLE_EQ(m.footSlidingCm, m.sourceFootSlidingCm);
  EXPECT_LT(m.boneLengthChangeMaxMm, 0.01);
  ASSERT_EQ(m.divergenceDeg.size(), 400u);
  ASSERT_EQ(m.lowestFootHeightCm.size(), 400u);
  ASSERT_EQ(m.times.size(), 400u);
}

// One arm turned 90° in its plane: its two segments diverge by 90° in every frame, on the source itself and
// on a retargeted output (whose own divergence the turn adds to or takes from, a few degrees per segment).
TEST(RetargetOutputMetrics, AnArmTurnedNinetyDegreesDiverges) {
  const Character walk = loadModel("BVH/01_01.bvh", 400);
  const double segments = static_cast<double>(segmentCount(walk, walk));
  EXPECT_EQ(segments, 9.0);
  Character turned = walk;
  turnLimb(turned, LimbLabel::kArmL);
  const RetargetOutputMetrics self = measured(walk, turned);
  EXPECT_NEAR(self.divergenceMeanDeg, 2.0 * 90.0 / segments, 1e-3);
  EXPECT_NEAR(self.divergenceMaxDeg, 90.0, 1e-3);
  EXPECT_DOUBLE_EQ(self.footSlidingCm, self.sourceFootSlidingCm);

  const Character bcn = loadModel("X/BCN_Epileptic.X");
  Character output = retargetForMeasure(walk, bcn).character;
  const RetargetOutputMetrics before = measured(walk, output);
  turnLimb(output, LimbLabel::kArmL);
  const RetargetOutputMetrics after = measured(walk, output);
  // Each arm segment's new angle is 90° ± its old one (at most the old maximum): the mean rises by at most
  // 2 · 90° / segments and at least that less four old maxima. Measured: 17.3° (the left arm's own 5.3° and
  // 6.9° lay in its plane and the turn took them off: 6.1° → 23.4°), the old maximum 18.2°.
  const double rise = after.divergenceMeanDeg - before.divergenceMeanDeg;
  EXPECT_LE(rise, 2.0 * 90.0 / segments + 1e-3);
  EXPECT_GE(rise, (2.0 * 90.0 - 4.0 * before.divergenceMaxDeg) / segments);
  EXPECT_NEAR(after.divergenceMaxDeg, 90.0, before.divergenceMaxDeg);
  EXPECT_NEAR(after.footSlidingCm, before.footSlidingCm, 1e-9);
}

// The legs' rotations exchanged: the output's feet move and lift while the source's stand, and the legs
// diverge. Measured: sliding 0.16 cm per contact frame against the source's 0.053, planted feet 15.7 cm above
// the floor (median), divergence 15.6°.
TEST(RetargetOutputMetrics, SwappedLegsSlideAndDiverge) {
  const Character walk = loadModel("BVH/01_01.bvh", 400);
  Character swapped = walk;
  swapLegs(swapped);
  const RetargetOutputMetrics m = measured(walk, swapped);
  EXPECT_GT(m.footSlidingCm, 2.0 * m.sourceFootSlidingCm);
  EXPECT_GT(m.plantedFootGapMedianCm, 10.0);
  EXPECT_GT(m.divergenceMeanDeg, 10.0);
}

// The root 10 cm lower: every frame's feet 10 cm lower, the planted ones 10 cm under the floor.
TEST(RetargetOutputMetrics, ALoweredRootGoesThroughTheFloor) {
  const Character walk = loadModel("BVH/01_01.bvh", 400);
  const Character bcn = loadModel("X/BCN_Epileptic.X");
  const CharacterRetarget run = retargetForMeasure(walk, bcn);
  Character output = run.character;
  const RetargetOutputMetrics before = measured(walk, output);
  lowerRoot(output, run.retargeter.targetPelvis(), 0.1f);
  const RetargetOutputMetrics after = measured(walk, output);
  ASSERT_EQ(after.lowestFootHeightCm.size(), before.lowestFootHeightCm.size());
  for (size_t f = 0; f < after.lowestFootHeightCm.size(); ++f)
    ASSERT_NEAR(after.lowestFootHeightCm[f], before.lowestFootHeightCm[f] - 10.0f, 0.01f) << "frame " << f;
  EXPECT_NEAR(after.floorPenetrationMaxCm, before.floorPenetrationMaxCm + 10.0, 0.01);
  EXPECT_NEAR(after.plantedFootGapMedianCm, 10.0, 0.5);
  EXPECT_NEAR(after.divergenceMeanDeg, before.divergenceMeanDeg, 1e-4);
  EXPECT_NEAR(after.footSlidingCm, before.footSlidingCm, 1e-4);
}

// An output written to a file and read back measures as it did in memory; one sampled faster than the source
// is measured at the source's rate.
TEST(RetargetOutputMetrics, MeasuredFromTheWrittenFile) {
  const Character walk = loadModel("BVH/01_01.bvh", 400);
  const Character bcn = loadModel("X/BCN_Epileptic.X");
  const Character output = retargetForMeasure(walk, bcn).character;
  const RetargetOutputMetrics inMemory = measured(walk, output);
  const std::string path = testing::outputDir("retarget_output_metrics") + "/01_01_on_bcn.glb";
  ASSERT_TRUE(saveCharacter(output, path).ok());
  Result<Character> reloaded = loadCharacter(path);
  ASSERT_TRUE(reloaded.ok()) << reloaded.error().toString();
  const RetargetOutputMetrics fromFile = measured(walk, *reloaded);
  EXPECT_EQ(fromFile.frames, inMemory.frames);
  EXPECT_NEAR(fromFile.divergenceMeanDeg, inMemory.divergenceMeanDeg, 0.05);
  EXPECT_NEAR(fromFile.footSlidingCm, inMemory.footSlidingCm, 0.01);
  EXPECT_NEAR(fromFile.plantedFootGapMedianCm, inMemory.plantedFootGapMedianCm, 0.05);
  EXPECT_NEAR(fromFile.floorPenetrationMaxCm, inMemory.floorPenetrationMaxCm, 0.05);

  Character faster = output;
  Result<AnimationClip> resampled =
      resampleClip(faster.skeletons[static_cast<size_t>(faster.clips[0].skeleton)], faster.clips[0], 480.0f);
  ASSERT_TRUE(resampled.ok());
  faster.clips[0] = *resampled;
  const RetargetOutputMetrics atSourceRate = measured(walk, faster);
  EXPECT_NEAR(atSourceRate.frames, inMemory.frames, 1);
  EXPECT_NEAR(atSourceRate.divergenceMeanDeg, inMemory.divergenceMeanDeg, 0.05);
}

TEST(RetargetOutputMetrics, ErrorsSayWhatIsMissing) {
  const Character walk = loadModel("BVH/01_01.bvh", 40);
  const auto code = [](const Result<RetargetOutputMetrics>& result) {
    EXPECT_FALSE(result.ok());
    return result.ok() ? ErrorCode::kIo : result.error().code;
  };
  EXPECT_EQ(code(measureRetargetOutput(walk, 1, walk, 0)), ErrorCode::kUsage);
  EXPECT_EQ(code(measureRetargetOutput(walk, 0, walk, -1)), ErrorCode::kUsage);
  Character withoutClip = walk;
  withoutClip.clips.clear();
  EXPECT_EQ(code(measureRetargetOutput(walk, 0, withoutClip, 0)), ErrorCode::kInvalidData);
  Character withoutSkeleton = walk;
  withoutSkeleton.skeletons.clear();
  EXPECT_EQ(code(measureRetargetOutput(walk, 0, withoutSkeleton, 0)), ErrorCode::kInvalidData);

  Character stick;
  stick.skeletons.emplace_back();
  Skeleton& chain = stick.skeletons[0];
  chain.name = "stick";
  int joint = chain.addJoint("a", kNoParent, Transform{});
  for (const char* name : {"b", "c"}) joint = chain.addJoint(name, joint, Transform{Vec3(0.0f, 0.3f, 0.0f)});
  stick.clips.push_back(AnimationClip{"idle", 0, {}});
  Result<RetargetOutputMetrics> legless = measureRetargetOutput(walk, 0, stick, 0);
  ASSERT_FALSE(legless.ok());
  EXPECT_EQ(legless.error().code, ErrorCode::kInvalidData);
  EXPECT_NE(legless.error().message.find("two legs"), std::string::npos) << legless.error().toString();
}

TEST(RetargetOutputMetrics, JsonHoldsTheScalars) {
  RetargetOutputMetrics metrics;
  metrics.frames = 3;
  metrics.divergenceMeanDeg = 2.5;
  metrics.times = {0.0f, 0.1f, 0.2f};
  const nlohmann::json json = toJson(metrics);
  EXPECT_EQ(json["frames"], 3);
  EXPECT_EQ(json["divergenceMeanDeg"], 2.5);
  EXPECT_FALSE(json.contains("times"));
  for (const auto& [key, value] : json.items()) EXPECT_TRUE(value.is_number()) << key;
}

}  // namespace rigforge::retarget_output_test
