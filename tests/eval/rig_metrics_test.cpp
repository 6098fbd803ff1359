#include <gtest/gtest.h>

#include <array>
#include <random>

#include "rig_evaluation_motion.hpp"
#include "rigforge/eval/rig_metrics_inside.hpp"
#include "rigforge/eval/rig_metrics_joints.hpp"
#include "rigforge/eval/rig_metrics_skin.hpp"
#include "rigforge/eval/rig_metrics_symmetry.hpp"
#include "rigforge/eval/rig_metrics_topology.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/humanoid_fitter.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"

namespace rigforge {
namespace {

// A skeleton of joints at model positions, each hanging from `parents` (no rotations).
Skeleton rigMetricsSkeletonAt(const std::vector<std::string>& names, const std::vector<int>& parents,
                              const std::vector<Vec3>& positions) {
  Skeleton skeleton;
  for (size_t j = 0; j < names.size(); ++j) {
    Transform rest;
    rest.translation =
        parents[j] < 0 ? positions[j] : Vec3(positions[j] - positions[static_cast<size_t>(parents[j])]);
    skeleton.addJoint(names[j], parents[j], rest);
  }
  return skeleton;
}

// A symmetric leg-and-arm skeleton (x = 0 plane) named by `names` (hips, left thigh, left calf, right
// thigh, right calf, left upper arm, right upper arm).
Skeleton rigMetricsMirroredSkeleton(const std::vector<std::string>& names) {
  return rigMetricsSkeletonAt(names, {-1, 0, 1, 0, 3, 0, 0},
                              {{0, 1, 0},
                               {0.1f, 0.95f, 0},
                               {0.12f, 0.5f, 0.02f},
                               {-0.1f, 0.95f, 0},
                               {-0.12f, 0.5f, 0.02f},
                               {0.2f, 1.45f, -0.01f},
                               {-0.2f, 1.45f, -0.01f}});
}

const std::vector<std::string> kRigMetricsMixamoNames = {"Hips",     "LeftUpLeg", "LeftLeg", "RightUpLeg",
                                                         "RightLeg", "LeftArm",   "RightArm"};
const std::vector<std::string> kRigMetricsUnrealNames = {"pelvis", "thigh_l",    "calf_l",    "thigh_r",
                                                         "calf_r", "upperarm_l", "upperarm_r"};

// An axis-aligned box of 2 × 2 triangles per face (outward winding), optionally without the +X face.
void rigMetricsBoxMesh(bool holeInPlusX, std::vector<Vec3>& positions, std::vector<std::uint32_t>& indices) {
  positions = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const std::vector<std::array<std::uint32_t, 4>> faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 4, 7, 3},
                                                           {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}};
  indices.clear();
  for (size_t f = 0; f < faces.size(); ++f) {
    if (holeInPlusX && f == 3) continue;
    const auto& q = faces[f];
    indices.insert(indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  }
}

TEST(RigJointError, PairsMixamoWithUnrealNamesAndMeasuresAMovedJoint) {
  const Skeleton evaluated = rigMetricsMirroredSkeleton(kRigMetricsMixamoNames);
  const Skeleton reference = rigMetricsMirroredSkeleton(kRigMetricsUnrealNames);
  std::vector<Vec3> evaluatedPositions = computeJointPositions(evaluated, Pose::rest(evaluated));
  const std::vector<Vec3> referencePositions = computeJointPositions(reference, Pose::rest(reference));
  evaluatedPositions[2] += Vec3(0.0f, 0.0f, 0.03f);  // left knee 3 cm forward
  const JointPositionError error =
      jointPositionError(evaluated, evaluatedPositions, reference, referencePositions, 1.5f);
  EXPECT_EQ(error.paired, 7);
  EXPECT_NEAR(error.max, 0.03, 1e-6);
  EXPECT_NEAR(error.mean, 0.03 / 7.0, 1e-6);
  EXPECT_NEAR(error.maxPercent, 2.0, 1e-4);
  EXPECT_EQ(error.worstJoint, "LeftLeg");
  ASSERT_EQ(error.joints.size(), 7u);
  EXPECT_EQ(error.joints[2].referenceName, "calf_l");
  EXPECT_EQ(error.joints[2].joint, CanonicalJoint::kLowerLegL);
  EXPECT_TRUE(error.unpairedEvaluated.empty());
}

TEST(RigJointError, ReportsJointsOnlyOneSideHas) {
  const Skeleton evaluated = rigMetricsMirroredSkeleton(kRigMetricsMixamoNames);
  const Skeleton reference =
      rigMetricsSkeletonAt({"pelvis", "thigh_l", "head", "eyeball_thing"}, {-1, 0, 0, 2},
                           {{0, 1, 0}, {0.1f, 0.95f, 0}, {0, 1.6f, 0}, {0, 1.65f, 0.1f}});
  const JointPositionError error =
      jointPositionError(evaluated, computeJointPositions(evaluated, Pose::rest(evaluated)), reference,
                         computeJointPositions(reference, Pose::rest(reference)), 1.7f);
  EXPECT_EQ(error.paired, 2);
  EXPECT_EQ(error.unpairedEvaluated.size(), 5u);
  EXPECT_EQ(error.unpairedReference, std::vector<std::string>{"head"});
}

TEST(RigChamfer, IsZeroForTheSameSetAndSymmetricMeanOtherwise) {
  const std::vector<Vec3> a = {{0, 0, 0}, {1, 0, 0}};
  const std::vector<Vec3> b = {{0, 0, 0}};
  EXPECT_DOUBLE_EQ(chamferJointDistance(a, a), 0.0);
  EXPECT_NEAR(chamferJointDistance(a, b), 0.25, 1e-9);  // (0 + 1) / 2 one way, 0 the other
  EXPECT_NEAR(chamferJointDistance(b, a), 0.25, 1e-9);
  const std::vector<Vec3> shifted = {{0, 0.03f, 0}, {1, 0.03f, 0}};
  EXPECT_NEAR(chamferJointDistance(a, shifted), 0.03, 1e-6);
}

TEST(RigInside, BoxWithAHoleStillHasItsInsideAndOutside) {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
  rigMetricsBoxMesh(true, positions, indices);
  EXPECT_GT(insideVoteFraction(Vec3(0, 0, 0), positions, indices), 0.5);
  EXPECT_GT(insideVoteFraction(Vec3(0.5f, 0.2f, -0.3f), positions, indices), 0.5) << "near the hole";
  EXPECT_LE(insideVoteFraction(Vec3(3, 0, 0), positions, indices), 0.5) << "outside, facing the hole";
  EXPECT_LE(insideVoteFraction(Vec3(0, 2, 0), positions, indices), 0.5);
  EXPECT_LE(insideVoteFraction(Vec3(1.05f, 0, 0), positions, indices), 0.5) << "just outside the hole";

  std::vector<std::uint32_t> flipped = indices;
  for (size_t t = 0; t < flipped.size(); t += 3) std::swap(flipped[t + 1], flipped[t + 2]);
  EXPECT_GT(insideVoteFraction(Vec3(0, 0, 0), positions, flipped), 0.5) << "winding does not matter";

  const std::vector<std::string> names = {"in", "out"};
  const std::vector<Vec3> joints = {{0.1f, 0.1f, 0.1f}, {0, -1.5f, 0}};
  const JointsInside inside = jointsInsideMesh(names, joints, positions, indices);
  EXPECT_EQ(inside.inside, 1);
  EXPECT_EQ(inside.outside, 1);
  EXPECT_EQ(inside.outsideNames, std::vector<std::string>{"out"});
}

TEST(RigInside, EveryGroundTruthJointOfASyntheticHumanoidIsInside) {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.02f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid);
  const JointsInside inside = jointsInsideMesh(humanoid->skeleton.jointNames, humanoid->jointPositions,
                                               humanoid->mesh.positions, humanoid->mesh.indices);
  // The generator puts the head-top end site on the surface itself; every real joint is inside.
  EXPECT_LE(inside.outside, 1);
  for (const std::string& name : inside.outsideNames) EXPECT_EQ(name, "HeadTop_End");
  EXPECT_EQ(jointsInsideMesh(humanoid->skeleton.jointNames, std::vector<Vec3>{Vec3(0.5f, 1.0f, 0.5f)},
                             humanoid->mesh.positions, humanoid->mesh.indices)
                .outside,
            1);
}

