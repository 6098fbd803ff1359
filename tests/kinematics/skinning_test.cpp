#include "rigforge/kinematics/skinning.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "support/test_math.hpp"
#include "synthetic_character.hpp"

namespace rigforge {
namespace {

using testing::expectNear;
using testing::kHalfPi;

Mat4 translationMatrix(const Vec3& offset) {
  Mat4 m = Mat4::Identity();
  m.topRightCorner<3, 1>() = offset;
  return m;
}

TEST(Skinning, HandComputedTwoBoneExample) {
  // Bone A at the origin, bone B bound at (1,0,0) and posed turned 90° about Z around its own origin.
  const Mat4 bendB = translationMatrix(Vec3(1, 0, 0)) *
                     Transform{Vec3::Zero(), Quat(Eigen::AngleAxisf(kHalfPi, Vec3::UnitZ()))}.matrix() *
                     translationMatrix(Vec3(-1, 0, 0));
  const std::vector<Mat4> skinMatrices{Mat4::Identity(), bendB};
  const std::vector<std::uint16_t> joints{0, 1, 0, 0, 1, 0, 0, 0};
  const std::vector<float> weights{0.5f, 0.5f, 0, 0, 1.0f, 0, 0, 0};
  const std::vector<Vec3> positions{Vec3(2, 0, 0), Vec3(2, 0, 0)};
  const std::vector<Vec3> normals{Vec3(0, 1, 0), Vec3(0, 1, 0)};
  const std::vector<Vec4> tangents{Vec4(1, 0, 0, -1), Vec4(1, 0, 0, 1)};
  std::vector<Vec3> outPositions(2), outNormals(2);
  std::vector<Vec4> outTangents(2);
  const SkinningJob job{4,       joints,       weights,    skinMatrices, positions,
                        normals, outPositions, outNormals, tangents,     outTangents};
  ASSERT_TRUE(job.validate().ok());
  job.run();
  // A keeps (2,0,0); B takes it to (1,1,0); half of each is (1.5, 0.5, 0).
  expectNear(outPositions[0], Vec3(1.5f, 0.5f, 0));
  expectNear(outPositions[1], Vec3(1, 1, 0));
  // The blended 3×3 is a 45° turn scaled by √½ in the xy plane: the normal turns by 45°.
  expectNear(outNormals[0], Vec3(-std::sqrt(0.5f), std::sqrt(0.5f), 0));
  expectNear(outNormals[1], Vec3(-1, 0, 0));
  expectNear(outTangents[0].head<3>(), Vec3(std::sqrt(0.5f), std::sqrt(0.5f), 0));
  EXPECT_EQ(outTangents[0].w(), -1.0f);
  expectNear(outTangents[1].head<3>(), Vec3(0, 1, 0));
}

TEST(Skinning, EightInfluences) {
  std::vector<Mat4> skinMatrices;
  for (int i = 0; i < 8; ++i) skinMatrices.push_back(translationMatrix(Vec3(static_cast<float>(i), 0, 0)));
  std::vector<std::uint16_t> joints{7, 6, 5, 4, 3, 2, 1, 0};
  std::vector<float> weights{0.3f, 0.2f, 0.15f, 0.1f, 0.1f, 0.08f, 0.05f, 0.02f};
  const std::vector<Vec3> positions{Vec3(0, 1, 2)};
  std::vector<Vec3> out(1);
  const SkinningJob job{8, joints, weights, skinMatrices, positions, {}, out, {}};
  ASSERT_TRUE(job.validate().ok());
  job.run();
  const float expectedX = 0.3f * 7 + 0.2f * 6 + 0.15f * 5 + 0.1f * 4 + 0.1f * 3 + 0.08f * 2 + 0.05f * 1;
  expectNear(out[0], Vec3(expectedX, 1, 2));
  // Any count from 1 to 8 works through the generic path: 3 influences here.
  const std::vector<std::uint16_t> three{1, 2, 3};
  const std::vector<float> threeWeights{0.5f, 0.25f, 0.25f};
  const SkinningJob odd{3, three, threeWeights, skinMatrices, positions, {}, out, {}};
  ASSERT_TRUE(odd.validate().ok());
  odd.run();
  expectNear(out[0], Vec3(0.5f + 0.5f + 0.75f, 1, 2));
}

TEST(Skinning, NormalsStayPerpendicularUnderNonUniformScale) {
  Mat4 stretch = Mat4::Identity();
  stretch(0, 0) = 2.0f;
  const std::vector<Mat4> skinMatrices{stretch};
  const std::vector<std::uint16_t> joints{0, 0, 0, 0};
  const std::vector<float> weights{1, 0, 0, 0};
  const std::vector<Vec3> positions{Vec3(1, 0, 0)};
  const std::vector<Vec3> normals{Vec3(1, 1, 0).normalized()};  // of the plane x + y = 1
  std::vector<Vec3> outPositions(1), outNormals(1);
  const SkinningJob job{4, joints, weights, skinMatrices, positions, normals, outPositions, outNormals};
  job.run();
  // The plane x + y = 1 becomes x/2 + y = 1, whose normal is (1, 2, 0)/√5.
  expectNear(outNormals[0], Vec3(1, 2, 0).normalized());
}

TEST(Skinning, NormalsHaveUnitLengthOnAPosedCharacter) {
  const Character character = testing::makeSyntheticCharacter();
  std::vector<Vec3> normals;
  const std::vector<Vec3> positions =
      testing::worldVertices(character, testing::clipPoses(character, 0, 0.4f), &normals);
  ASSERT_EQ(normals.size(), positions.size());
  ASSERT_GT(normals.size(), 100u);
  for (const Vec3& normal : normals) EXPECT_NEAR(normal.norm(), 1.0f, 1e-5f);
}

TEST(Skinning, ParallelEqualsSerialBitwise) {
  testing::SyntheticOptions options;
  options.vertices = 40000;
  const Character character = testing::makeSyntheticCharacter(options);
  const Primitive& primitive = character.meshes[0].primitives[0];
  const Skeleton& skeleton = character.skeletons[0];
  const std::vector<Mat4> model =
      computeModelMatrices(skeleton, samplePose(skeleton, character.clips[0], 0.3f));
  std::vector<Mat4> skinMatrices(character.skins[0].joints.size());
  computeSkinMatrices(character.skins[0], model, skinMatrices);
  const size_t count = primitive.positions.size();
  std::vector<Vec3> serialPositions(count), serialNormals(count);
  SkinningJob job{4,
                  primitive.influences.joints,
                  primitive.influences.weights,
                  skinMatrices,
                  primitive.positions,
                  primitive.normals,
                  serialPositions,
                  serialNormals};
  ASSERT_TRUE(job.validate().ok());
  job.run();
  for (int threads : {2, 3, 0}) {
    std::vector<Vec3> positions(count, Vec3::Constant(-1)), normals(count, Vec3::Constant(-1));
    job.outPositions = positions;
    job.outNormals = normals;
    runSkinningParallel(job, threads);
    EXPECT_EQ(std::memcmp(positions.data(), serialPositions.data(), count * sizeof(Vec3)), 0)
        << threads << " threads";
    EXPECT_EQ(std::memcmp(normals.data(), serialNormals.data(), count * sizeof(Vec3)), 0)
        << threads << " threads";
  }
}

TEST(Skinning, SkinMatricesAreModelTimesInverseBind) {
  const Character character = testing::makeSyntheticCharacter();
  const Skeleton& skeleton = character.skeletons[0];
  const Skin& skin = character.skins[0];
  const std::vector<Mat4> rest = computeModelMatrices(skeleton, Pose::rest(skeleton));
  std::vector<Mat4> skinMatrices(skin.joints.size());
  computeSkinMatrices(skin, rest, skinMatrices);
  for (const Mat4& matrix : skinMatrices) EXPECT_TRUE(matrix.isIdentity(1e-5f));
  Primitive skinned;
  ASSERT_TRUE(skinPrimitive(character.meshes[0].primitives[0], skinMatrices, skinned).ok());
  EXPECT_LT(testing::maxDistance(skinned.positions, character.meshes[0].primitives[0].positions), 1e-5f);
}

TEST(Skinning, ValidateRejectsBadInfluenceCounts) {
  const std::vector<Mat4> skinMatrices{Mat4::Identity()};
  const std::vector<Vec3> positions{Vec3::Zero()};
  std::vector<Vec3> out(1);
  const std::vector<std::uint16_t> nine(9, 0);
  const std::vector<float> nineWeights(9, 1.0f / 9);
  EXPECT_FALSE((SkinningJob{9, nine, nineWeights, skinMatrices, positions, {}, out, {}}.validate().ok()));
  EXPECT_FALSE((SkinningJob{0, {}, {}, skinMatrices, positions, {}, out, {}}.validate().ok()));
  const std::vector<std::uint16_t> three(3, 0);
  const std::vector<float> threeWeights(3, 1.0f / 3);
  const Status status = SkinningJob{4, three, threeWeights, skinMatrices, positions, {}, out, {}}.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("expected 4"), std::string::npos) << status.error().message;
}

TEST(Skinning, ValidateRejectsOutOfRangeJointsAndMissingOutputs) {
  const std::vector<Mat4> skinMatrices{Mat4::Identity(), Mat4::Identity()};
  const std::vector<Vec3> positions{Vec3::Zero()};
  const std::vector<Vec3> normals{Vec3::UnitY()};
  std::vector<Vec3> out(1), outNormals(1);
  const std::vector<std::uint16_t> joints{0, 2, 0, 0};
  const std::vector<float> weights{0.5f, 0.5f, 0, 0};
  const Status status = SkinningJob{4, joints, weights, skinMatrices, positions, {}, out, {}}.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("below 2"), std::string::npos) << status.error().message;
  const std::vector<std::uint16_t> good{0, 1, 0, 0};
  EXPECT_TRUE(
      (SkinningJob{4, good, weights, skinMatrices, positions, normals, out, outNormals}.validate().ok()));
  EXPECT_FALSE((SkinningJob{4, good, weights, skinMatrices, positions, normals, out, {}}.validate().ok()));
  EXPECT_FALSE((SkinningJob{4, good, weights, skinMatrices, positions, {}, {}, {}}.validate().ok()));
}

TEST(Skinning, DegenerateBlendKeepsTheInputNormal) {
  const std::vector<Mat4> skinMatrices{Mat4::Zero()};
  const std::vector<std::uint16_t> joints{0, 0, 0, 0};
  const std::vector<float> weights{1, 0, 0, 0};
  const std::vector<Vec3> positions{Vec3(1, 2, 3)};
  const std::vector<Vec3> normals{Vec3::UnitZ()};
  std::vector<Vec3> out(1), outNormals(1);
  SkinningJob{4, joints, weights, skinMatrices, positions, normals, out, outNormals}.run();
  EXPECT_TRUE(out[0].allFinite());
  EXPECT_EQ(outNormals[0], Vec3::UnitZ());
}

}  // namespace
}  // namespace rigforge
