#include "rigforge/rig/humanoid_fitter.hpp"

#include <gtest/gtest.h>

#include <string>

#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/synthetic_damage.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "solid_field.hpp"

namespace rigforge {
namespace {

struct Errors {
  float mean = 0.0f;  // fraction of the height
  float max = 0.0f;
};

Errors jointErrors(const std::vector<Vec3>& fitted, const SyntheticHumanoid& truth) {
  Errors errors;
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    const float e = (fitted[j] - truth.jointPositions[j]).norm() / truth.height;
    errors.mean += e / kHumanoidJointCount;
    errors.max = std::max(errors.max, e);
  }
  return errors;
}

SyntheticHumanoid humanoid(SyntheticHumanoidParams params) {
  params.voxelSize = 0.015f;
  Result<SyntheticHumanoid> made = generateHumanoid(params);
  EXPECT_TRUE(made) << made.error().toString();
  return std::move(*made);
}

TEST(HumanoidFitter, TAndAPosesWithinTheAccuracyTargets) {
  for (const SyntheticHumanoidParams& params : {tPose(), aPose()}) {
    const SyntheticHumanoid truth = humanoid(params);
    Result<HumanoidFit> fit = fitHumanoid(truth.mesh.positions, truth.mesh.indices);
    ASSERT_TRUE(fit) << fit.error().toString();
    const Errors errors = jointErrors(fit->joints, truth);
    EXPECT_LE(errors.mean, 0.02f) << "arm angle " << params.armAngle;
    EXPECT_LE(errors.max, 0.05f) << "arm angle " << params.armAngle;
    EXPECT_NEAR(fit->height, truth.height, 0.02f * truth.height);
  }
}

TEST(HumanoidFitter, JointsLieInsideAndPairsMirrorEachOther) {
  const SyntheticHumanoid truth = humanoid(randomHumanoidParams(7));
  Result<HumanoidFit> fit = fitHumanoid(truth.mesh.positions, truth.mesh.indices);
  ASSERT_TRUE(fit) << fit.error().toString();
  Result<SolidField> field = buildSolidField(truth.mesh.positions, truth.mesh.indices, 128, 2);
  ASSERT_TRUE(field);
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    EXPECT_GT(field->depthAt(fit->joints[j]), 0.0f) << humanoidJointName(static_cast<HumanoidJoint>(j));
  }
  const int leftHand = static_cast<int>(HumanoidJoint::kLeftHand);
  const int rightHand = static_cast<int>(HumanoidJoint::kRightHand);
  const float centre = fit->joints[0].x();
  EXPECT_NEAR(fit->joints[leftHand].x() - centre, centre - fit->joints[rightHand].x(), 1e-4f);
  EXPECT_NEAR(fit->joints[leftHand].y(), fit->joints[rightHand].y(), 1e-4f);
  EXPECT_GT(fit->joints[leftHand].x(), centre) << "left is +X";
}

TEST(HumanoidFitter, SurvivesScanDamage) {
  const SyntheticHumanoid truth = humanoid(aPose());
  ScanDamage damage;
  damage.seed = 3;
  damage.noiseSigma = 0.002f;
  damage.holes = 6;
  damage.loosePieces = 4;
  damage.fins = 20;
  damage.flipFraction = 0.05f;
  damage.duplicateFraction = 0.2f;
  const Primitive damaged = applyScanDamage(truth.mesh, damage);
  Result<HumanoidFit> fit = fitHumanoid(damaged.positions, damaged.indices);
  ASSERT_TRUE(fit) << fit.error().toString();
  const Errors errors = jointErrors(fit->joints, truth);
  EXPECT_LE(errors.mean, 0.025f);
  EXPECT_LE(errors.max, 0.06f);
}

