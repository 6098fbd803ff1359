#include "rigforge/rig/body_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rigforge/rig/synthetic_humanoid.hpp"
#include "support/test_math.hpp"

namespace rigforge {
namespace {

using testing::angleDegrees;

// A humanoid moved into another frame: x' = scale · R · x + offset.
struct Placed {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
  float height = 0.0f;  // metres
};

Placed place(const SyntheticHumanoidParams& params, const Quat& rotation, float scale, const Vec3& offset) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  EXPECT_TRUE(humanoid.ok());
  Placed placed;
  for (const Vec3& p : humanoid->mesh.positions) placed.positions.push_back(scale * (rotation * p) + offset);
  placed.indices = humanoid->mesh.indices;
  placed.height = humanoid->height;
  return placed;
}

struct FrameCase {
  const char* name;
  SyntheticHumanoidParams params;
  Quat rotation;
  float scale;
  const char* unit;
};

SyntheticHumanoidParams coarse(SyntheticHumanoidParams p, float height = 1.75f, float armAngle = -1.0f) {
  p.voxelSize = 0.015f;
  p.height = height;
  if (armAngle >= 0.0f) p.armAngle = armAngle;
  return p;
}

// Z up, facing −X: +Y → +Z, +Z → −X.
Quat zUpFacingMinusX() {
  Mat3 m;
  m.col(0) = Vec3(0, -1, 0);  // left (+X) goes to −Y
  m.col(1) = Vec3(0, 0, 1);
  m.col(2) = Vec3(-1, 0, 0);
  return Quat(m);
}

class BodyFrameCases : public ::testing::TestWithParam<FrameCase> {};

TEST_P(BodyFrameCases, MatchesTheTruth) {
  const FrameCase& c = GetParam();
  const Placed placed = place(c.params, c.rotation, c.scale, Vec3(0.3f, -0.2f, 0.5f) * c.scale);
  Result<MeshBodyFrame> frame = detectMeshBodyFrame(placed.positions, placed.indices);
  ASSERT_TRUE(frame.ok()) << frame.error().toString();
  EXPECT_LT(angleDegrees(frame->up, c.rotation * Vec3::UnitY()), 3.0f) << "up " << frame->up.transpose();
  EXPECT_LT(angleDegrees(frame->facing, c.rotation * Vec3::UnitZ()), 3.0f)
      << "facing " << frame->facing.transpose();
  EXPECT_LT(angleDegrees(frame->left, c.rotation * Vec3::UnitX()), 3.0f);
  EXPECT_NEAR(frame->heightMetres(), placed.height, 0.01f * placed.height);
  EXPECT_EQ(frame->unit, c.unit);
  EXPECT_GT(frame->upConfidence, 0.2f);
  EXPECT_GT(frame->facingConfidence, 0.2f);
  EXPECT_LT(frame->symmetryError, 0.01f);
  // Canonical space puts the feet on the floor, centred.
  const Transform change = frame->meshToCanonical();
  float minY = 1e9f, maxY = -1e9f;
  for (const Vec3& p : placed.positions) {
    const Vec3 q = change.apply(p);
    minY = std::min(minY, q.y());
    maxY = std::max(maxY, q.y());
  }
  EXPECT_NEAR(minY, 0.0f, 0.005f);
  EXPECT_NEAR(maxY, placed.height, 0.01f * placed.height);
}

const Quat kIdentity = Quat::Identity();

INSTANTIATE_TEST_SUITE_P(
    Humanoids, BodyFrameCases,
    ::testing::Values(FrameCase{"TPose", coarse(tPose()), kIdentity, 1.0f, "m"},
                      FrameCase{"APose", coarse(aPose()), kIdentity, 1.0f, "m"},
                      FrameCase{"Arms60", coarse(aPose(), 1.75f, 60.0f), kIdentity, 1.0f, "m"},
                      FrameCase{"ArmsDown20", coarse(aPose(), 1.75f, 20.0f), kIdentity, 1.0f, "m"},
                      FrameCase{"Short", coarse(tPose(), 1.45f), kIdentity, 1.0f, "m"},
                      FrameCase{"Tall", coarse(aPose(), 2.05f), kIdentity, 1.0f, "m"},
                      FrameCase{"TPoseZUpFacingMinusXcm", coarse(tPose()), zUpFacingMinusX(), 100.0f, "cm"},
                      FrameCase{"APoseZUpFacingMinusXcm", coarse(aPose()), zUpFacingMinusX(), 100.0f, "cm"},
                      FrameCase{"Arms45Inches", coarse(aPose(), 1.6f, 45.0f),
                                Quat(Eigen::AngleAxisf(2.0f, Vec3(0.3f, -0.5f, 0.8f).normalized())),
                                1.0f / 0.0254f, "inch"},
                      FrameCase{"UpsideDownMm", coarse(tPose(), 1.9f),
                                Quat(Eigen::AngleAxisf(3.0f, Vec3::UnitX())), 1000.0f, "mm"}),
    [](const ::testing::TestParamInfo<FrameCase>& testInfo) { return std::string(testInfo.param.name); });

TEST(MeshBodyFrame, RandomHumanoidsAreOrientedCorrectly) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    const Quat rotation(Eigen::AngleAxisf(
        0.7f * float(seed), Vec3(std::sin(float(seed)), 1.0f, std::cos(2.0f * seed)).normalized()));
    const Placed placed = place(randomHumanoidParams(seed, 0.015f), rotation, 1.0f, Vec3::Zero());
    Result<MeshBodyFrame> frame = detectMeshBodyFrame(placed.positions, placed.indices);
    ASSERT_TRUE(frame.ok());
    EXPECT_LT(angleDegrees(frame->up, rotation * Vec3::UnitY()), 3.0f) << "seed " << seed;
    EXPECT_LT(angleDegrees(frame->facing, rotation * Vec3::UnitZ()), 3.0f) << "seed " << seed;
    EXPECT_NEAR(frame->heightMetres(), placed.height, 0.01f * placed.height) << "seed " << seed;
  }
}

