#include "humanoid_arm.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "limb_section.hpp"

namespace rigforge {
namespace {

// Arm proportions and thresholds, as fractions of the body's height unless said otherwise.
constexpr float kArmSampleFrom = 0.06f;    // the arm's own depth is sampled from here along the path…
constexpr float kArmSampleTo = 0.2f;       // …to here (forearm and upper arm)
constexpr float kLeaveSearchFrom = 0.1f;   // the path cannot leave the arm nearer the extremity than this
constexpr float kTorsoDepthJump = 1.5f;    // × the arm's depth: the path has entered the torso
constexpr float kEntrySampleFrom = 0.12f;  // the arm's depth for that test is sampled from here…
constexpr float kEntrySampleTo = 0.3f;     // …to here (forearm and upper arm of a usual arm)
constexpr float kTurnStep = 0.04f;         // arc over which the path's new direction is measured
constexpr float kTurnHistory = 0.1f;       // arc over which its previous direction is measured
constexpr float kTurnCosine = 0.9f;        // a turn sharper than about 25°…
constexpr float kTurnMedial = 0.25f;       // …towards the mid-plane (not an elbow's bend) leaves the arm
constexpr float kUpperArmSpan = 0.12f;     // the upper arm's direction is taken over this arc before leaving
constexpr float kEntryBend = 0.05f;        // arc before a torso entry where the path already bends inwards
constexpr float kEntryToJoint = 0.012f;    // shoulder joint beyond the torso entry (arms held out)
constexpr float kMaxOutlineOffset = 2.0f;  // × the upper arm's depth: farthest joint from the outline
constexpr float kUpperArmShare = 0.56f;    // upper arm's share of shoulder-to-wrist
constexpr float kOutlineSearchBack = 0.05f;      // the shoulder's outline is looked for this far inwards
constexpr float kHandSearch = 0.16f;             // a flat hand is looked for this far from the extremity
constexpr float kHandStartsBy = 0.05f;           // a hand is flat from its extremity to at least this far
constexpr float kFlatAspect = 1.45f;             // cross-section width / thickness of a hand
constexpr float kRoundAspect = 1.3f;             // … and of a wrist
constexpr float kHandShare[2] = {0.19f, 0.28f};  // a hand's share of the arm (anatomical tables: 0.245)
constexpr float kStumpWrist = 0.035f;            // wrist from the extremity of an arm without a hand

// Depths at the path's points whose arc length lies within [from, to] metres.
std::vector<float> depthsAlong(const SolidField& field, const MedialPath& path, float from, float to) {
  std::vector<float> depths;
  for (size_t i = 0; i < path.points.size(); ++i) {
    if (path.arcLength[i] >= from && path.arcLength[i] <= to) depths.push_back(field.depthAt(path.points[i]));
  }
  return depths;
}

float medianOf(std::vector<float> values, float fallback) {
  if (values.empty()) return fallback;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Arc length at which the path leaves the arm: where it enters the torso (its depth jumps) or turns sharply
// (an armpit fused to the torso, which the path cuts across); the path's end when neither happens. `entered`
// says which.
float armLeaveArc(const SolidField& field, const MedialPath& arm, float height, float armDepth, float side,
                  bool& entered) {
  entered = false;
  for (size_t i = 0; i < arm.points.size(); ++i) {
    const float s = arm.arcLength[i];
    if (s < kLeaveSearchFrom * height) continue;
    if (field.depthAt(arm.points[i]) > kTorsoDepthJump * armDepth) {
      entered = true;
      return s;
    }
    const float bend = s - kTurnStep * height;
    const Vec3 now = arm.points[i] - arm.at(bend);
    const Vec3 before = arm.at(bend) - arm.at(bend - kTurnHistory * height);
    if (!(now.norm() > 0.0f) || !(before.norm() > 0.0f)) continue;
    const Vec3 a = before.normalized(), b = now.normalized();
    if (a.dot(b) < kTurnCosine && side * (a.x() - b.x()) > kTurnMedial) return bend;
  }
  return arm.length();
}

// Arc length of the wrist from the extremity: where a flat hand at the extremity gives way to a round
// wrist, or kStumpWrist when the extremity is no flat hand. `flat` says which.
float wristArc(const SolidField& field, const LimbSurface* surface, const MedialPath& arm, float height,
               float armDepth, bool& flat) {
  flat = false;
  const float step = field.grid.voxelSize;
  const float limit = std::min(kHandSearch * height, 0.5f * arm.length());
  const float span = 0.02f * height;
  float flatUntil = -1.0f;
  for (float s = 2.0f * step; s <= limit; s += step) {
    const Vec3 axis = arm.at(s + span) - arm.at(std::max(0.0f, s - span));
    if (!(axis.norm() > 0.0f)) continue;
    const float aspect = limbSectionAspect(field, surface, arm.at(s), axis.normalized(), 3.0f * armDepth);
    if (aspect >= kFlatAspect && (flat || s <= kHandStartsBy * height)) {
      flat = true;
      flatUntil = s;
    } else if (flat && aspect <= kRoundAspect) {
      return 0.5f * (flatUntil + s);
    } else if (!flat && s > kHandStartsBy * height) {
      break;
    }
  }
  if (flat) return flatUntil;
  return std::min(kStumpWrist * height, 0.25f * arm.length());
}

// The point `s` metres along a polyline given by points.
Vec3 alongPolyline(const std::vector<Vec3>& points, float s) {
  for (size_t i = 1; i < points.size(); ++i) {
    const float piece = (points[i] - points[i - 1]).norm();
    if (s <= piece && piece > 0.0f) return points[i - 1] + (s / piece) * (points[i] - points[i - 1]);
    s -= piece;
  }
  return points.back();
}

// The solid's extent across z at (x, y): its middle, or `fallback` where the column is empty.
float middleZ(const SolidField& field, float x, float y, float fallback) {
  const VoxelGrid& grid = field.grid;
  const Eigen::Vector3i c = grid.cellOf(Vec3(x, y, fallback));
  int low = -1, high = -1;
  for (int z = 0; z < grid.dims.z(); ++z) {
    if (!field.inMain(grid.index(c.x(), c.y(), z))) continue;
    if (low < 0) low = z;
    high = z;
  }
  if (low < 0) return fallback;
  return 0.5f * (grid.centre(c.x(), c.y(), low).z() + grid.centre(c.x(), c.y(), high).z());
}

// How far the solid reaches from `from` along x towards `side` (±1) at the height and depth of `from`,
// counting a cell as solid when any cell within two voxels in z is. From a point outside (an upper arm's
// line that runs up past the shoulder's side), the first solid met walking back towards the mid-plane, up
// to `maxBack` metres; `from` itself when there is none.
float outlineX(const SolidField& field, const Vec3& from, float side, float maxBack) {
  const VoxelGrid& grid = field.grid;
  const Eigen::Vector3i c = grid.cellOf(from);
  const auto solidAround = [&](int x) {
    for (int z = std::max(0, c.z() - 2); z <= std::min(grid.dims.z() - 1, c.z() + 2); ++z) {
      if (field.inMain(grid.index(x, c.y(), z))) return true;
    }
    return false;
  };
  int x = c.x();
  const int direction = side > 0.0f ? 1 : -1;
  if (!solidAround(x)) {
    const int limit = static_cast<int>(maxBack / grid.voxelSize);
    int back = 0;
    while (back < limit && x - direction >= 0 && x - direction < grid.dims.x() && !solidAround(x)) {
      x -= direction;
      ++back;
    }
    if (!solidAround(x)) return from.x();
  }
  while (x + direction >= 0 && x + direction < grid.dims.x() && solidAround(x + direction)) x += direction;
  return grid.centre(x, c.y(), c.z()).x() + 0.5f * side * grid.voxelSize;
}

}  // namespace

ArmFit fitHumanoidArm(const SolidField& field, const MedialPath& arm, const ArmMesh& mesh, float height,
                      float shoulderY, float centreX, float knownHandLength) {
  ArmFit fit;
  fit.extremity = arm.points.front();
  const float side = arm.points.front().x() >= centreX ? 1.0f : -1.0f;
  const float armDepth =
      medianOf(depthsAlong(field, arm, kArmSampleFrom * height, kArmSampleTo * height), field.grid.voxelSize);
  const float entryDepth =
      medianOf(depthsAlong(field, arm, kEntrySampleFrom * height, kEntrySampleTo * height), armDepth);
  bool entered = false;
  const float leave = armLeaveArc(field, arm, height, entryDepth, side, entered);
  // The upper arm's line ends where the path leaves the arm; a path that enters the torso already bends
  // towards its centre over the last stretch before the depth jump, which is left out.
  const float upperTo = std::max(kArmSampleFrom * height, leave - (entered ? kEntryBend * height : 0.0f));
  const float upperFrom = std::max(kArmSampleFrom * height, upperTo - kUpperArmSpan * height);
  const float upperDepth = medianOf(depthsAlong(field, arm, upperFrom, upperTo), armDepth);
  const Vec3 leavePoint = arm.at(leave);
  Vec3 up = arm.at(upperTo) - arm.at(upperFrom);
  up = up.norm() > 1e-6f ? Vec3(up.normalized()) : Vec3(Vec3::UnitY());
  const float slope = std::abs(up.y());

  // Arms that hang or are held in an A: the joint is at the shoulders' height, inside the body's outline by
  // the upper arm's half-width at that height (its depth over the cosine of its angle from vertical).
  Vec3 byHeight = leavePoint;
  if (slope > 1e-3f) byHeight = leavePoint + ((shoulderY - leavePoint.y()) / up.y()) * up;
  byHeight.y() = shoulderY;
  const float outline = outlineX(field, byHeight, side, kOutlineSearchBack * height);
  const float inset = std::min(upperDepth / std::max(slope, 1e-3f), kMaxOutlineOffset * upperDepth);
  if (outline != byHeight.x()) byHeight.x() = outline - side * inset;
  byHeight.z() = middleZ(field, byHeight.x(), byHeight.y(), leavePoint.z());
  // Arms held out: just beyond where the path enters the torso.
  const Vec3 byEntry = arm.at(leave + (entered ? kEntryToJoint * height : 0.0f));
  const float w = std::clamp((slope - 0.3f) / 0.4f, 0.0f, 1.0f);
  fit.shoulder = w * byHeight + (1.0f - w) * byEntry;
  fit.shoulderFrom =
      w >= 1.0f   ? "the shoulders' height, inside the body's outline by the upper arm's half-width"
      : w <= 0.0f ? "just past where the arm's path enters the torso (an arm held out)"
                  : "between the shoulders' height inside the outline and where the arm's path "
                    "enters the torso, by the upper arm's slope";

  // The chain: the path from the extremity to where it leaves the arm (or to its point nearest the joint,
  // when that comes first), then straight to the joint.
  const float jointArc = std::min(arm.arcOfNearest(fit.shoulder), leave);
  std::vector<Vec3> chain;
  for (size_t i = 0; i < arm.points.size() && arm.arcLength[i] < jointArc; ++i)
    chain.push_back(arm.points[i]);
  chain.push_back(arm.at(jointArc));
  chain.push_back(fit.shoulder);
  fit.length = 0.0f;
  for (size_t i = 1; i < chain.size(); ++i) fit.length += (chain[i] - chain[i - 1]).norm();

  std::optional<LimbSurface> surface;
  if (!mesh.positions.empty())
    surface = limbSurfaceNear(mesh.positions, mesh.indices, arm.points.front(),
                              std::min(kHandSearch * height, 0.5f * arm.length()) + 3.0f * armDepth);
  float wrist = wristArc(field, surface ? &*surface : nullptr, arm, height, armDepth, fit.flatHand);
  if (fit.flatHand) wrist = std::clamp(wrist, kHandShare[0] * fit.length, kHandShare[1] * fit.length);
  if (!fit.flatHand && knownHandLength > 0.0f) wrist = knownHandLength;
  fit.wristFrom = fit.flatHand ? "where the flat hand gives way to the round wrist along the arm's path"
                  : knownHandLength > 0.0f
                      ? "the other hand's length from the arm's extremity (no flat hand found on this one)"
                      : "near the arm's extremity (no flat hand: a stump or a fist)";
  wrist = std::min(wrist, 0.5f * fit.length);
  fit.handLength = wrist;
  fit.wrist = alongPolyline(chain, wrist);
  fit.elbow = alongPolyline(chain, fit.length - kUpperArmShare * (fit.length - wrist));
  fit.elbowFrom = "the arm's path, " + std::to_string(std::lround(100.0f * kUpperArmShare)) +
                  " % of the way from the shoulder joint to the wrist";

  std::ostringstream note;
  note.precision(3);
  note << (side > 0.0f ? "left" : "right") << " arm: " << fit.length
       << " m from its extremity to the shoulder, "
       << (fit.flatHand ? "a flat hand" : "no flat hand (wrist near the extremity)") << ", upper arm "
       << std::acos(std::clamp(slope, 0.0f, 1.0f)) * 57.2958f << "° from vertical, its path "
       << (entered ? "enters the torso" : "turns into the torso") << " " << leave << " m from the extremity";
  fit.note = note.str();
  return fit;
}

}  // namespace rigforge
