#include "rigforge/rig/humanoid_fitter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "humanoid_arm.hpp"
#include "humanoid_fingers.hpp"
#include "humanoid_landmarks.hpp"
#include "mesh_inside.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "skeleton_from_positions.hpp"
#include "surface_seams.hpp"

namespace rigforge {
namespace {

using J = HumanoidJoint;

// Where the trunk joints sit along the trunk's medial path, from the head top (0) to the pelvis (1).
struct TrunkFractions {
  float hips = 0.932f;
  float spine = 0.811f;
  float spine1 = 0.658f;
  float spine2 = 0.5f;
  float neck = 0.314f;
  float head = 0.223f;
};

// Body proportions the placement uses, as fractions of the height.
constexpr float kAnkleHeight = 0.045f;         // ankle joint above the floor
constexpr float kHipBelowHips = 0.02f;         // hip joints below the pelvis joint
constexpr float kThighLineFrom = 0.08f;        // the thigh's line is fitted from this far below the hip…
constexpr float kThighLineTo = 0.18f;          // …to this far (the thigh's middle, above any knee)
constexpr float kToeFromTip = 0.058f;          // ball of the foot, along the foot from the toe tip
constexpr float kStubFootReach = 0.02f;        // a ball of the foot less far ahead of the ankle: a stub foot
constexpr float kFootRegionHalfWidth = 0.06f;  // a foot's vertices lie this near the ankle sideways
constexpr float kBallShareOfReach = 0.74f;     // the ball from the ankle towards the toe tip (a human foot's)
constexpr float kBallShareOfAnkleHeight = 0.33f;  // the ball above the sole, as a share of the ankle's height
constexpr float kShoulderBelowNeck = 0.035f;      // shoulder joints below the neck joint
constexpr float kClavicleShare = 0.2f;            // clavicle start, from the neck towards the shoulder joint
constexpr float kClavicleDrop = 0.02f;            // clavicle start below the neck joint
constexpr float kClavicleSide = 0.01f;  // clavicle start at least this far to its own side of the neck

constexpr float kSeamJump = 0.15f;           // surfaces this far apart along the surface are cut apart
constexpr float kInsideSearchStep = 0.5f;    // voxels: lattice of the search for a point inside the mesh
constexpr float kInsideSearchRadius = 1.0f;  // voxels: how far it looks (the surface crosses the voxel)
constexpr float kArmsAgreeRatio = 0.75f;     // the shorter arm path at least this share of the longer

int idx(J joint) { return static_cast<int>(joint); }

// Whether the two arms' medial paths have about the same length (one did not end in the other's elbow or a
// thigh).
bool humanoidArmsAgree(const HumanoidLandmarks& marks) {
  const float left = marks.paths[HumanoidLandmarks::kLeftArm].length();
  const float right = marks.paths[HumanoidLandmarks::kRightArm].length();
  return std::min(left, right) >= kArmsAgreeRatio * std::max(left, right);
}

// Arc length from the outer end of `path` at which it first comes down to height `y`, walking from its inner
// end; the outer end when it never does.
float arcWhereDescendsTo(const MedialPath& path, float y) {
  for (int i = static_cast<int>(path.points.size()) - 1; i >= 0; --i) {
    if (path.points[i].y() <= y) return path.arcLength[i];
  }
  return 0.0f;
}

// The nearest point inside the main solid (a cell centre) when `point` is outside it.
Vec3 moveInside(const SolidField& field, const Vec3& point, bool& moved) {
  moved = false;
  const Eigen::Vector3i at = field.grid.cellOf(point);
  if (field.inMain(field.grid.index(at.x(), at.y(), at.z()))) return point;
  const Eigen::Vector3i& dims = field.grid.dims;
  for (int radius = 1; radius <= 8; ++radius) {
    float best = std::numeric_limits<float>::infinity();
    Vec3 found = point;
    for (int z = std::max(0, at.z() - radius); z <= std::min(dims.z() - 1, at.z() + radius); ++z) {
      for (int y = std::max(0, at.y() - radius); y <= std::min(dims.y() - 1, at.y() + radius); ++y) {
        for (int x = std::max(0, at.x() - radius); x <= std::min(dims.x() - 1, at.x() + radius); ++x) {
          if (!field.inMain(field.grid.index(x, y, z))) continue;
          const Vec3 centre = field.grid.centre(x, y, z);
          const float d = (centre - point).squaredNorm();
          if (d < best) {
            best = d;
            found = centre;
          }
        }
      }
    }
    if (std::isfinite(best)) {
      moved = true;
      return found;
    }
  }
  return point;
}

std::string percent(float value) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << value * 100.0f << "%";
  return out.str();
}

constexpr std::pair<J, J> kMirrorPairs[] = {
    {J::kLeftShoulder, J::kRightShoulder}, {J::kLeftArm, J::kRightArm},
    {J::kLeftForeArm, J::kRightForeArm},   {J::kLeftHand, J::kRightHand},
    {J::kLeftUpLeg, J::kRightUpLeg},       {J::kLeftLeg, J::kRightLeg},
    {J::kLeftFoot, J::kRightFoot},         {J::kLeftToeBase, J::kRightToeBase}};

}  // namespace

