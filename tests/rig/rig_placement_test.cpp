#include "rigforge/rig/rig_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"

namespace rigforge {
namespace {

constexpr float kJointTolerance = 0.002f;  // metres

// A rigid change about the vertical: turned by `degrees` about +Y, then moved by `offset` metres.
Transform turnedAndMoved(float degrees, const Vec3& offset) {
  Transform change;
  change.rotation = Quat(Eigen::AngleAxisf(degrees * std::numbers::pi_v<float> / 180.0f, Vec3::UnitY()));
  change.translation = offset;
  return change;
}

// The A-pose humanoid as a static scan, every vertex moved by `change`.
Character placedHumanoid(const SyntheticHumanoid& humanoid, const Transform& change) {
  Primitive body = humanoid.mesh;
  for (Vec3& p : body.positions) p = change.apply(p);
  for (Vec3& n : body.normals) n = change.rotation * n;
  Mesh mesh;
  mesh.primitives.push_back(std::move(body));
  Character scan;
  scan.meshes.push_back(std::move(mesh));
  scan.source.file = "placed.obj";
  return scan;
}

struct PlacedRig {
  CharacterRig rig;
  std::vector<Vec3> joints;  // rest-pose model-space joint positions, metres
};

Result<PlacedRig> rigPlaced(const Character& scan, bool normalize) {
  NativeHumanoidRigger rigger;
  CharacterRigOptions options;
  options.rig.weights.method = WeightsMethod::kNearest;
  options.normalize = normalize;
  Result<CharacterRig> rig = rigCharacter(scan, rigger, options);
  if (!rig) return rig.error();
  PlacedRig placed{std::move(*rig), {}};
  const Skeleton& skeleton = placed.rig.character.skeletons.front();
  placed.joints = computeJointPositions(skeleton, Pose::rest(skeleton));
  return placed;
}

const SyntheticHumanoid& placementHumanoid() {
  static const SyntheticHumanoid humanoid = [] {
    SyntheticHumanoidParams params = aPose();
    params.voxelSize = 0.015f;
    Result<SyntheticHumanoid> generated = generateHumanoid(params);
    return generated ? std::move(*generated) : SyntheticHumanoid{};
  }();
  return humanoid;
}

TEST(RigPlacement, AMovedAndTurnedBodyGetsTheSkeletonMovedAndTurnedWithIt) {
  const SyntheticHumanoid& humanoid = placementHumanoid();
  ASSERT_FALSE(humanoid.mesh.positions.empty());
  Result<PlacedRig> reference = rigPlaced(placedHumanoid(humanoid, Transform{}), false);
  ASSERT_TRUE(reference) << reference.error().toString();
  for (const float degrees : {90.0f, 37.0f, -150.0f}) {
    const Transform change = turnedAndMoved(degrees, Vec3(1.0f, 0.0f, 0.4f));
    const Character scan = placedHumanoid(humanoid, change);
    Result<PlacedRig> placed = rigPlaced(scan, false);
    ASSERT_TRUE(placed) << placed.error().toString();
    float worst = 0.0f;
    for (size_t j = 0; j < placed->joints.size(); ++j) {
      worst = std::max(worst, (placed->joints[j] - change.apply(reference->joints[j])).norm());
    }
    EXPECT_LT(worst, kJointTolerance) << degrees << "°: worst joint " << worst << " m";
    // The mesh keeps the input's vertices exactly (metres and +Y up already).
    EXPECT_EQ(placed->rig.character.meshes[0].primitives[0].positions,
              scan.meshes[0].primitives[0].positions);
    // The report says where the body stands and which way it faces.
    const RigPlacement& where = placed->rig.placement;
    const float turn =
        std::remainder(where.turnDegrees - reference->rig.placement.turnDegrees - degrees, 360.0f);
    EXPECT_NEAR(turn, 0.0f, 0.5f) << where.sentence();
    EXPECT_LT((where.standing - change.apply(reference->rig.placement.standing)).norm(), kJointTolerance)
        << where.sentence();
    EXPECT_FALSE(where.normalized);
  }
}

TEST(RigPlacement, NormalizedOutputIsAtTheOriginFacingPlusZ) {
  const SyntheticHumanoid& humanoid = placementHumanoid();
  ASSERT_FALSE(humanoid.mesh.positions.empty());
  Result<PlacedRig> reference = rigPlaced(placedHumanoid(humanoid, Transform{}), true);
  ASSERT_TRUE(reference) << reference.error().toString();
  const Transform change = turnedAndMoved(37.0f, Vec3(1.0f, 0.0f, 0.0f));
  const Character scan = placedHumanoid(humanoid, change);
  Result<PlacedRig> normalized = rigPlaced(scan, true);
  ASSERT_TRUE(normalized) << normalized.error().toString();
  Result<PlacedRig> inPlace = rigPlaced(scan, false);
  ASSERT_TRUE(inPlace) << inPlace.error().toString();
  const RigPlacement& placement = normalized->rig.placement;
  EXPECT_TRUE(placement.normalized);
  EXPECT_NEAR(std::remainder(placement.turnDegrees - reference->rig.placement.turnDegrees - 37.0f, 360.0f),
              0.0f, 0.5f);
  // The mesh is in RigForge's frame: the input's vertices through the body frame's change.
  const std::vector<Vec3>& input = scan.meshes[0].primitives[0].positions;
  const std::vector<Vec3>& output = normalized->rig.character.meshes[0].primitives[0].positions;
  ASSERT_EQ(output.size(), input.size());
  float lowest = INFINITY;
  size_t moved = 0;
  for (size_t v = 0; v < input.size(); ++v) {
    moved += output[v] == placement.toCanonical.apply(input[v]) ? 1 : 0;
    lowest = std::min(lowest, output[v].y());
  }
  EXPECT_EQ(moved, input.size());
  EXPECT_NEAR(lowest, 0.0f, 0.01f) << "feet on the floor";
  float worst = 0.0f, worstInPlace = 0.0f;
  const Transform& back = inPlace->rig.placement.canonicalToOutput;
  for (size_t j = 0; j < normalized->joints.size(); ++j) {
    worst = std::max(worst, (normalized->joints[j] - reference->joints[j]).norm());
    worstInPlace = std::max(worstInPlace, (back.apply(normalized->joints[j]) - inPlace->joints[j]).norm());
  }
  EXPECT_LT(worst, kJointTolerance) << "the same skeleton whichever way the input stood";
  EXPECT_LT(worstInPlace, 1e-4f) << "in place = normalized carried back to where the body stands";
}

TEST(RigPlacement, AZUpInputIsTurnedOntoPlusYAndKeptInPlace) {
  MeshBodyFrame frame;
  frame.up = Vec3::UnitZ();
  frame.facing = -Vec3::UnitY();
  frame.left = frame.up.cross(frame.facing);
  frame.origin = Vec3(100.0f, 50.0f, 0.0f);
  frame.metresPerUnit = 0.01f;
  const RigPlacement placement = placeRig(frame, false);
  EXPECT_EQ(placement.upAxis, "+Z");
  // −90° about X: (x, y, z) → (x, z, −y), then centimetres to metres.
  EXPECT_TRUE(placement.toOutput(Vec3(100.0f, 200.0f, 300.0f)).isApprox(Vec3(1.0f, 3.0f, -2.0f)));
  EXPECT_NEAR(placement.turnDegrees, 0.0f, 1e-3f) << "−Y forward becomes +Z";
  EXPECT_NEAR(placement.tiltDegrees, 0.0f, 1e-3f);
  EXPECT_TRUE(placement.standing.isApprox(Vec3(1.0f, 0.0f, -0.5f)));
  // RigForge's origin lands where the body stands; its +Z where the body faces.
  EXPECT_TRUE(placement.canonicalToOutput.apply(Vec3::Zero()).isApprox(placement.standing));
  EXPECT_TRUE((placement.canonicalToOutput.rotation * Vec3::UnitZ()).isApprox(Vec3::UnitZ(), 1e-5f));
}

}  // namespace
}  // namespace rigforge
