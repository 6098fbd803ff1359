#include "rigforge/rig/humanoid_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "non_humanoid_shapes.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/mesh_prepare.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"

namespace rigforge {
namespace {

Character characterOfShape(const IsoSurface& shape, const std::string& file) {
  Primitive primitive;
  primitive.positions = shape.positions;
  primitive.indices = shape.indices;
  primitive.normals = computeVertexNormals(shape.positions, shape.indices);
  Mesh mesh;
  mesh.primitives.push_back(std::move(primitive));
  Character character;
  character.meshes.push_back(std::move(mesh));
  character.source.file = file;
  return character;
}

// The check on a shape brought into RigForge's frame as rigCharacter brings it.
Result<HumanoidConfidence> assessPrepared(const IsoSurface& shape) {
  Result<PreparedMesh> prepared = prepareMesh(shape.positions, shape.indices);
  if (!prepared) return prepared.error();
  return assessHumanoid(prepared->canonicalPositions(), prepared->indices);
}

TEST(HumanoidCheck, SyntheticHumanoidsHaveTwoLegsTwoArmsAndAHead) {
  for (SyntheticHumanoidParams params : {aPose(), tPose()}) {
    params.voxelSize = 0.015f;
    Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
    ASSERT_TRUE(humanoid) << humanoid.error().toString();
    Result<HumanoidConfidence> check =
        assessHumanoid(humanoid->mesh.positions, humanoid->mesh.indices, humanoid->jointPositions);
    ASSERT_TRUE(check) << check.error().toString();
    EXPECT_EQ(check->legs, 2) << check->found();
    EXPECT_EQ(check->arms, 2) << check->found();
    EXPECT_EQ(check->heads, 1) << check->found();
    EXPECT_GT(check->score, 0.9f) << check->summary();
    EXPECT_EQ(check->cues.size(), 6u);
  }
}

TEST(HumanoidCheck, RandomSyntheticHumanoidsPass) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    Result<SyntheticHumanoid> humanoid = generateHumanoid(randomHumanoidParams(seed, 0.015f));
    ASSERT_TRUE(humanoid) << humanoid.error().toString();
    Result<HumanoidConfidence> check = assessHumanoid(humanoid->mesh.positions, humanoid->mesh.indices);
    ASSERT_TRUE(check) << check.error().toString();
    EXPECT_GE(check->score, kHumanoidThreshold) << "seed " << seed << ": " << check->summary();
  }
}

TEST(HumanoidCheck, BonesOutsideTheBodyLowerTheScore) {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.015f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid);
  std::vector<Vec3> away = humanoid->jointPositions;
  for (Vec3& joint : away) joint += Vec3(2.0f, 0.0f, 0.0f);
  Result<HumanoidConfidence> inside =
      assessHumanoid(humanoid->mesh.positions, humanoid->mesh.indices, humanoid->jointPositions);
  Result<HumanoidConfidence> outside = assessHumanoid(humanoid->mesh.positions, humanoid->mesh.indices, away);
  ASSERT_TRUE(inside && outside);
  EXPECT_EQ(inside->cues.back().name, "joints inside");
  EXPECT_GT(inside->cues.back().score, 0.9f) << inside->cues.back().found;
  EXPECT_EQ(outside->cues.back().score, 0.0f) << outside->cues.back().found;
  EXPECT_LT(outside->score, inside->score);
}