namespace {

// The solids and landmarks a fit stands on. Closing holes also bridges narrow gaps between limbs (a hand
// hanging beside the thigh), so the solid may be closed less than asked (`closing`); an arm resting on the
// body may need a solid cut along surface seams (`armField`, `armMarks`), whose arm paths are used for the
// side whose uncut path was the shorter.
struct FitSolids {
  SolidField field;                              // the solid the trunk and legs are fitted in
  HumanoidLandmarks marks;                       // found in `field`
  int closing = 0;                               // voxels of closing `field` was built with
  int seamCells = 0;                             // voxels cut in `armField`, 0 when not cut
  std::optional<SolidField> armField;            // the cut solid, when cutting found agreeing arms
  std::optional<HumanoidLandmarks> armMarks;     // found in `armField`
  std::array<bool, 2> cutSide = {false, false};  // per side (left, right): the arm is fitted in `armField`

  const MedialPath& armPath(int side) const {
    const HumanoidLandmarks& source = cutSide[side] ? *armMarks : marks;
    return source.paths[side == 0 ? HumanoidLandmarks::kLeftArm : HumanoidLandmarks::kRightArm];
  }
  const SolidField& armSolid(int side) const { return cutSide[side] ? *armField : field; }
};

// The solid and landmarks, closing less when the extremities are not all found.
Result<FitSolids> findLandmarksClosingLess(std::span<const Vec3> positions,
                                           std::span<const std::uint32_t> indices,
                                           const HumanoidFitOptions& options,
                                           Result<HumanoidLandmarks>& found) {
  Result<SolidField> field = buildSolidField(positions, indices, options.resolution, options.closingRadius);
  if (!field) return field.error();
  found = findHumanoidLandmarks(*field);
  int closing = options.closingRadius;
  while (!found && closing > 0) {
    --closing;
    Result<SolidField> finer = buildSolidField(positions, indices, options.resolution, closing);
    if (!finer) break;
    Result<HumanoidLandmarks> retried = findHumanoidLandmarks(*finer);
    if (!retried) continue;
    field = std::move(finer);
    found = std::move(retried);
  }
  FitSolids solids;
  solids.field = std::move(*field);
  solids.closing = closing;
  return solids;
}

// An arm resting on the body (a forearm on the hip) merges with it in the voxels, so the path to its hand
// runs through the hip and the hand found is an elbow or a thigh: its path is then much shorter than the
// other arm's. The solid is cut where surfaces far apart along the surface meet, and searched again, from
// the closing reached so far down. The arms are fitted in the cut solid, the trunk and legs in the uncut one
// when it gave them (cutting also parts thighs pressed together, which moves the leg paths off the hip
// joints).
void cutAlongSeams(FitSolids& solids, Result<HumanoidLandmarks>& found, std::span<const Vec3> positions,
                   std::span<const std::uint32_t> indices, const HumanoidFitOptions& options) {
  float lowY = std::numeric_limits<float>::infinity(), highY = -lowY;
  for (const Vec3& p : positions) {
    lowY = std::min(lowY, p.y());
    highY = std::max(highY, p.y());
  }
  const float meshHeight = highY - lowY;
  for (int radius = solids.closing; radius >= 0; --radius) {
    Result<SolidField> closed = buildSolidField(positions, indices, options.resolution, radius);
    if (!closed) break;
    SeamCut cut = cutSurfaceSeams(*closed, positions, indices, kSeamJump * meshHeight);
    if (cut.cutCells == 0) continue;
    Result<HumanoidLandmarks> retried = findHumanoidLandmarks(cut.field);
    if (!retried || !humanoidArmsAgree(*retried)) continue;
    solids.seamCells = cut.cutCells;
    solids.armField = std::move(cut.field);
    solids.armMarks = std::move(*retried);
    if (!found) {
      solids.field = std::move(*closed);
      found = Result<HumanoidLandmarks>(*solids.armMarks);
      solids.closing = radius;
    }
    return;
  }
}

Result<FitSolids> findFitSolids(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                const HumanoidFitOptions& options) {
  Result<HumanoidLandmarks> found = makeError(ErrorCode::kInvalidData, "no landmarks searched");
  Result<FitSolids> solids = findLandmarksClosingLess(positions, indices, options, found);
  if (!solids) return solids;
  if (!found || !humanoidArmsAgree(*found)) cutAlongSeams(*solids, found, positions, indices, options);
  if (!found) return found.error();
  solids->marks = std::move(*found);
  const float leftLength = solids->marks.paths[HumanoidLandmarks::kLeftArm].length();
  const float rightLength = solids->marks.paths[HumanoidLandmarks::kRightArm].length();
  solids->cutSide = {solids->armMarks.has_value() && leftLength < rightLength,
                     solids->armMarks.has_value() && rightLength < leftLength};
  return solids;
}

// Hips to head top at fixed fractions of the head-to-pelvis medial path.
void placeTrunk(const HumanoidLandmarks& marks, std::vector<Vec3>& joints) {
  const MedialPath& trunk = marks.paths[HumanoidLandmarks::kTrunk];
  const TrunkFractions fractions;
  const float trunkLength = trunk.length();
  joints[idx(J::kHips)] = trunk.at(fractions.hips * trunkLength);
  joints[idx(J::kSpine)] = trunk.at(fractions.spine * trunkLength);
  joints[idx(J::kSpine1)] = trunk.at(fractions.spine1 * trunkLength);
  joints[idx(J::kSpine2)] = trunk.at(fractions.spine2 * trunkLength);
  joints[idx(J::kNeck)] = trunk.at(fractions.neck * trunkLength);
  joints[idx(J::kHead)] = trunk.at(fractions.head * trunkLength);
  joints[idx(J::kHeadTop)] = Vec3(joints[idx(J::kHead)].x(), marks.topY, joints[idx(J::kHead)].z());
}

// Both arms; a body is symmetric, so when one hand was found flat and the other not, the other takes its
// hand length.
std::array<ArmFit, 2> fitArms(const FitSolids& solids, const ArmMesh& mesh, const Vec3& neck, float height) {
  const float shoulderY = neck.y() - kShoulderBelowNeck * height;
  std::array<ArmFit, 2> arms;
  for (int side = 0; side < 2; ++side) {
    arms[side] =
        fitHumanoidArm(solids.armSolid(side), solids.armPath(side), mesh, height, shoulderY, neck.x());
  }
  for (int side = 0; side < 2; ++side) {
    const ArmFit& other = arms[1 - side];
    if (arms[side].flatHand || !other.flatHand) continue;
    arms[side] = fitHumanoidArm(solids.armSolid(side), solids.armPath(side), mesh, height, shoulderY,
                                neck.x(), other.handLength);
  }
  return arms;
}

// The legs along their medial paths (hip below the hips joint, ankle at a fixed height, knee half way),
// the arms where they were fitted, and each clavicle near the top of the sternum.
// The hip joint at height `hipY`, on the thigh's line: the line fitted (least squares, x and z against y) to
// the leg's medial path between kThighLineFrom and kThighLineTo of the height below the hip, carried up;
// points where the two legs' paths are nearer than twice the thigh's depth are left out (thick thighs that
// touch merge in the voxels, and the path runs between them).
// The path itself bends towards the crotch where the thighs meet the pelvis, so a point on it near the hip's
// height lies inside of the ball of the femur, where an artist puts the joint.
Vec3 hipOnThighLine(const SolidField& field, const MedialPath& leg, const MedialPath& otherLeg, float hipY,
                    float height) {
  double n = 0.0, sy = 0.0, syy = 0.0, sx = 0.0, sxy = 0.0, sz = 0.0, szy = 0.0;
  for (const Vec3& p : leg.points) {
    const float below = hipY - p.y();
    if (below < kThighLineFrom * height || below > kThighLineTo * height) continue;
    const Vec3 other = otherLeg.at(arcWhereDescendsTo(otherLeg, p.y()));
    if (std::abs(p.x() - other.x()) < 2.0f * field.depthAt(p))
      continue;  // thighs merged: the path is between
    n += 1.0;
    sy += p.y();
    syy += double(p.y()) * p.y();
    sx += p.x();
    sxy += double(p.x()) * p.y();
    sz += p.z();
    szy += double(p.z()) * p.y();
  }
  const double spread = n * syy - sy * sy;
  if (n < 3.0 || !(spread > 1e-12)) {
    const Vec3 thigh = leg.at(arcWhereDescendsTo(leg, hipY - kThighLineFrom * height));
    return Vec3(thigh.x(), hipY, thigh.z());
  }
  const auto atHip = [&](double s, double sv) {
    const double slope = (n * sv - sy * s) / spread;
    return static_cast<float>((s - slope * sy) / n + slope * hipY);
  };
  return Vec3(atHip(sx, sxy), hipY, atHip(sz, szy));
}

void placeLimbs(const SolidField& field, const HumanoidLandmarks& marks, const std::array<ArmFit, 2>& arms,
                std::vector<Vec3>& joints) {
  const float height = marks.height();
  const Vec3 neck = joints[idx(J::kNeck)];
  for (int side = 0; side < 2; ++side) {
    const int arm = side == 0 ? 0 : idx(J::kRightShoulder) - idx(J::kLeftShoulder);
    const int leg = side == 0 ? 0 : idx(J::kRightUpLeg) - idx(J::kLeftUpLeg);
    const MedialPath& legPath =
        marks.paths[side == 0 ? HumanoidLandmarks::kLeftLeg : HumanoidLandmarks::kRightLeg];

    const float hipY = joints[idx(J::kHips)].y() - kHipBelowHips * height;
    const MedialPath& otherLeg =
        marks.paths[side == 0 ? HumanoidLandmarks::kRightLeg : HumanoidLandmarks::kLeftLeg];
    const Vec3 hip = hipOnThighLine(field, legPath, otherLeg, hipY, height);
    const float hipArc = arcWhereDescendsTo(legPath, hipY);
    const float ankleArc = arcWhereDescendsTo(legPath, marks.floorY + kAnkleHeight * height);
    joints[idx(J::kLeftUpLeg) + leg] = hip;
    joints[idx(J::kLeftLeg) + leg] = legPath.at(0.5f * (hipArc + ankleArc));
    joints[idx(J::kLeftFoot) + leg] = legPath.at(ankleArc);
    joints[idx(J::kLeftToeBase) + leg] = legPath.at(kToeFromTip * height);

    const ArmFit& armFit = arms[side];
    joints[idx(J::kLeftArm) + arm] = armFit.shoulder;
    joints[idx(J::kLeftForeArm) + arm] = armFit.elbow;
    joints[idx(J::kLeftHand) + arm] = armFit.wrist;
    const float sideSign = side == 0 ? 1.0f : -1.0f;
    Vec3 clavicle =
        neck + kClavicleShare * (armFit.shoulder - neck) - Vec3(0.0f, kClavicleDrop * height, 0.0f);
    if (sideSign * (clavicle.x() - neck.x()) < kClavicleSide * height)
      clavicle.x() = neck.x() + sideSign * kClavicleSide * height;
    joints[idx(J::kLeftShoulder) + arm] = clavicle;
  }
}

// A stylized model's stub feet end their medial paths under the ankle, so the ball of the foot found along
// the path lies under or behind it and the foot bone points down the shin's line. The ball is then placed
// from the foot's own vertices: between the ankle and the foremost vertex, a third of the way up from the
// sole. Returns a sentence for the report when a foot was placed so, else "".
std::string placeStubFeetBalls(std::span<const Vec3> positions, float height, std::vector<Vec3>& joints) {
  std::string placed;
  for (const J foot : {J::kLeftFoot, J::kRightFoot}) {
    const int ball = idx(foot) + 1;  // each foot's ToeBase follows it
    const Vec3 ankle = joints[idx(foot)];
    if (joints[ball].z() - ankle.z() >= kStubFootReach * height) continue;
    float tipZ = ankle.z();
    float soleY = ankle.y();
    for (const Vec3& p : positions) {
      if (p.y() > ankle.y() || std::abs(p.x() - ankle.x()) > kFootRegionHalfWidth * height) continue;
      tipZ = std::max(tipZ, p.z());
      soleY = std::min(soleY, p.y());
    }
    if (tipZ - ankle.z() < kStubFootReach * height) continue;
    joints[ball] = Vec3(ankle.x(), soleY + kBallShareOfAnkleHeight * (ankle.y() - soleY),
                        ankle.z() + kBallShareOfReach * (tipZ - ankle.z()));
    placed = "stub feet (toe tips " + std::to_string(std::lround(100.0f * (tipZ - ankle.z()))) +
             " cm ahead of the ankles): each ball of the foot placed from the foot's foremost vertex";
  }
  return placed;
}

// Joints outside the solid moved into it; returns how many moved.
int moveIntoSolid(const SolidField& field, std::vector<Vec3>& joints) {
  int moved = 0;
  for (Vec3& joint : joints) {
    bool movedThis = false;
    joint = moveInside(field, joint, movedThis);
    moved += movedThis ? 1 : 0;
  }
  return moved;
}

// Left/right pairs that mirror each other about the hips within the tolerance are made exactly symmetric,
// and the centre line straight when all do; returns the note saying so.
std::string symmetrize(std::vector<Vec3>& joints, const HumanoidFitOptions& options, float height) {
  const float centreX = joints[idx(J::kHips)].x();
  const auto mirror = [centreX](const Vec3& p) { return Vec3(2.0f * centreX - p.x(), p.y(), p.z()); };
  int symmetric = 0;
  float worst = 0.0f;
  for (const auto& [left, right] : kMirrorPairs) {
    const float mismatch = (joints[idx(left)] - mirror(joints[idx(right)])).norm();
    worst = std::max(worst, mismatch);
    if (mismatch > options.symmetryTolerance * height) continue;
    const Vec3 average = 0.5f * (joints[idx(left)] + mirror(joints[idx(right)]));
    joints[idx(left)] = average;
    joints[idx(right)] = mirror(average);
    ++symmetric;
  }
  const int pairs = static_cast<int>(std::size(kMirrorPairs));
  if (symmetric == pairs) {
    for (const J centre : {J::kSpine, J::kSpine1, J::kSpine2, J::kNeck, J::kHead, J::kHeadTop}) {
      joints[idx(centre)].x() = centreX;
    }
  }
  return std::to_string(symmetric) + " of " + std::to_string(pairs) +
         " left/right joint pairs mirror each other within " + percent(options.symmetryTolerance) +
         " of the height (worst " + percent(worst / height) +
         "): made symmetric about x = " + std::to_string(centreX);
}

// A joint in a voxel the surface passes through (a flat hand one or two voxels thick, or a joint the
// mirroring moved) may still lie outside the true surface: it is checked against the triangles and moved to
// the nearest point inside within a voxel. Returns how many moved.
int moveInsideSurface(const SolidField& field, std::span<const Vec3> positions,
                      std::span<const std::uint32_t> indices, std::vector<Vec3>& joints) {
  int moved = 0;
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    if (j == idx(J::kHeadTop)) continue;  // an end point on the top of the head, not a joint
    Vec3& joint = joints[j];
    const Eigen::Vector3i at = field.grid.cellOf(joint);
    if (field.grid.cells[field.grid.index(at.x(), at.y(), at.z())] == VoxelGrid::kInside) continue;
    bool movedThis = false;
    const float voxel = field.grid.voxelSize;
    joint = nearestInsideMesh(joint, positions, indices, kInsideSearchStep * voxel,
                              kInsideSearchRadius * voxel, movedThis);
    moved += movedThis ? 1 : 0;
  }
  return moved;
}

