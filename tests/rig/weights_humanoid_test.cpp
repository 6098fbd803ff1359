#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "rig/weights_checks.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights.hpp"

namespace rigforge {
namespace {

// Heat weights on a generated A-pose humanoid (watertight, left = +X): one component, no fallback, hands
// bound to the hands and forearms, and left/right weights mirror each other.
class HumanoidWeights : public ::testing::TestWithParam<WeightsMethod> {
 protected:
  static void SetUpTestSuite() {
    SyntheticHumanoidParams params = aPose();
    params.voxelSize = 0.02f;
    Result<SyntheticHumanoid> generated = generateHumanoid(params);
    ASSERT_TRUE(generated.ok()) << generated.error().toString();
    body_ = new SyntheticHumanoid(std::move(*generated));
  }
  static void TearDownTestSuite() {
    delete body_;
    body_ = nullptr;
  }
  static SyntheticHumanoid* body_;
};

SyntheticHumanoid* HumanoidWeights::body_ = nullptr;

// The vertex nearest to `target`.
int nearestVertex(const std::vector<Vec3>& positions, const Vec3& target) {
  int best = 0;
  for (int v = 1; v < static_cast<int>(positions.size()); ++v) {
    if ((positions[v] - target).squaredNorm() < (positions[best] - target).squaredNorm()) best = v;
  }
  return best;
}

TEST_P(HumanoidWeights, HandsBelongToTheArmsAndSidesMirror) {
  const SyntheticHumanoid& body = *body_;
  const Skeleton& skeleton = body.skeleton;
  WeightsOptions options;
  options.method = GetParam();
  Result<SkinWeights> result =
      computeSkinWeights({body.mesh.positions, body.mesh.indices}, skeleton, options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  const VertexInfluences& influences = result->influences;
  testing::expectValidInfluences(influences, body.mesh.vertexCount());
  EXPECT_EQ(result->report.fallbackCount(), 0);

  for (const char* side : {"Left", "Right"}) {
    const int hand = skeleton.findJoint(std::string(side) + "Hand");
    const int forearm = skeleton.findJoint(std::string(side) + "ForeArm");
    ASSERT_GE(hand, 0);
    const int v = nearestVertex(body.mesh.positions, body.jointPositions[hand]);
    EXPECT_GT(testing::weightOf(influences, v, hand) + testing::weightOf(influences, v, forearm), 0.8f)
        << side;
    EXPECT_LT(testing::weightOf(influences, v, skeleton.findJoint("Hips")), 0.05f) << side;
  }
  const int leftArm = skeleton.findJoint("LeftForeArm");
  const int rightArm = skeleton.findJoint("RightForeArm");
  const int leftLeg = skeleton.findJoint("LeftUpLeg");
  const int rightLeg = skeleton.findJoint("RightUpLeg");
  double difference = 0.0;
  int pairs = 0;
  for (int v = 0; v < body.mesh.vertexCount(); v += 7) {
    const Vec3 p = body.mesh.positions[v];
    if (p.x() < 0.05f) continue;
    const int mirror = nearestVertex(body.mesh.positions, Vec3(-p.x(), p.y(), p.z()));
    if ((body.mesh.positions[mirror] - Vec3(-p.x(), p.y(), p.z())).norm() > 0.01f) continue;
    difference +=
        std::abs(testing::weightOf(influences, v, leftArm) - testing::weightOf(influences, mirror, rightArm));
    difference +=
        std::abs(testing::weightOf(influences, v, leftLeg) - testing::weightOf(influences, mirror, rightLeg));
    pairs += 2;
  }
  ASSERT_GT(pairs, 100);
  EXPECT_LT(difference / pairs, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Methods, HumanoidWeights,
                         ::testing::Values(WeightsMethod::kHeat, WeightsMethod::kVoxel,
                                           WeightsMethod::kNearest),
                         [](const auto& parameter) { return std::string(toString(parameter.param)); });

}  // namespace
}  // namespace rigforge