TEST(RigSymmetry, AMirroredSkeletonIsSymmetricAndAMovedJointIsNot) {
  const Skeleton skeleton = rigMetricsMirroredSkeleton(kRigMetricsMixamoNames);
  std::vector<Vec3> positions = computeJointPositions(skeleton, Pose::rest(skeleton));
  SymmetryError symmetry = symmetryError(skeleton, positions, 1.5f);
  EXPECT_EQ(symmetry.pairs, 3);
  EXPECT_NEAR(symmetry.max, 0.0, 1e-6);
  positions[5] += Vec3(0.0f, -0.03f, 0.0f);  // left upper arm 3 cm down
  symmetry = symmetryError(skeleton, positions, 1.5f);
  EXPECT_NEAR(symmetry.max, 0.03, 1e-6);
  EXPECT_NEAR(symmetry.maxPercent, 2.0, 1e-4);
  EXPECT_NEAR(symmetry.mean, 0.01, 1e-6);

  std::vector<Vec3> moved = computeJointPositions(skeleton, Pose::rest(skeleton));
  for (Vec3& p : moved) p.x() += 0.25f;
  EXPECT_NEAR(symmetryError(skeleton, moved, 1.5f).max, 0.5, 1e-5) << "off-centre, judged against x = 0";
  const MirrorPlane plane = fitMirrorPlaneX(skeleton, moved);
  EXPECT_NEAR(plane.offset, 0.25f, 1e-6f);
  EXPECT_NEAR(symmetryError(skeleton, moved, 1.5f, plane).max, 0.0, 1e-5);
}