// What each of the 23 joints was placed from, before any joint is moved inside or mirrored.
std::vector<std::string> placementSources(const std::array<ArmFit, 2>& arms) {
  const TrunkFractions trunk;
  const auto onTrunk = [](float fraction) {
    return "the trunk's medial path, " + percent(fraction) + " of the way from the head's top to the pelvis";
  };
  std::vector<std::string> from(kHumanoidJointCount);
  from[idx(J::kHips)] = onTrunk(trunk.hips);
  from[idx(J::kSpine)] = onTrunk(trunk.spine);
  from[idx(J::kSpine1)] = onTrunk(trunk.spine1);
  from[idx(J::kSpine2)] = onTrunk(trunk.spine2);
  from[idx(J::kNeck)] = onTrunk(trunk.neck);
  from[idx(J::kHead)] = onTrunk(trunk.head);
  from[idx(J::kHeadTop)] = "the mesh's top, above the head joint";
  for (int side = 0; side < 2; ++side) {
    const int arm = side == 0 ? 0 : idx(J::kRightShoulder) - idx(J::kLeftShoulder);
    const int leg = side == 0 ? 0 : idx(J::kRightUpLeg) - idx(J::kLeftUpLeg);
    from[idx(J::kLeftShoulder) + arm] = percent(kClavicleShare) +
                                        " of the way from the neck to the upper-arm joint, " +
                                        percent(kClavicleDrop) + " of the height lower";
    from[idx(J::kLeftArm) + arm] = arms[side].shoulderFrom;
    from[idx(J::kLeftForeArm) + arm] = arms[side].elbowFrom;
    from[idx(J::kLeftHand) + arm] = arms[side].wristFrom;
    from[idx(J::kLeftUpLeg) + leg] =
        "the thigh's line (fitted to the leg's path over the thigh) at the hip's height";
    from[idx(J::kLeftLeg) + leg] = "the leg's path, half way from the hip's height to the ankle";
    from[idx(J::kLeftFoot) + leg] =
        "the leg's path at " + percent(kAnkleHeight) + " of the height above the floor";
    from[idx(J::kLeftToeBase) + leg] =
        "the foot's path, " + percent(kToeFromTip) + " of the height back from the toe tip";
  }
  return from;
}

