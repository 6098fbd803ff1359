#include "rigforge/rig/humanoid_fitter.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rigforge/rig/humanoid_landmarks.hpp"
#include "rigforge/rig/skeleton_from_positions.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"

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
constexpr float kAnkleHeight = 0.045f;    // ankle joint above the floor
constexpr float kHipBelowHips = 0.02f;    // hip joints below the pelvis joint
constexpr float kToeFromTip = 0.058f;     // ball of the foot, along the foot from the toe tip
constexpr float kWristFromTip = 0.1f;     // wrist, along the hand from the finger tip
constexpr float kArmLength = 0.42f;       // shoulder joint to finger tip (anatomical tables: 0.44)
constexpr float kArmLengthRange = 0.05f;  // how far the detected arm length may depart from kArmLength
constexpr float kUpperArmLine[2] = {0.25f, 0.31f};  // arcs from the finger tip that fit the upper arm
constexpr float kShoulderBelowNeck = 0.035f;        // shoulder joints below the neck joint
constexpr float kTorsoDepthJump = 1.5f;  // depth × the arm's own depth where an arm path enters the torso
constexpr float kEntryToJoint = 0.012f;  // shoulder joint beyond that entry along the arm
constexpr float kUpperArmShare = 0.56f;  // upper arm's share of shoulder-to-wrist
constexpr float kClavicleShare = 0.2f;   // clavicle start, from the neck towards the shoulder joint
constexpr float kClavicleDrop = 0.02f;   // clavicle start below the neck joint

int idx(J joint) { return static_cast<int>(joint); }

// Arc length from the finger tip at which an arm path enters the torso: where its depth first exceeds
// kTorsoDepthJump × the arm's own median depth, plus kEntryToJoint. Clear for arms held out, blurred for arms
// close to the body.
float torsoEntryArc(const SolidField& field, const MedialPath& arm, float height) {
  std::vector<float> depths;
  for (size_t i = 0; i < arm.points.size(); ++i) {
    if (arm.arcLength[i] > 0.12f * height && arm.arcLength[i] < 0.3f * height) {
      depths.push_back(field.depthAt(arm.points[i]));
    }
  }
  if (depths.empty()) return kArmLength * height;
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  const float armDepth = depths[depths.size() / 2];
  for (size_t i = 0; i < arm.points.size(); ++i) {
    if (arm.arcLength[i] > 0.12f * height && field.depthAt(arm.points[i]) > kTorsoDepthJump * armDepth) {
      return arm.arcLength[i] + kEntryToJoint * height;
    }
  }
  return kArmLength * height;
}

