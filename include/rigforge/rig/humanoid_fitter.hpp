#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Choices of the native humanoid skeleton fitter.
struct HumanoidFitOptions {
  int resolution = 128;             // voxels along the longest side of the mesh's bounding box
  int closingRadius = 2;            // voxels: holes up to about twice this are closed before the fill
  bool symmetrize = true;           // average mirrored left/right joints when the body is symmetric
  float symmetryTolerance = 0.03f;  // largest mirror mismatch (fraction of height) still called symmetric
};

// A fitted humanoid: model-space joint positions in HumanoidJoint order (synthetic_humanoid.hpp, Mixamo
// names), the fingers' when both hands have five separate fingers, the height it measured, and what it found
// and assumed.
struct HumanoidFit {
  std::vector<Vec3> joints;  // kHumanoidJointCount positions, model space, metres
  // 2 × kHandFingerJointCount positions in fingerJointIndex order (humanoid_joint.hpp), model space, metres;
  // empty when a hand has no five separate fingers (the report says why).
  std::vector<Vec3> fingerJoints;
  // Per joint of `joints`, then of `fingerJoints`: what it was placed from ("the thigh's line … at the hip's
  // height"), and any later move ("; averaged with its mirror image").
  std::vector<std::string> foundFrom;
  float height = 0.0f;  // floor to head top, metres
  std::vector<std::string> detected;
  std::vector<std::string> assumptions;
  std::vector<std::string> warnings;
};

// Fits a humanoid skeleton inside a mesh standing upright (+Y up, facing +Z, left +X, any arm angle from
// hanging-away to raised): a solid voxelization that closes small holes and ignores loose pieces, a depth
// field, the five extremities as the geodesically farthest points from the torso, medial paths from them,
// and joints placed along those paths from landmarks (the floor, the leg merge, the armpits, the neck) and
// body proportions. When the two arms' paths disagree (a forearm or hand resting on the hip, merged with it
// by the voxels), the arms are found again in a solid cut where surfaces far apart along the mesh surface
// meet (surface_seams.hpp). Every joint is then moved inside the solid if it is not, left/right pairs are
// made symmetric when the body is, and joints in voxels the surface passes through are checked against the
// triangles (mesh_inside.hpp). Last, each hand's fingers are looked for on the mesh's surface beyond its
// wrist (humanoid_fingers.hpp). Errors say what could not be found.
Result<HumanoidFit> fitHumanoid(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                const HumanoidFitOptions& options = {});

// The skeleton of a fit: joints in HumanoidJoint order named like Mixamo without the prefix ("Hips",
// "LeftForeArm", …), then the finger joints when `fingerJoints` holds them (2 × kHandFingerJointCount,
// "LeftHandThumb1" …), each joint's +Y towards its main child (Hips → Spine, Spine2 → Neck, a hand with
// fingers → its middle finger).
Result<Skeleton> humanoidSkeleton(const std::vector<Vec3>& joints,
                                  const std::vector<Vec3>& fingerJoints = {});

}  // namespace rigforge