// Both hands' fingers, from each final wrist to its arm's extremity; kept when both hands have five.
void fitFingers(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                const std::array<ArmFit, 2>& arms, HumanoidFit& fit) {
  std::array<HandFingersFit, 2> hands;
  for (int side = 0; side < 2; ++side) {
    const Vec3& wrist = fit.joints[idx(side == 0 ? J::kLeftHand : J::kRightHand)];
    hands[side] = fitHandFingers(positions, indices, wrist, arms[side].extremity, fit.height);
    fit.detected.push_back((side == 0 ? "left hand: " : "right hand: ") + hands[side].note);
  }
  if (hands[0].fingers.empty() || hands[1].fingers.empty()) {
    if (!hands[0].fingers.empty() || !hands[1].fingers.empty())
      fit.warnings.push_back("fingers found on one hand only: no finger joints on either");
    return;
  }
  for (const HandFingersFit& hand : hands) {
    for (size_t f = 0; f < hand.fingers.size(); ++f) {
      fit.fingerJoints.insert(fit.fingerJoints.end(), hand.fingers[f].begin(), hand.fingers[f].end());
      fit.foundFrom.insert(fit.foundFrom.end(), hand.foundFrom[f].begin(), hand.foundFrom[f].end());
    }
  }
}

}  // namespace

