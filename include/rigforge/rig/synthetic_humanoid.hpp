#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "rigforge/core/mesh.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// The hands of a synthetic humanoid: a paddle without fingers (the default, and the hands of every
// evaluation before fingers), or five fingers with ground-truth joints that are spread apart (a T-pose game
// character's, a scan with spread fingers), held together (parallel, with the narrowest gap the meshing
// resolves: 1.5 voxels), or fused (touching and blended into one mitten, as a scan of a closed hand).
enum class SyntheticFingers { kNone, kSpread, kTogether, kFused };

// Text form: "none", "spread", "together", "fused".
const char* toString(SyntheticFingers fingers);
// Parses the text form; nullopt for an unknown text.
std::optional<SyntheticFingers> parseSyntheticFingers(std::string_view text);

// What a synthetic humanoid looks like: size, proportions, girth and pose, and how finely it is meshed.
// Lengths are fractions of the height unless a unit is given; angles in degrees. The defaults give an
// average adult in an A-pose meshed at 1 cm (about 20k vertices).
struct SyntheticHumanoidParams {
  float height = 1.75f;        // metres, floor to head top (1.4–2.1)
  float legRatio = 0.52f;      // hip-joint height / height (0.46–0.56)
  float armRatio = 0.31f;      // shoulder-to-wrist length / height (0.28–0.35)
  float headSize = 0.13f;      // chin-to-head-top / height (0.11–0.15); the torso fills what is left
  float shoulderWidth = 0.2f;  // distance between the upper-arm joints / height (0.18–0.24)
  float girth = 1.0f;          // multiplies every limb and torso radius (0.8–1.4)
  float armAngle = 45.0f;      // upper arm from the body's side: 0 hanging, 45 A-pose, 90 T-pose
  float elbowBend = 0.0f;      // forearm bent forward (+Z) from the upper arm's line
  float legSpread = 0.0f;      // each leg turned outward from vertical at the hip
  float kneeBend = 0.0f;       // shin bent backward from the thigh's line (the body is lowered to the floor)
  float footLength = 0.165f;   // heel to toe tip / height (0.165 a human foot; 0.08 a stylized model's stub)
  float voxelSize = 0.01f;     // marching-cubes grid spacing, metres (0.004 gives about 250k triangles)
  SyntheticFingers fingers = SyntheticFingers::kNone;  // separate fingers need a voxel size of 5 mm or less
  // A body built of separate pieces, as game characters often are: the parts each joint moves (head, chest,
  // pelvis, every limb segment, each hand with its fingers) meshed apart as closed surfaces that overlap
  // their neighbours, instead of one blended surface.
  bool separateParts = false;
};

// A T-pose (arms horizontal) and an A-pose (arms 45° down) with every other parameter at its default.
SyntheticHumanoidParams tPose();
SyntheticHumanoidParams aPose();

// Random but plausible parameters for evaluation runs: proportions, girth and pose drawn uniformly within the
// ranges given in SyntheticHumanoidParams, from `seed` alone (the same seed gives the same humanoid).
SyntheticHumanoidParams randomHumanoidParams(std::uint32_t seed, float voxelSize = 0.01f);

// A generated humanoid with its ground truth, in RigForge's frame: metres, +Y up, facing +Z, left = +X,
// feet on y = 0. The skeleton's joints follow HumanoidJoint order, then the finger joints when the hands
// have fingers (humanoid_joint.hpp's order); every joint's +Y axis points at its child (the main child for
// Hips, Spine2 and a hand with fingers: Spine, Neck and the middle finger; leaves keep their parent's
// orientation).
struct SyntheticHumanoid {
  Primitive mesh;                    // watertight, outward-wound triangles with area-weighted normals
  Skeleton skeleton;                 // rest pose = the generated pose
  std::vector<Vec3> jointPositions;  // kHumanoidJointCount model-space joint positions, metres
  // 2 × kHandFingerJointCount model-space finger joint positions (fingerJointIndex order), metres; empty
  // for paddle hands.
  std::vector<Vec3> fingerJoints;
  float height = 0.0f;  // measured floor-to-top extent of the mesh, metres
  // A reference skin designed with the body (#V × 4, skeleton joint indices): each vertex weighted by the
  // part whose surface it lies on, blended over 3 % of the height (0.6 % on the fingers) with the parts of
  // adjacent joints and across joints, as an artist weights a body by its parts. The "artist's skin" weights
  // methods are measured against.
  VertexInfluences referenceSkin;
};

// Builds the implicit surface (tapered capsules and ellipsoids along the bones, blended with a smooth
// minimum), meshes it with marching cubes and fills in the skeleton. Errors: parameters out of range
// (height outside 1.4–2.1 m, non-positive or NaN values, a voxel size that would need more than 400 million
// samples).
Result<SyntheticHumanoid> generateHumanoid(const SyntheticHumanoidParams& params);

// A Character holding the humanoid's mesh (one static primitive at the origin) and its skeleton, ready for
// saveCharacter to write as a .glb for inspection.
Character toCharacter(const SyntheticHumanoid& humanoid);

// The same Character with the humanoid's reference skin attached (bound at the rest pose, every joint).
Result<Character> toCharacterWithReferenceSkin(const SyntheticHumanoid& humanoid);

}  // namespace rigforge