TEST(MeshBodyFrame, AGivenUpAxisFixesUpAndStillFindsFacing) {
  const Placed placed = place(coarse(tPose()), zUpFacingMinusX(), 1.0f, Vec3::Zero());
  MeshBodyFrameOptions options;
  options.up = UpAxis::kZ;
  Result<MeshBodyFrame> frame = detectMeshBodyFrame(placed.positions, placed.indices, options);
  ASSERT_TRUE(frame.ok());
  EXPECT_EQ(frame->up, Vec3::UnitZ());
  EXPECT_LT(angleDegrees(frame->facing, -Vec3::UnitX()), 3.0f);
  EXPECT_NEAR(frame->heightMetres(), placed.height, 0.01f * placed.height);
}

TEST(MeshBodyFrame, RescalesAHeightNoUnitExplains) {
  const Placed placed = place(coarse(aPose()), kIdentity, 0.6f, Vec3::Zero());
  Result<MeshBodyFrame> frame = detectMeshBodyFrame(placed.positions, placed.indices);
  ASSERT_TRUE(frame.ok());
  EXPECT_EQ(frame->unit, "rescaled");
  EXPECT_NEAR(frame->heightMetres(), 1.75f, 1e-3f);
  EXPECT_NE(frame->notes.back().find("Rescaled"), std::string::npos);
}

TEST(MeshBodyFrame, DegenerateInputGivesClearErrors) {
  const std::vector<Vec3> points{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_FALSE(detectMeshBodyFrame(points, std::vector<std::uint32_t>{}).ok());
  Result<MeshBodyFrame> outOfRange = detectMeshBodyFrame(points, std::vector<std::uint32_t>{0, 1, 3});
  ASSERT_FALSE(outOfRange.ok());
  EXPECT_EQ(outOfRange.error().location, "indices[2]");
  const std::vector<Vec3> flat{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  Result<MeshBodyFrame> zeroArea = detectMeshBodyFrame(flat, std::vector<std::uint32_t>{0, 1, 2});
  ASSERT_FALSE(zeroArea.ok());
  EXPECT_NE(zeroArea.error().message.find("non-zero total area"), std::string::npos);
  const std::vector<Vec3> nan{Vec3::Zero(), Vec3::Constant(std::numeric_limits<float>::quiet_NaN()),
                              Vec3::UnitY()};
  Result<MeshBodyFrame> notFinite = detectMeshBodyFrame(nan, std::vector<std::uint32_t>{0, 1, 2});
  ASSERT_FALSE(notFinite.ok());
  EXPECT_EQ(notFinite.error().location, "positions[1]");
}

}  // namespace
}  // namespace rigforge