// A fitted skeleton can lower the score or raise it by its one more cue, never above bestWithJoints: the
// bound the native rigger refuses by before it fits.
TEST(HumanoidCheck, NoSkeletonScoresAboveTheBoundOfTheMeshAlone) {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.015f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid);
  Result<HumanoidCheck> check = HumanoidCheck::build(humanoid->mesh.positions, humanoid->mesh.indices);
  ASSERT_TRUE(check) << check.error().toString();
  std::vector<Vec3> low = humanoid->jointPositions;  // the head between the shoulders
  low[static_cast<size_t>(HumanoidJoint::kHead)].y() = low[static_cast<size_t>(HumanoidJoint::kLeftArm)].y();
  std::vector<Vec3> away = humanoid->jointPositions;
  for (Vec3& joint : away) joint += Vec3(2.0f, 0.0f, 0.0f);
  const float bound = check->bestWithJoints();
  EXPECT_GE(bound, check->meshOnly().score);
  for (const std::vector<Vec3>* joints : {&humanoid->jointPositions, &low, &away}) {
    const HumanoidConfidence with = check->withJoints(*joints);
    EXPECT_LE(with.score, bound + 1e-6f) << with.summary();
    Result<HumanoidConfidence> once =
        assessHumanoid(humanoid->mesh.positions, humanoid->mesh.indices, *joints);
    ASSERT_TRUE(once);
    EXPECT_EQ(once->score, with.score);
  }
  EXPECT_LT(check->withJoints(low).score, check->withJoints(humanoid->jointPositions).score);
}

struct NonHumanoid {
  const char* name;
  IsoSurface shape;
};

std::vector<NonHumanoid> nonHumanoids() {
  return {{"box", testing::boxShape(Vec3(0.6f, 0.5f, 0.4f))},
          {"ball", testing::ballShape(0.5f)},
          {"quadruped", testing::quadrupedShape(11)},
          {"spider", testing::spiderShape(8)}};
}

TEST(HumanoidCheck, NonHumanoidsScoreBelowTheThreshold) {
  for (const NonHumanoid& each : nonHumanoids()) {
    ASSERT_FALSE(each.shape.indices.empty()) << each.name;
    Result<HumanoidConfidence> check = assessPrepared(each.shape);
    ASSERT_TRUE(check) << each.name << ": " << check.error().toString();
    std::printf("%s: %s; %s\n", each.name, check->summary().c_str(), check->found().c_str());
    EXPECT_LT(check->score, kHumanoidThreshold) << each.name << ": " << check->summary();
  }
}

TEST(HumanoidCheck, TheRiggerRefusesNonHumanoidsNamingWhatItFound) {
  NativeHumanoidRigger rigger;
  CharacterRigOptions options;
  options.rig.weights.method = WeightsMethod::kNearest;
  for (const NonHumanoid& each : nonHumanoids()) {
    const std::string file = std::string(each.name) + ".obj";
    Result<CharacterRig> rig = rigCharacter(characterOfShape(each.shape, file), rigger, options);
    ASSERT_FALSE(rig) << each.name << " was rigged";
    EXPECT_EQ(rig.error().file, file);
    EXPECT_NE(rig.error().message.find("expected a humanoid (one head, two arms, two legs), found"),
              std::string::npos)
        << rig.error().message;
    // Refused by the mesh alone, before a skeleton was fitted (a solid box took 14 s in the fitter).
    EXPECT_EQ(rig.error().message.find("the fitter"), std::string::npos) << rig.error().message;
  }
}

TEST(HumanoidCheck, ForceRigsTheSpiderWithAWarning) {
  NativeHumanoidRigger rigger;
  CharacterRigOptions options;
  options.rig.weights.method = WeightsMethod::kNearest;
  const Character spider = characterOfShape(testing::spiderShape(8), "spider.obj");
  Result<CharacterRig> refused = rigCharacter(spider, rigger, options);
  ASSERT_FALSE(refused);
  options.rig.force = true;
  Result<CharacterRig> forced = rigCharacter(spider, rigger, options);
  ASSERT_TRUE(forced) << forced.error().toString();
  EXPECT_NE(refused.error().message.find("--force rigs anyway"), std::string::npos)
      << refused.error().message;
  ASSERT_TRUE(forced->report.humanoid.has_value());
  EXPECT_LT(forced->report.humanoid->score, kHumanoidThreshold);
  ASSERT_FALSE(forced->report.warnings.empty());
  EXPECT_NE(forced->report.warnings.front().find("forced"), std::string::npos);
  EXPECT_EQ(forced->character.skeletons.front().jointCount(), kHumanoidJointCount);
}

}  // namespace
}  // namespace rigforge
