#include "rigforge/rig/humanoid_fitter.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rigforge
