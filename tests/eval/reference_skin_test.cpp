#include "rigforge/eval/reference_skin.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "rigforge/eval/reference_skin_report.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "support/skinned_humanoid.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// A rotation track turning `joint` from its rest rotation by up to `degrees` about `axis` over one second.
JointTracks swing(const Skeleton& skeleton, HumanoidJoint joint, const Vec3& axis, float degrees) {
  JointTracks tracks;
  tracks.joint = static_cast<int>(joint);
  const Quat rest = skeleton.restPose[static_cast<size_t>(tracks.joint)].rotation;
  for (int k = 0; k <= 10; ++k) {
    const float t = 0.1f * static_cast<float>(k);
    tracks.rotation.times.push_back(t);
    tracks.rotation.values.push_back(rest *
                                     Quat(Eigen::AngleAxisf(degrees * t * 3.14159265f / 180.0f, axis)));
  }
  return tracks;
}

// A synthetic humanoid skinned by `method` on its true skeleton, with a clip raising the left arm, bending
// the right knee and turning the chest: the "artist's" skin of these tests.
Character skinnedHumanoid(WeightsMethod method) {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.02f;
  Character character = testing::skinnedSyntheticHumanoid(params, method);
  AnimationClip clip;
  clip.name = "moves";
  const Skeleton& skeleton = character.skeletons[0];
  clip.tracks.push_back(swing(skeleton, HumanoidJoint::kSpine1, Vec3::UnitY(), 40.0f));
  clip.tracks.push_back(swing(skeleton, HumanoidJoint::kLeftArm, Vec3::UnitX(), 80.0f));
  clip.tracks.push_back(swing(skeleton, HumanoidJoint::kRightLeg, Vec3::UnitX(), 90.0f));
  character.clips.push_back(std::move(clip));
  return character;
}

ReferenceSkinOptions onlyMethod(WeightsMethod method) {
  ReferenceSkinOptions options;
  options.framesPerClip = 6;
  options.methods.push_back({toString(method), {}});
  options.methods.back().weights.method = method;
  return options;
}

TEST(ReferenceSkin, TheReferencesOwnMethodReproducesItAndAnotherDoesNot) {
  const Character heat = skinnedHumanoid(WeightsMethod::kHeat);
  Result<ReferenceSkinEvaluation> same = evaluateAgainstReferenceSkin(heat, onlyMethod(WeightsMethod::kHeat));
  ASSERT_TRUE(same.ok()) << same.error().toString();
  ASSERT_EQ(same->methods.size(), 1u);
  const ReferenceSkinMethodResult& again = same->methods[0];
  ASSERT_TRUE(again.error.empty()) << again.error;
  EXPECT_EQ(same->frames, 6);
  EXPECT_EQ(same->clips, std::vector<std::string>{"moves"});
  EXPECT_EQ(same->deformingJoints, kHumanoidJointCount);
  // Re-weighted at the bind pose: the same joints to float rounding, so the same skin.
  EXPECT_LT(again.whole.maxPercent, 0.01);
  EXPECT_EQ(again.whole.tornVertices, again.whole.referenceTornVertices);
  EXPECT_EQ(again.whole.verticesBeyond, 0);

  Result<ReferenceSkinEvaluation> other =
      evaluateAgainstReferenceSkin(heat, onlyMethod(WeightsMethod::kNearest));
  ASSERT_TRUE(other.ok());
  const SkinComparison& nearest = other->methods[0].whole;
  EXPECT_GT(nearest.meanPercent, 20 * again.whole.meanPercent + 0.01);
  EXPECT_GT(nearest.maxPercent, 0.5);
}

TEST(ReferenceSkin, RegionsPartitionTheMeshAndNameEveryPartOfAMixamoNamedBody) {
  const Character heat = skinnedHumanoid(WeightsMethod::kHeat);
  Result<ReferenceSkinEvaluation> result =
      evaluateAgainstReferenceSkin(heat, onlyMethod(WeightsMethod::kNearest));
  ASSERT_TRUE(result.ok());
  const std::array<int, kBodyRegionCount>& sizes = result->regionVertices;
  EXPECT_EQ(std::accumulate(sizes.begin(), sizes.end(), 0), result->vertices);
  EXPECT_EQ(sizes[static_cast<size_t>(BodyRegion::kOther)], 0);
  for (BodyRegion region :
       {BodyRegion::kHead, BodyRegion::kTorso, BodyRegion::kUpperArms, BodyRegion::kForearms,
        BodyRegion::kHands, BodyRegion::kThighs, BodyRegion::kShins, BodyRegion::kFeet})
    EXPECT_GT(sizes[static_cast<size_t>(region)], 50) << toString(region);
  const ReferenceSkinMethodResult& method = result->methods[0];
  int torn = 0, beyond = 0;
  double farthest = 0.0;
  for (int r = 0; r < kBodyRegionCount; ++r) {
    const SkinComparison& region = method.regions[static_cast<size_t>(r)];
    EXPECT_EQ(region.vertices, sizes[static_cast<size_t>(r)]);
    torn += region.tornVertices;
    beyond += region.verticesBeyond;
    farthest = std::max(farthest, region.max);
  }
  EXPECT_EQ(torn, method.whole.tornVertices);
  EXPECT_EQ(beyond, method.whole.verticesBeyond);
  EXPECT_DOUBLE_EQ(farthest, method.whole.max);
  // Nothing moves the feet or the head's far side apart: the moved joints' regions differ most.
  EXPECT_GT(method.regions[static_cast<size_t>(BodyRegion::kUpperArms)].meanPercent,
            method.regions[static_cast<size_t>(BodyRegion::kFeet)].meanPercent);
}