// The shoulder joint of an arm path from the finger tip. Where the arm hangs close to the body the medial
// path cuts through the armpit into the torso, so the joint is taken on the straight upper-arm line (fitted
// to the path just above the elbow) rather than on the path, at an arc length from two estimates blended by
// the arm's slope: the shoulder's height below the neck (good for lowered or raised arms) and the path's
// entry into the torso (good for arms held out), never further than kArmLengthRange from the usual arm
// length. `arc` receives the arc length the joint corresponds to.
Vec3 shoulderJointOf(const SolidField& field, const MedialPath& arm, float height, float shoulderY,
                     float& arc) {
  const float lowArc = kUpperArmLine[0] * height;
  const Vec3 low = arm.at(lowArc);
  Vec3 direction = arm.at(kUpperArmLine[1] * height) - low;
  const float usual = kArmLength * height;
  if (!(direction.norm() > 1e-6f)) {
    arc = std::min(usual, arm.length());
    return arm.at(arc);
  }
  direction.normalize();
  const float slope = std::abs(direction.y());
  const float byEntry = torsoEntryArc(field, arm, height);
  const float byHeight = slope > 1e-3f ? lowArc + (shoulderY - low.y()) / direction.y() : byEntry;
  const float w = std::clamp((slope - 0.3f) / 0.4f, 0.0f, 1.0f);
  arc = std::clamp(w * byHeight + (1.0f - w) * byEntry, usual - kArmLengthRange * height,
                   usual + kArmLengthRange * height);
  return low + (arc - lowArc) * direction;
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

Result<HumanoidFit> fitHumanoid(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                const HumanoidFitOptions& options) {
  Result<SolidField> field = buildSolidField(positions, indices, options.resolution, options.closingRadius);
  if (!field) return field.error();
  Result<HumanoidLandmarks> found = findHumanoidLandmarks(*field);
  if (!found) return found.error();
  const HumanoidLandmarks& marks = *found;
  const float height = marks.height();
  const float floorY = marks.floorY;

  HumanoidFit fit;
  fit.height = height;
  fit.detected = marks.notes;
  std::vector<Vec3>& joints = fit.joints;
  joints.assign(kHumanoidJointCount, Vec3::Zero());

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

  for (int side = 0; side < 2; ++side) {
    const int arm = side == 0 ? 0 : idx(J::kRightShoulder) - idx(J::kLeftShoulder);
    const int leg = side == 0 ? 0 : idx(J::kRightUpLeg) - idx(J::kLeftUpLeg);
    const MedialPath& legPath =
        marks.paths[side == 0 ? HumanoidLandmarks::kLeftLeg : HumanoidLandmarks::kRightLeg];
    const MedialPath& armPath =
        marks.paths[side == 0 ? HumanoidLandmarks::kLeftArm : HumanoidLandmarks::kRightArm];

    const float hipY = joints[idx(J::kHips)].y() - kHipBelowHips * height;
    const Vec3 thigh = legPath.at(arcWhereDescendsTo(legPath, hipY - 0.05f * height));
    const Vec3 hip(thigh.x(), hipY, thigh.z());
    const float hipArc = legPath.arcOfNearest(hip);
    const float ankleArc = arcWhereDescendsTo(legPath, floorY + kAnkleHeight * height);
    joints[idx(J::kLeftUpLeg) + leg] = hip;
    joints[idx(J::kLeftLeg) + leg] = legPath.at(0.5f * (hipArc + ankleArc));
    joints[idx(J::kLeftFoot) + leg] = legPath.at(ankleArc);
    joints[idx(J::kLeftToeBase) + leg] = legPath.at(kToeFromTip * height);

    float shoulderArc = 0.0f;
    const Vec3 shoulderJoint = shoulderJointOf(
        *field, armPath, height, joints[idx(J::kNeck)].y() - kShoulderBelowNeck * height, shoulderArc);
    const float wristArc = std::min(kWristFromTip * height, shoulderArc);
    joints[idx(J::kLeftArm) + arm] = shoulderJoint;
    joints[idx(J::kLeftForeArm) + arm] = armPath.at(shoulderArc - kUpperArmShare * (shoulderArc - wristArc));
    joints[idx(J::kLeftHand) + arm] = armPath.at(wristArc);
    const Vec3& neck = joints[idx(J::kNeck)];
    joints[idx(J::kLeftShoulder) + arm] =
        neck + kClavicleShare * (shoulderJoint - neck) - Vec3(0.0f, kClavicleDrop * height, 0.0f);
  }

  int movedInside = 0;
  for (Vec3& joint : joints) {
    bool moved = false;
    joint = moveInside(*field, joint, moved);
    movedInside += moved ? 1 : 0;
  }
  if (movedInside > 0) {
    fit.warnings.push_back(std::to_string(movedInside) +
                           " joints fell outside the volume and were moved inside");
  }

  if (options.symmetrize) {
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
    fit.detected.push_back(std::to_string(symmetric) + " of " + std::to_string(pairs) +
                           " left/right joint pairs mirror each other within " +
                           percent(options.symmetryTolerance) + " of the height (worst " +
                           percent(worst / height) +
                           "): made symmetric about x = " + std::to_string(centreX));
  }
  fit.assumptions.push_back("upright body: +Y up, facing +Z, left +X");
  fit.assumptions.push_back("trunk joints at fixed fractions of the head-to-pelvis medial path");
  return fit;
}

Result<Skeleton> humanoidSkeleton(const std::vector<Vec3>& joints) {
  if (static_cast<int>(joints.size()) != kHumanoidJointCount) {
    return makeError(ErrorCode::kInvalidData, "expected " + std::to_string(kHumanoidJointCount) +
                                                  " joint positions, found " + std::to_string(joints.size()));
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
  Result<SkeletonFromPositions> built = skeletonFromPositions(names, parents, joints, primary);
  if (!built) return built.error();
  built->skeleton.name = "humanoid";
  return std::move(built->skeleton);
}

}  // namespace rigforge