TEST(HumanoidFitter, SkeletonHasMixamoNamesAndYTowardsTheChild) {
  const SyntheticHumanoid truth = humanoid(tPose());
  Result<HumanoidFit> fit = fitHumanoid(truth.mesh.positions, truth.mesh.indices);
  ASSERT_TRUE(fit);
  Result<Skeleton> skeleton = humanoidSkeleton(fit->joints);
  ASSERT_TRUE(skeleton) << skeleton.error().toString();
  EXPECT_TRUE(skeleton->validate());
  EXPECT_EQ(skeleton->jointNames, truth.skeleton.jointNames);
  const std::vector<Mat4> model = computeModelMatrices(*skeleton, Pose::rest(*skeleton));
  const int forearm = skeleton->findJoint("LeftForeArm");
  const int hand = skeleton->findJoint("LeftHand");
  const Vec3 y = model[forearm].topLeftCorner<3, 3>() * Vec3::UnitY();
  const Vec3 toHand =
      (model[hand].topRightCorner<3, 1>() - model[forearm].topRightCorner<3, 1>()).normalized();
  EXPECT_NEAR(y.dot(toHand), 1.0f, 1e-4f);
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    EXPECT_NEAR((model[j].topRightCorner<3, 1>() - fit->joints[j]).norm(), 0.0f, 1e-4f);
  }
}

TEST(HumanoidFitter, RejectsWhatIsNotAnUprightHumanoid) {
  // A lying humanoid: swap Y and Z.
  SyntheticHumanoid truth = humanoid(aPose());
  for (Vec3& p : truth.mesh.positions) p = Vec3(p.x(), p.z(), p.y());
  Result<HumanoidFit> fit = fitHumanoid(truth.mesh.positions, truth.mesh.indices);
  ASSERT_FALSE(fit);
  EXPECT_NE(fit.error().message.find("expected"), std::string::npos);
  const std::vector<Vec3> none;
  const std::vector<std::uint32_t> noIndices;
  EXPECT_FALSE(fitHumanoid(none, noIndices));
}

// The report says for each joint what it was found from, and which later step moved it.
TEST(HumanoidFitter, SaysWhatEachJointWasFoundFrom) {
  for (const SyntheticHumanoidParams& params : {tPose(), aPose()}) {
    const SyntheticHumanoid truth = humanoid(params);
    Result<HumanoidFit> fit = fitHumanoid(truth.mesh.positions, truth.mesh.indices);
    ASSERT_TRUE(fit) << fit.error().toString();
    ASSERT_EQ(fit->foundFrom.size(), static_cast<size_t>(kHumanoidJointCount));
    for (const std::string& from : fit->foundFrom) EXPECT_FALSE(from.empty());
    const auto from = [&](HumanoidJoint joint) { return fit->foundFrom[static_cast<size_t>(joint)]; };
    EXPECT_NE(from(HumanoidJoint::kLeftUpLeg).find("thigh's line"), std::string::npos);
    EXPECT_NE(from(HumanoidJoint::kSpine1).find("trunk's medial path"), std::string::npos);
    EXPECT_NE(from(HumanoidJoint::kLeftHand).find("flat hand"), std::string::npos)
        << from(HumanoidJoint::kLeftHand);
    // Arms held out: from where the arm's path enters the torso; in an A: from the shoulders' height too.
    const bool heldOut = params.armAngle > 80.0f;
    EXPECT_EQ(from(HumanoidJoint::kLeftArm).find("shoulders' height") == std::string::npos, heldOut)
        << from(HumanoidJoint::kLeftArm);
    EXPECT_NE(from(HumanoidJoint::kRightForeArm).find("averaged with its mirror image"), std::string::npos)
        << "a symmetric body's pairs are mirrored: " << from(HumanoidJoint::kRightForeArm);
  }
}