TEST(RigSkinComparison, SameMotionIsZeroAndStretchedOrLeftBehindVerticesAreCounted) {
  const std::vector<Vec3> rest = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0.1f, 0.1f, 0}};
  const std::vector<std::uint32_t> indices = {0, 1, 2, 1, 3, 2};
  std::vector<Vec3> reference;
  for (int f = 0; f < 2; ++f) {
    for (const Vec3& p : rest) reference.push_back(p + Vec3(0.0f, 0.0f, 0.1f * f));  // frame 1: all 10 cm up
  }
  SkinComparison same = compareSkinnedMotion(rest, indices, reference, reference, 1.0f);
  EXPECT_EQ(same.frames, 2);
  EXPECT_DOUBLE_EQ(same.max, 0.0);
  EXPECT_EQ(same.tornVertices, 0);
  EXPECT_EQ(same.stuckVertices, 0);

  std::vector<Vec3> evaluated = reference;
  evaluated[4 + 3] = rest[3];                   // vertex 3 stays at rest in frame 1: stuck, 10 cm off
  evaluated[4 + 0] = Vec3(-0.2f, -0.2f, 0.1f);  // vertex 0 pulled away: its edges stretch beyond 2×
  const SkinComparison c = compareSkinnedMotion(rest, indices, evaluated, reference, 1.0f);
  EXPECT_EQ(c.stuckVertices, 1);
  EXPECT_EQ(c.tornVertices, 3) << "vertex 0 and its two neighbours";
  EXPECT_EQ(c.referenceTornVertices, 0);
  EXPECT_NEAR(c.max, (Vec3(-0.2f, -0.2f, 0.1f) - reference[4]).norm(), 1e-6);
  EXPECT_NEAR(c.maxPercent, 100.0 * c.max, 1e-6);
  EXPECT_GT(c.mean, 0.0);
  EXPECT_LE(c.p95, c.max);

  EXPECT_EQ(compareSkinnedMotion(rest, indices, evaluated, std::vector<Vec3>(3), 1.0f).frames, 0)
      << "mismatched sizes";
}