TEST(ReferenceSkin, RefusesAMeshWithoutASkinOrAClip) {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.03f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid.ok());
  Result<ReferenceSkinEvaluation> bare = evaluateAgainstReferenceSkin(toCharacter(*humanoid));
  ASSERT_FALSE(bare.ok());
  EXPECT_NE(bare.error().message.find("expected a skinned mesh"), std::string::npos) << bare.error().message;

  Character still = skinnedHumanoid(WeightsMethod::kNearest);
  still.clips.clear();
  Result<ReferenceSkinEvaluation> motionless = evaluateAgainstReferenceSkin(still);
  ASSERT_FALSE(motionless.ok());
  EXPECT_NE(motionless.error().message.find("to play the skins, found none"), std::string::npos);
}

ReferenceSkinMethod baranPopovicHeat() {
  ReferenceSkinMethod method{"heat, Baran & Popović", {}};
  method.weights.heat.heatConstant = 1.0;
  method.weights.heat.normalAlignment = 0.0f;
  return method;
}

// The default bone heat (c 4, normal alignment 1) against Baran & Popović's (c 1, plain distance) on a
// synthetic humanoid's designed skin: closer everywhere that counts.
TEST(ReferenceSkin, DefaultHeatIsCloserToASyntheticHumanoidsDesignedSkinThanBaranAndPopovics) {
  ReferenceSkinOptions options;
  options.framesPerClip = 8;
  options.methods = {{"heat", {}}, baranPopovicHeat()};
  Result<ReferenceSkinEvaluation> result =
      evaluateSyntheticReferenceSkin(2, 0.02f, "", testing::modelPath(""), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  EXPECT_EQ(result->name, "seed 2");
  EXPECT_EQ(result->clips, std::vector<std::string>{"01_01"});
  const SkinComparison& now = result->methods[0].whole;
  const SkinComparison& before = result->methods[1].whole;
  EXPECT_LT(now.meanPercent, 0.8 * before.meanPercent);
  EXPECT_LT(now.verticesBeyond, before.verticesBeyond);
  EXPECT_LT(now.tornVertices, before.tornVertices);
}

// BCN_Epileptic's artist skin, its own clip: bone heat is closer to it than nearest bone and tears far less,
// its regions come from the evaluation's BCN profile (no "other"), and the report names every region.
TEST(ReferenceSkin, BcnEpilepticsOwnSkin) {
  Result<Character> bcn = loadCharacter(testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(bcn.ok()) << bcn.error().toString();
  ReferenceSkinOptions options;
  options.framesPerClip = 12;
  Result<ReferenceSkinEvaluation> result = evaluateAgainstReferenceSkin(*bcn, options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  EXPECT_EQ(result->vertices, 15378);
  EXPECT_EQ(result->deformingJoints, 54);
  EXPECT_EQ(result->regionVertices[static_cast<size_t>(BodyRegion::kOther)], 0);
  ASSERT_EQ(result->methods.size(), 3u);
  const SkinComparison& heat = result->methods[0].whole;
  const SkinComparison& nearest = result->methods[2].whole;
  EXPECT_EQ(result->methods[0].method, "heat");
  EXPECT_GT(heat.referenceTornVertices, 0);
  EXPECT_LT(heat.tornVertices, nearest.tornVertices / 2);
  EXPECT_LT(heat.maxPercent, nearest.maxPercent);
  const std::string report = referenceSkinToMarkdown(std::span(&*result, 1));
  for (const char* region : {"| head |", "| torso |", "| thighs |", "| hands |"})
    EXPECT_NE(report.find(region), std::string::npos) << region;
  EXPECT_EQ(toJson(*result)["methods"][0]["regions"]["torso"]["vertices"],
            result->regionVertices[static_cast<size_t>(BodyRegion::kTorso)]);
}

// Where Baran & Popović's bone heat bleeds on BCN (the arms into the chest, the left hand's fingers into the
// thigh it rests by), the default heat keeps each bone to its part: half the mean distance, a third of the
// worst vertex, no more torn vertices than the artist's skin.
TEST(ReferenceSkin, DefaultHeatStopsTheBleedsOfBaranAndPopovicsOnBcn) {
  Result<Character> bcn = loadCharacter(testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(bcn.ok());
  ReferenceSkinOptions options;
  options.framesPerClip = 12;
  options.methods = {{"heat", {}}, baranPopovicHeat()};
  Result<ReferenceSkinEvaluation> result = evaluateAgainstReferenceSkin(*bcn, options);
  ASSERT_TRUE(result.ok());
  const ReferenceSkinMethodResult& now = result->methods[0];
  const ReferenceSkinMethodResult& before = result->methods[1];
  EXPECT_LT(now.whole.meanPercent, 0.6 * before.whole.meanPercent);
  EXPECT_LT(now.whole.maxPercent, before.whole.maxPercent / 3);
  EXPECT_LE(now.whole.tornVertices, now.whole.referenceTornVertices);
  const auto region = [](const ReferenceSkinMethodResult& method, BodyRegion r) {
    return method.regions[static_cast<size_t>(r)].meanPercent;
  };
  EXPECT_LT(region(now, BodyRegion::kTorso), 0.6 * region(before, BodyRegion::kTorso));
  EXPECT_LT(region(now, BodyRegion::kThighs), 0.3 * region(before, BodyRegion::kThighs));
}

}  // namespace
}  // namespace rigforge