TEST(NativeRigger, RigsASyntheticHumanoidWithNormalizedWeights) {
  const SyntheticHumanoid truth = humanoid(aPose());
  NativeHumanoidRigger rigger;
  AutoRigOptions options;
  options.weights.method = WeightsMethod::kNearest;
  Result<RigResult> rig = rigger.rig(RigMesh{truth.mesh.positions, truth.mesh.indices}, options);
  ASSERT_TRUE(rig) << rig.error().toString();
  EXPECT_EQ(rig->skeleton.jointCount(), kHumanoidJointCount);
  ASSERT_EQ(rig->influences.vertexCount(), truth.mesh.vertexCount());
  const int head = rig->skeleton.findJoint("Head");
  int headVertices = 0;
  for (int v = 0; v < truth.mesh.vertexCount(); ++v) {
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k) sum += rig->influences.weights[v * 4 + k];
    ASSERT_NEAR(sum, 1.0f, 1e-4f);
    if (truth.mesh.positions[v].y() > 0.95f * truth.height && rig->influences.joints[v * 4] == head)
      ++headVertices;
  }
  EXPECT_GT(headVertices, 0) << "the top of the head follows the head joint";
  EXPECT_EQ(rig->report.rigger, "native");
  EXPECT_FALSE(rig->report.detected.empty());
}

// A stylized model's stub feet (heel to tip 8 % of the height, half a human foot) against a human foot: the
// ball of the foot stays ahead of and below the ankle, so the foot bone runs along the sole, and the
// bone-heat skin moves the soles with the feet (on a stub, the usual distance from the tip put the ball above
// the ankle and left the soles two-thirds on the shins).
TEST(HumanoidFitter, StubFeetGetAFootBoneAlongTheSoleAndSolesMoveWithTheFeet) {
  for (const float footLength : {0.08f, 0.165f}) {
    SyntheticHumanoidParams params = aPose();
    params.footLength = footLength;
    const SyntheticHumanoid truth = humanoid(params);
    NativeHumanoidRigger rigger;
    Result<RigResult> rig = rigger.rig(RigMesh{truth.mesh.positions, truth.mesh.indices}, AutoRigOptions{});
    ASSERT_TRUE(rig) << rig.error().toString();
    const std::vector<Mat4> model = computeModelMatrices(rig->skeleton, Pose::rest(rig->skeleton));
    const float height = truth.height;
    for (const char* side : {"Left", "Right"}) {
      const int foot = rig->skeleton.findJoint(std::string(side) + "Foot");
      const int toe = rig->skeleton.findJoint(std::string(side) + "ToeBase");
      ASSERT_GE(foot, 0);
      ASSERT_GE(toe, 0);
      const Vec3 ankle = model[foot].block<3, 1>(0, 3);
      const Vec3 ball = model[toe].block<3, 1>(0, 3);
      EXPECT_GT(ball.z() - ankle.z(), 0.02f * height) << side << " foot " << footLength;
      EXPECT_LT(ball.y(), ankle.y()) << side << " foot " << footLength;
      EXPECT_LT((ball - truth.jointPositions[static_cast<int>(side[0] == 'L' ? HumanoidJoint::kLeftToeBase
                                                                             : HumanoidJoint::kRightToeBase)])
                    .norm(),
                0.03f * height)
          << side << " foot " << footLength;
    }
    // The soles (every vertex within 0.5 % of the height of the floor) belong to the feet: 0.906 (stub) and
    // 0.97 of their weight with the default bone heat (0.935 and 0.946 with Baran & Popović's, 0.909 for the
    // human foot before the heel went to the foot; a stub foot whose ball sat above the ankle left 0.37).
    double soleWeight = 0.0;
    double footWeight = 0.0;
    const int perVertex = rig->influences.perVertex;
    for (int v = 0; v < truth.mesh.vertexCount(); ++v) {
      if (truth.mesh.positions[v].y() > 0.005f * height) continue;
      for (int k = 0; k < perVertex; ++k) {
        const float w = rig->influences.weights[v * perVertex + k];
        const std::string& name = rig->skeleton.jointNames[rig->influences.joints[v * perVertex + k]];
        soleWeight += w;
        if (name.find("Foot") != std::string::npos || name.find("Toe") != std::string::npos) footWeight += w;
      }
    }
    ASSERT_GT(soleWeight, 0.0);
    EXPECT_GE(footWeight / soleWeight, 0.89) << "foot " << footLength;
  }
}

}  // namespace
}  // namespace rigforge