Result<HumanoidFit> fitHumanoid(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                const HumanoidFitOptions& options) {
  Result<FitSolids> solids = findFitSolids(positions, indices, options);
  if (!solids) return solids.error();
  const HumanoidLandmarks& marks = solids->marks;
  const float height = marks.height();
  HumanoidFit fit;
  fit.height = height;
  fit.detected = marks.notes;
  if (solids->closing != options.closingRadius) {
    fit.assumptions.push_back("limbs touching after closing holes of " +
                              std::to_string(options.closingRadius) + " voxels: the solid was closed by " +
                              std::to_string(solids->closing) + " instead");
  }
  if (solids->seamCells > 0) {
    fit.detected.push_back("an arm touching the body: " + std::to_string(solids->seamCells) +
                           " voxels cut where surfaces far apart along the surface meet");
  }
  std::vector<Vec3>& joints = fit.joints;
  joints.assign(kHumanoidJointCount, Vec3::Zero());
  placeTrunk(marks, joints);
  const std::array<ArmFit, 2> arms =
      fitArms(*solids, ArmMesh{positions, indices}, joints[idx(J::kNeck)], height);
  for (const ArmFit& each : arms) fit.detected.push_back(each.note);
  placeLimbs(solids->field, marks, arms, joints);
  fit.foundFrom = placementSources(arms);
  // Each later step that moves a joint says so in its source.
  std::vector<Vec3> before = joints;
  const auto noteMoves = [&](const std::string& what) {
    for (int j = 0; j < kHumanoidJointCount; ++j) {
      if (joints[j] != before[j]) fit.foundFrom[j] += "; " + what;
    }
    before = joints;
  };
  if (std::string stub = placeStubFeetBalls(positions, height, joints); !stub.empty()) {
    fit.detected.push_back(std::move(stub));
    for (const J ball : {J::kLeftToeBase, J::kRightToeBase}) {
      if (joints[idx(ball)] != before[idx(ball)])
        fit.foundFrom[idx(ball)] = "the foot's foremost vertex, a third up from the sole (a stub foot)";
    }
    before = joints;
  }
  if (const int moved = moveIntoSolid(solids->field, joints); moved > 0)
    fit.warnings.push_back(std::to_string(moved) + " joints fell outside the volume and were moved inside");
  noteMoves("moved inside the solid");
  if (options.symmetrize) fit.detected.push_back(symmetrize(joints, options, height));
  noteMoves("averaged with its mirror image");
  if (const int moved = moveInsideSurface(solids->field, positions, indices, joints); moved > 0) {
    fit.warnings.push_back(
        std::to_string(moved) +
        " joints lay outside the surface in voxels it passes through and were moved inside");
  }
  noteMoves("moved inside the surface");
  fitFingers(positions, indices, arms, fit);
  fit.assumptions.push_back("upright body: +Y up, facing +Z, left +X");
  fit.assumptions.push_back("trunk joints at fixed fractions of the head-to-pelvis medial path");
  return fit;
}