TEST(RigTopology, TheFitterSkeletonIsHumanoidAndAMovedHandIsNot) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid([] {
    SyntheticHumanoidParams params = tPose();
    params.voxelSize = 0.03f;
    return params;
  }());
  ASSERT_TRUE(humanoid);
  Result<Skeleton> skeleton = humanoidSkeleton(humanoid->jointPositions);
  ASSERT_TRUE(skeleton);
  HumanoidTopology topology = checkHumanoidTopology(*skeleton);
  EXPECT_TRUE(topology.ok) << ::testing::PrintToString(topology.wrongParents);
  EXPECT_EQ(topology.expected, kHumanoidJointCount);
  EXPECT_EQ(topology.found, kHumanoidJointCount);

  Skeleton broken = *skeleton;
  const int hand = broken.findJoint("LeftHand");
  broken.parents[static_cast<size_t>(hand)] = broken.findJoint("LeftArm");
  topology = checkHumanoidTopology(broken);
  EXPECT_FALSE(topology.ok);
  ASSERT_EQ(topology.wrongParents.size(), 1u);
  EXPECT_NE(topology.wrongParents[0].find("LeftHand"), std::string::npos);

  Result<ArmatureAnalysis> analysis = analyzeSkeleton(*skeleton);
  ASSERT_TRUE(analysis);
  const LimbLabelCheck labels = checkLimbLabels(*analysis);
  EXPECT_TRUE(labels.ok) << ::testing::PrintToString(labels.problems);
}

TEST(RigRotationTransfer, CopiesTheMotionOfTheSameSkeletonAndPlaysInPlace) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid([] {
    SyntheticHumanoidParams params = aPose();
    params.voxelSize = 0.03f;
    return params;
  }());
  ASSERT_TRUE(humanoid);
  const Skeleton& reference = humanoid->skeleton;
  Result<Skeleton> target = humanoidSkeleton(humanoid->jointPositions);
  ASSERT_TRUE(target);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> angle(-0.6f, 0.6f);
  Pose pose = Pose::rest(reference);
  for (Transform& local : pose.local)
    local.rotation = (local.rotation *
                      Eigen::AngleAxisf(angle(random), Vec3(angle(random), 1, angle(random)).normalized()))
                         .normalized();
  pose.local[0].translation += Vec3(0.3f, 0.0f, 0.0f);
  const RotationTransfer transfer =
      makeRotationTransfer(reference, computeModelMatrices(reference, Pose::rest(reference)), *target,
                           pairJointsByName(*target, reference));
  const std::vector<Vec3> expected = computeJointPositions(reference, rotationsOnly(reference, pose));
  const std::vector<Vec3> actual =
      computeJointPositions(*target, transfer.apply(rotationsOnly(reference, pose)));
  for (size_t j = 0; j < expected.size(); ++j)
    EXPECT_NEAR((expected[j] - actual[j]).norm(), 0.0f, 1e-4f) << j;
  EXPECT_NEAR((expected[0] - humanoid->jointPositions[0]).norm(), 0.0f, 1e-5f) << "root translation dropped";
}

TEST(RigPosedPositions, RestPoseGivesTheGatheredMesh) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid([] {
    SyntheticHumanoidParams params = aPose();
    params.voxelSize = 0.04f;
    return params;
  }());
  ASSERT_TRUE(humanoid);
  const Character character = toCharacter(*humanoid);
  Result<std::vector<Vec3>> posed = posedCharacterPositions(character, 0, Pose::rest(character.skeletons[0]));
  ASSERT_TRUE(posed);
  EXPECT_EQ(*posed, gatherCharacterMesh(character).positions);
}

}  // namespace
}  // namespace rigforge
