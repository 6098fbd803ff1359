#include "rigforge/kinematics/character_transform.hpp"

#include <gtest/gtest.h>

#include "support/test_math.hpp"
#include "synthetic_character.hpp"

namespace rigforge {
namespace {

using testing::kHalfPi;

std::vector<Vec3> transformed(const std::vector<Vec3>& points, const CharacterTransform& change) {
  std::vector<Vec3> result;
  for (const Vec3& p : points)
    result.push_back(change.translation + change.rotation * change.scale.cwiseProduct(p));
  return result;
}

// Every key time of the clip.
std::vector<float> keyTimes(const AnimationClip& clip) {
  std::vector<float> times;
  for (const JointTracks& tracks : clip.tracks) {
    times.insert(times.end(), tracks.translation.times.begin(), tracks.translation.times.end());
    times.insert(times.end(), tracks.rotation.times.begin(), tracks.rotation.times.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

CharacterTransform someChange(const Vec3& scale) {
  CharacterTransform change;
  change.rotation = Quat(Eigen::AngleAxisf(0.7f, Vec3(1, 2, -0.5f).normalized()));
  change.scale = scale;
  change.translation = Vec3(0.3f, -1.2f, 2.0f);
  return change;
}

TEST(CharacterTransform, UniformScaleRotationTranslationIsExactInEveryFrame) {
  testing::SyntheticOptions options;
  options.jointScales = true;
  const Character before = testing::makeSyntheticCharacter(options);
  Character after = before;
  const CharacterTransform change = someChange(Vec3::Constant(1.7f));
  ASSERT_TRUE(applyCharacterTransform(after, change).ok());
  ASSERT_TRUE(after.validate().ok());
  ASSERT_EQ(after.source.conversions.size(), 1u);
  EXPECT_NE(after.source.conversions[0].find("scale (1.7, 1.7, 1.7)"), std::string::npos)
      << after.source.conversions[0];
  // Between keys too: sample at 120 Hz over a clip keyed at 30 Hz, and outside the range.
  for (int step = -4; step <= 125; ++step) {
    const float time = static_cast<float>(step) / 120.0f;
    const std::vector<Pose> oldPoses = testing::clipPoses(before, 0, time);
    const std::vector<Pose> newPoses = testing::clipPoses(after, 0, time);
    const std::vector<Vec3> expectedJoints =
        transformed(testing::jointPositions(before, oldPoses[0]), change);
    EXPECT_LT(testing::maxDistance(testing::jointPositions(after, newPoses[0]), expectedJoints), 2e-5f)
        << time;
    std::vector<Vec3> oldNormals, newNormals;
    const std::vector<Vec3> expectedVertices =
        transformed(testing::worldVertices(before, oldPoses, &oldNormals), change);
    const std::vector<Vec3> vertices = testing::worldVertices(after, newPoses, &newNormals);
    EXPECT_LT(testing::maxDistance(vertices, expectedVertices), 2e-5f) << time;
    std::vector<Vec3> rotatedNormals;
    for (const Vec3& normal : oldNormals) rotatedNormals.push_back(change.rotation * normal);
    EXPECT_LT(testing::maxDistance(newNormals, rotatedNormals), 1e-4f) << time;
  }
}

TEST(CharacterTransform, PerAxisScaleIsExactAtRestAndForJointPositionsAtKeys) {
  const Character before = testing::makeSyntheticCharacter();
  Character after = before;
  const CharacterTransform change = someChange(Vec3(0.5f, 2.0f, 1.25f));
  ASSERT_TRUE(applyCharacterTransform(after, change).ok());
  ASSERT_TRUE(after.validate().ok());
  // Rest pose: joints, skinned and rigid vertices all exact, normals by the inverse transpose.
  std::vector<Vec3> oldNormals, newNormals;
  const std::vector<Vec3> restBefore =
      testing::worldVertices(before, testing::restPoses(before), &oldNormals);
  const std::vector<Vec3> restAfter = testing::worldVertices(after, testing::restPoses(after), &newNormals);
  EXPECT_LT(testing::maxDistance(restAfter, transformed(restBefore, change)), 2e-5f);
  const Mat3 normalMatrix = change.rotation.toRotationMatrix() * change.scale.cwiseInverse().asDiagonal();
  for (size_t i = 0; i < oldNormals.size(); ++i) {
    EXPECT_LT((newNormals[i] - (normalMatrix * oldNormals[i]).normalized()).norm(), 1e-4f) << "vertex " << i;
  }
  EXPECT_LT(testing::maxDistance(
                testing::jointPositions(after, Pose::rest(after.skeletons[0])),
                transformed(testing::jointPositions(before, Pose::rest(before.skeletons[0])), change)),
            2e-5f);
  // Every key time: joint positions exact.
  for (float time : keyTimes(before.clips[0])) {
    const std::vector<Vec3> expected =
        transformed(testing::jointPositions(before, testing::clipPoses(before, 0, time)[0]), change);
    EXPECT_LT(
        testing::maxDistance(testing::jointPositions(after, testing::clipPoses(after, 0, time)[0]), expected),
        2e-5f)
        << time;
  }
}

TEST(CharacterTransform, PerAxisScaleWithoutTranslationTracksAddsThem) {
  testing::SyntheticOptions options;
  options.translationTracks = false;
  const Character before = testing::makeSyntheticCharacter(options);
  Character after = before;
  const CharacterTransform change = someChange(Vec3(1.0f, 3.0f, 0.5f));
  ASSERT_TRUE(applyCharacterTransform(after, change).ok());
  ASSERT_NE(after.clips[0].findTracks(5), nullptr);
  EXPECT_FALSE(after.clips[0].findTracks(5)->translation.empty());
  for (float time : keyTimes(before.clips[0])) {
    const std::vector<Vec3> expected =
        transformed(testing::jointPositions(before, testing::clipPoses(before, 0, time)[0]), change);
    EXPECT_LT(
        testing::maxDistance(testing::jointPositions(after, testing::clipPoses(after, 0, time)[0]), expected),
        2e-5f)
        << time;
  }
}

TEST(CharacterTransform, RigidMeshOnANodeFollowsItsNode) {
  const Character before = testing::makeSyntheticCharacter();
  Character after = before;
  const CharacterTransform change = someChange(Vec3::Constant(0.25f));
  ASSERT_TRUE(applyCharacterTransform(after, change).ok());
  // The hat hangs from a joint: it keeps its node and its vertices shrink in the node's own space.
  EXPECT_EQ(after.instances[1].node, before.instances[1].node);
  EXPECT_LT((after.meshes[1].primitives[0].positions[0] - 0.25f * before.meshes[1].primitives[0].positions[0])
                .norm(),
            1e-6f);
}

TEST(CharacterTransform, SharedMeshWithDifferentPlacementsIsDuplicated) {
  Character before = testing::makeSyntheticCharacter();
  before.instances.push_back(MeshInstance{1, 0, -1, -1});  // the hat again, at the origin
  Character after = before;
  const CharacterTransform change = someChange(Vec3::Constant(2.0f));
  ASSERT_TRUE(applyCharacterTransform(after, change).ok());
  ASSERT_EQ(after.meshes.size(), 3u);
  EXPECT_EQ(after.instances[2].mesh, 2);
  EXPECT_LT(
      testing::maxDistance(testing::worldVertices(after, testing::restPoses(after)),
                           transformed(testing::worldVertices(before, testing::restPoses(before)), change)),
      2e-5f);
}

TEST(CharacterTransform, CentimetresZUpToMetresYUp) {
  // A character built in centimetres with +Z up: after conversion it is 100 times smaller and +Y up.
  Character character;
  Skeleton& skeleton = character.skeletons.emplace_back();
  skeleton.addJoint("hips", kNoParent, Transform{Vec3(0, 0, 100)});
  skeleton.addJoint("head", 0, Transform{Vec3(0, 0, 70)});
  skeleton.addJoint("nose", 1, Transform{Vec3(0, -10, 0)});  // Z-up files face −Y
  AnimationClip& clip = character.clips.emplace_back();
  clip.tracksFor(0).translation.times = {0.0f, 1.0f};
  clip.tracksFor(0).translation.values = {Vec3(0, 0, 100), Vec3(50, 0, 100)};
  clip.tracksFor(1).translation.times = {0.0f};
  clip.tracksFor(1).translation.values = {Vec3(0, 0, 80)};
  ASSERT_TRUE(convertUnitsAndAxes(character, 0.01f, UpAxis::kZ).ok());
  const std::vector<Vec3> rest =
      computeJointPositions(character.skeletons[0], Pose::rest(character.skeletons[0]));
  EXPECT_LT((rest[0] - Vec3(0, 1.0f, 0)).norm(), 1e-6f);
  EXPECT_LT((rest[1] - Vec3(0, 1.7f, 0)).norm(), 1e-6f);
  EXPECT_LT((rest[2] - Vec3(0, 1.7f, 0.1f)).norm(), 1e-6f);  // facing +Z
  const std::vector<Vec3> end = computeJointPositions(
      character.skeletons[0], samplePose(character.skeletons[0], character.clips[0], 1.0f));
  EXPECT_LT((end[0] - Vec3(0.5f, 1.0f, 0)).norm(), 1e-6f);
  EXPECT_LT((end[1] - Vec3(0.5f, 1.8f, 0)).norm(), 1e-6f);
  ASSERT_EQ(character.source.conversions.size(), 1u);
  EXPECT_NE(character.source.conversions[0].find("+Z"), std::string::npos) << character.source.conversions[0];
}

TEST(CharacterTransform, OtherUpAxes) {
  for (const auto& [axis, up] :
       {std::pair{UpAxis::kNegZ, Vec3(0, 0, -1)}, std::pair{UpAxis::kX, Vec3(1, 0, 0)}}) {
    Character character;
    character.skeletons.emplace_back().addJoint("top", kNoParent, Transform{up});
    ASSERT_TRUE(convertUnitsAndAxes(character, 1.0f, axis).ok());
    EXPECT_LT((character.skeletons[0].restPose[0].translation - Vec3::UnitY()).norm(), 1e-6f)
        << toString(axis);
  }
  Character unchanged = testing::makeSyntheticCharacter();
  ASSERT_TRUE(convertUnitsAndAxes(unchanged, 1.0f, UpAxis::kY).ok());
  EXPECT_TRUE(unchanged.source.conversions.empty());
}

TEST(CharacterTransform, RejectsBadInput) {
  Character character = testing::makeSyntheticCharacter();
  const Character before = character;
  EXPECT_FALSE(applyCharacterTransform(character, someChange(Vec3(1, -1, 1))).ok());
  EXPECT_FALSE(applyCharacterTransform(character, someChange(Vec3(1, 0, 1))).ok());
  CharacterTransform notFinite;
  notFinite.translation.x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(applyCharacterTransform(character, notFinite).ok());
  EXPECT_FALSE(convertUnitsAndAxes(character, 0.0f, UpAxis::kY).ok());
  character.skins[0].joints[0] = 99;
  EXPECT_FALSE(applyCharacterTransform(character, someChange(Vec3::Ones())).ok());
  EXPECT_EQ(character.meshes[0].primitives[0].positions, before.meshes[0].primitives[0].positions);
  EXPECT_TRUE(character.source.conversions.empty());
}

TEST(CharacterTransform, RootCubicTangentsAreRotatedAndScaled) {
  Character character;
  character.skeletons.emplace_back().addJoint("root", kNoParent);
  Track<Vec3>& track = character.clips.emplace_back().tracksFor(0).translation;
  track.interpolation = Interpolation::kCubicSpline;
  track.times = {0.0f, 1.0f};
  track.values = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 0, 0)};
  const Character before = character;
  CharacterTransform change;
  change.rotation = Quat(Eigen::AngleAxisf(kHalfPi, Vec3::UnitY()));
  change.scale = Vec3::Constant(3.0f);
  change.translation = Vec3(0, 5, 0);
  ASSERT_TRUE(applyCharacterTransform(character, change).ok());
  for (float time : {0.1f, 0.5f, 0.8f}) {
    const Vec3 old = samplePose(before.skeletons[0], before.clips[0], time).local[0].translation;
    const Vec3 now = samplePose(character.skeletons[0], character.clips[0], time).local[0].translation;
    EXPECT_LT((now - (change.translation + change.rotation * (3.0f * old))).norm(), 1e-5f) << time;
  }
}

}  // namespace
}  // namespace rigforge