Result<Skeleton> humanoidSkeleton(const std::vector<Vec3>& joints, const std::vector<Vec3>& fingerJoints) {
  if (static_cast<int>(joints.size()) != kHumanoidJointCount) {
    return makeError(ErrorCode::kInvalidData, "expected " + std::to_string(kHumanoidJointCount) +
                                                  " joint positions, found " + std::to_string(joints.size()));
  }
  if (!fingerJoints.empty() && static_cast<int>(fingerJoints.size()) != 2 * kHandFingerJointCount) {
    return makeError(ErrorCode::kInvalidData, "expected 0 or " + std::to_string(2 * kHandFingerJointCount) +
                                                  " finger joint positions, found " +
                                                  std::to_string(fingerJoints.size()));
  }
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<int> primary(kHumanoidJointCount, -1);
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    names.emplace_back(humanoidJointName(static_cast<J>(j)));
    const J parent = humanoidJointParent(static_cast<J>(j));
    parents.push_back(parent == J::kCount ? kNoParent : idx(parent));
  }
  primary[idx(J::kHips)] = idx(J::kSpine);
  primary[idx(J::kSpine2)] = idx(J::kNeck);
  std::vector<Vec3> positions = joints;
  if (!fingerJoints.empty()) {
    positions.insert(positions.end(), fingerJoints.begin(), fingerJoints.end());
    primary[idx(J::kLeftHand)] = handMainFingerJoint(true);
    primary[idx(J::kRightHand)] = handMainFingerJoint(false);
    for (int f = 0; f < 2 * kHandFingerJointCount; ++f) {
      const bool left = f < kHandFingerJointCount;
      const int inHand = f % kHandFingerJointCount;
      names.push_back(humanoidFingerJointName(left, inHand / kJointsPerFinger, inHand % kJointsPerFinger));
      parents.push_back(fingerJointParent(f));
      primary.push_back(-1);
    }
  }
  Result<SkeletonFromPositions> built = skeletonFromPositions(names, parents, positions, primary);
  if (!built) return built.error();
  built->skeleton.name = "humanoid";
  return std::move(built->skeleton);
}

}  // namespace rigforge
