#include "humanoid_landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "voxel_paths.hpp"

namespace rigforge {
namespace {

// Where an upright humanoid's extremities are, as fractions of its height.
constexpr float kFeetBand = 0.25f;         // feet: below this height
constexpr float kHandsOutside = 0.05f;     // hands: at least this far to the side of the torso centre
constexpr float kHeadBand = 0.75f;         // head: above this height
constexpr float kHeadHalfWidth = 0.1f;     // head: within this distance of the torso centre line
constexpr float kMinimumReach = 0.2f;      // an extremity is at least this far (geodesically) from the torso
constexpr float kLowestCrotch = 0.3f;      // the crotch is searched down to this height
constexpr float kCrotchDepthRatio = 0.5f;  // legs are apart where the middle is this much shallower than they
constexpr float kLegAboveCrotch = 0.1f;    // leg paths end this far above the crotch
constexpr float kPelvisAboveCrotch = 0.05f;  // the pelvis joint above the crotch
constexpr float kUsualPelvisHeight =
    0.53f;                              // usual pelvis joint height (hip joints near 0.51, anatomy tables)
constexpr int kPeakRadius = 3;          // voxels: an extremity is the farthest cell of its neighbourhood
constexpr float kUprightCosine = 0.7f;  // legs and trunk within about 45° of +Y

std::string describe(const Vec3& p) {
  std::ostringstream out;
  out.precision(3);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

Vec3 centreOf(const SolidField& field, int cell) {
  const Eigen::Vector3i& d = field.grid.dims;
  return field.grid.centre(cell % d.x(), (cell / d.x()) % d.y(), cell / (d.x() * d.y()));
}

// Cell positions with a small moving average, so paths do not zig-zag along voxel rows.
MedialPath smoothPath(const SolidField& field, const std::vector<int>& cells, int last) {
  MedialPath path;
  const int count = last + 1;
  std::vector<Vec3> raw(count);
  for (int i = 0; i < count; ++i) raw[i] = centreOf(field, cells[i]);
  constexpr int kWindow = 2;
  for (int i = 0; i < count; ++i) {
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (int k = std::max(0, i - kWindow); k <= std::min(count - 1, i + kWindow); ++k, ++n) sum += raw[k];
    path.points.push_back(i == 0 || i == count - 1 ? raw[i] : Vec3(sum / float(n)));
  }
  path.arcLength.push_back(0.0f);
  for (size_t i = 1; i < path.points.size(); ++i) {
    path.arcLength.push_back(path.arcLength.back() + (path.points[i] - path.points[i - 1]).norm());
  }
  return path;
}

// The point of `path` (from an extremity inwards) where it first comes down to height `y`, walking from its
// inner end.
Vec3 pointAtHeight(const MedialPath& path, float y) {
  for (int i = static_cast<int>(path.points.size()) - 1; i >= 0; --i) {
    if (path.points[i].y() <= y) return path.points[i];
  }
  return path.points.front();
}

// Appends a point to a path, extending its arc length.
void appendPoint(MedialPath& path, const Vec3& point) {
  const float previous =
      path.points.empty() ? 0.0f : path.arcLength.back() + (point - path.points.back()).norm();
  path.points.push_back(point);
  path.arcLength.push_back(previous);
}

// Index of the last cell of `cells` (from a foot inwards) before the path first rises above `y`.
int lastBelow(const SolidField& field, const std::vector<int>& cells, float y) {
  for (size_t i = 0; i < cells.size(); ++i) {
    if (centreOf(field, cells[i]).y() > y) return std::max(0, static_cast<int>(i) - 1);
  }
  return static_cast<int>(cells.size()) - 1;
}

// Index along `path` (cells from an extremity to the seed) of its first cell that `other` also visits.
int firstShared(const std::vector<int>& path, const std::vector<int>& other) {
  for (size_t i = 0; i < path.size(); ++i) {
    if (std::find(other.begin(), other.end(), path[i]) != other.end()) return static_cast<int>(i);
  }
  return static_cast<int>(path.size()) - 1;
}

}  // namespace

Vec3 MedialPath::at(float s) const {
  if (points.empty()) return Vec3::Zero();
  if (s <= 0.0f) return points.front();
  if (s >= length()) return points.back();
  const size_t upper = std::upper_bound(arcLength.begin(), arcLength.end(), s) - arcLength.begin();
  const size_t lower = upper - 1;
  const float span = arcLength[upper] - arcLength[lower];
  const float t = span > 0.0f ? (s - arcLength[lower]) / span : 0.0f;
  return points[lower] + t * (points[upper] - points[lower]);
}

float MedialPath::arcOfNearest(const Vec3& point) const {
  float best = std::numeric_limits<float>::infinity();
  float arc = 0.0f;
  for (size_t i = 0; i < points.size(); ++i) {
    const float d = (points[i] - point).squaredNorm();
    if (d < best) {
      best = d;
      arc = arcLength[i];
    }
  }
  return arc;
}

namespace {

// Floor, top and the deepest cell's depth of the main component, into `marks`; returns the depth.
float measureSolid(const SolidField& field, HumanoidLandmarks& marks) {
  marks.floorY = std::numeric_limits<float>::infinity();
  marks.topY = -std::numeric_limits<float>::infinity();
  float maxDepth = 0.0f;
  for (int cell = 0; cell < field.grid.cellCount(); ++cell) {
    if (!field.inMain(cell)) continue;
    const float y = centreOf(field, cell).y();
    marks.floorY = std::min(marks.floorY, y);
    marks.topY = std::max(marks.topY, y);
    maxDepth = std::max(maxDepth, field.depth[cell]);
  }
  return maxDepth;
}

// The torso seed: the deepest cell between 40 % and 70 % of the height, or -1.
int torsoSeed(const SolidField& field, const HumanoidLandmarks& marks) {
  const float height = marks.height();
  int seed = -1;
  for (int cell = 0; cell < field.grid.cellCount(); ++cell) {
    if (!field.inMain(cell)) continue;
    const float y = centreOf(field, cell).y() - marks.floorY;
    if (y < 0.4f * height || y > 0.7f * height) continue;
    if (seed < 0 || field.depth[cell] > field.depth[seed]) seed = cell;
  }
  return seed;
}

// Per cell, the step weight of the medial paths: a step through deep cells is cheap.
std::vector<float> medialWeights(const SolidField& field, float maxDepth) {
  std::vector<float> weight(field.grid.cellCount(), 1.0f);
  for (int cell = 0; cell < field.grid.cellCount(); ++cell) {
    if (!field.inMain(cell)) continue;
    const float relative = std::max(field.depth[cell], 0.5f * field.grid.voxelSize) / maxDepth;
    weight[cell] = std::min(1000.0f, 1.0f / (relative * relative));
  }
  return weight;
}

// True when no cell within kPeakRadius voxels of `cell` is farther: candidates are local maxima of a
// distance, so a region's boundary cutting through a limb (a thigh entering the hands' region) does not
// count.
bool isPeak(const SolidField& field, const std::vector<float>& distance, int cell) {
  const Eigen::Vector3i& dims = field.grid.dims;
  const int x = cell % dims.x(), y = (cell / dims.x()) % dims.y(), z = cell / (dims.x() * dims.y());
  for (int oz = std::max(0, z - kPeakRadius); oz <= std::min(dims.z() - 1, z + kPeakRadius); ++oz) {
    for (int oy = std::max(0, y - kPeakRadius); oy <= std::min(dims.y() - 1, y + kPeakRadius); ++oy) {
      for (int ox = std::max(0, x - kPeakRadius); ox <= std::min(dims.x() - 1, x + kPeakRadius); ++ox) {
        const int other = field.grid.index(ox, oy, oz);
        if (std::isfinite(distance[other]) && distance[other] > distance[cell]) return false;
      }
    }
  }
  return true;
}

// The farthest peak of `distance` whose cell centre satisfies `inRegion`, or -1.
template <typename Region>
int farthestIn(const SolidField& field, const std::vector<float>& distance, Region&& inRegion) {
  int best = -1;
  for (int cell = 0; cell < field.grid.cellCount(); ++cell) {
    if (!std::isfinite(distance[cell])) continue;
    if (best >= 0 && distance[cell] <= distance[best]) continue;
    if (!inRegion(centreOf(field, cell)) || !isPeak(field, distance, cell)) continue;
    best = cell;
  }
  return best;
}

// The cells of the five extremities.
struct Extremities {
  int leftFoot = -1;
  int rightFoot = -1;
  int leftHand = -1;
  int rightHand = -1;
  int head = -1;
};

// Five extremities: the geodesically farthest points from the torso in the regions where an upright body
// has them (legs and arms may touch each other, so one region per extremity rather than one search).
Result<Extremities> findExtremities(const SolidField& field, const VoxelDistances& geodesic,
                                    const HumanoidLandmarks& marks) {
  const float height = marks.height();
  const float centreX = marks.seed.x();
  const float lowBand = marks.floorY + kFeetBand * height;
  const auto inHeadRegion = [&](const Vec3& p) {
    return p.y() > marks.floorY + kHeadBand * height && std::abs(p.x() - centreX) < kHeadHalfWidth * height;
  };
  Extremities ends;
  ends.leftFoot =
      farthestIn(field, geodesic.distance, [&](const Vec3& p) { return p.y() < lowBand && p.x() > centreX; });
  ends.rightFoot = farthestIn(field, geodesic.distance,
                              [&](const Vec3& p) { return p.y() < lowBand && p.x() <= centreX; });
  // Hands anywhere from hanging beside the thighs to raised: the farthest extremity off the mid-plane that
  // is not a foot or the head.
  ends.leftHand = farthestIn(field, geodesic.distance, [&](const Vec3& p) {
    return p.y() >= lowBand && p.x() > centreX + kHandsOutside * height && !inHeadRegion(p);
  });
  ends.rightHand = farthestIn(field, geodesic.distance, [&](const Vec3& p) {
    return p.y() >= lowBand && p.x() < centreX - kHandsOutside * height && !inHeadRegion(p);
  });
  ends.head = farthestIn(field, geodesic.distance, inHeadRegion);
  const std::pair<int, const char*> found[] = {
      {ends.leftFoot, "a left foot (x > the torso's, in the lowest quarter)"},
      {ends.rightFoot, "a right foot (x < the torso's, in the lowest quarter)"},
      {ends.leftHand, "a left hand (an extremity to the +X side)"},
      {ends.rightHand, "a right hand (an extremity to the -X side)"},
      {ends.head, "a head (an extremity at the top, above the torso)"}};
  for (const auto& [cell, what] : found) {
    if (cell < 0 || geodesic.distance[cell] < kMinimumReach * height) {
      return makeError(ErrorCode::kInvalidData, std::string("expected ") + what +
                                                    ", found none; is the body upright (+Y), facing +Z?");
    }
  }
  return ends;
}

// The medial paths from the torso seed to each extremity, as cells, extremity first.
struct ExtremityPaths {
  std::vector<int> head;
  std::vector<int> leftLeg;
  std::vector<int> rightLeg;
  std::vector<int> leftArm;
  std::vector<int> rightArm;
};

// The crotch: the highest height below the torso where the two legs' medial paths are separated, i.e. the
// point midway between them is outside the body or much shallower than either leg (thighs that touch).
Vec3 findCrotch(const SolidField& field, const ExtremityPaths& paths, const HumanoidLandmarks& marks) {
  const MedialPath fullLeft = smoothPath(field, paths.leftLeg, static_cast<int>(paths.leftLeg.size()) - 1);
  const MedialPath fullRight = smoothPath(field, paths.rightLeg, static_cast<int>(paths.rightLeg.size()) - 1);
  const float step = field.grid.voxelSize;
  for (float y = marks.seed.y(); y > marks.floorY + kLowestCrotch * marks.height(); y -= step) {
    const Vec3 left = pointAtHeight(fullLeft, y);
    const Vec3 right = pointAtHeight(fullRight, y);
    const Vec3 middle = 0.5f * (left + right);
    const float legDepth = std::min(field.depthAt(left), field.depthAt(right));
    if ((left - right).norm() > 2.0f * step && field.depthAt(middle) < kCrotchDepthRatio * legDepth)
      return middle;
  }
  return 0.5f * (fullLeft.points.front() + fullRight.points.front());
}

// The pelvis: where the two legs' medial paths merge when that is at a usual hip height (a narrow pelvis),
// else just above the crotch (a wide pelvis, where the leg paths run apart up into the torso): whichever
// lies closer to the usual hip height. Sets the pelvis and the trunk, leg and arm paths.
void placePelvisAndPaths(const SolidField& field, const ExtremityPaths& paths, HumanoidLandmarks& marks) {
  const float height = marks.height();
  const int leftLegEnd = firstShared(paths.leftLeg, paths.rightLeg);
  const int rightLegEnd = firstShared(paths.rightLeg, paths.leftLeg);
  const Vec3 merge = centreOf(field, paths.leftLeg[leftLegEnd]);
  const Vec3 aboveCrotch = marks.crotch + Vec3(0.0f, kPelvisAboveCrotch * height, 0.0f);
  const float usualY = marks.floorY + kUsualPelvisHeight * height;
  const bool byMerge = std::abs(merge.y() - usualY) <= std::abs(aboveCrotch.y() - usualY);
  MedialPath trunk = smoothPath(field, paths.head, static_cast<int>(paths.head.size()) - 1);
  if (byMerge) {
    marks.pelvis = merge;
    marks.paths[HumanoidLandmarks::kLeftLeg] = smoothPath(field, paths.leftLeg, leftLegEnd);
    marks.paths[HumanoidLandmarks::kRightLeg] = smoothPath(field, paths.rightLeg, rightLegEnd);
    for (int i = static_cast<int>(paths.leftLeg.size()) - 2; i >= leftLegEnd; --i)
      appendPoint(trunk, centreOf(field, paths.leftLeg[i]));
    marks.notes.push_back("pelvis where the leg paths merge, " + describe(merge));
  } else {
    marks.pelvis = aboveCrotch;
    const float legTop = aboveCrotch.y() + kLegAboveCrotch * height;
    marks.paths[HumanoidLandmarks::kLeftLeg] =
        smoothPath(field, paths.leftLeg, lastBelow(field, paths.leftLeg, legTop));
    marks.paths[HumanoidLandmarks::kRightLeg] =
        smoothPath(field, paths.rightLeg, lastBelow(field, paths.rightLeg, legTop));
    const Vec3 seedPoint = trunk.points.back();
    const float step = field.grid.voxelSize;
    const int segments = std::max(1, static_cast<int>((aboveCrotch - seedPoint).norm() / step));
    for (int i = 1; i <= segments; ++i) {
      appendPoint(trunk, seedPoint + (aboveCrotch - seedPoint) * (float(i) / float(segments)));
    }
    marks.notes.push_back("pelvis above the crotch at " + describe(marks.crotch) +
                          " (the leg paths merge only at " + describe(merge) + ")");
  }
  marks.paths[HumanoidLandmarks::kTrunk] = std::move(trunk);
  marks.paths[HumanoidLandmarks::kLeftArm] =
      smoothPath(field, paths.leftArm, firstShared(paths.leftArm, paths.head));
  marks.paths[HumanoidLandmarks::kRightArm] =
      smoothPath(field, paths.rightArm, firstShared(paths.rightArm, paths.head));
}

}  // namespace

Result<HumanoidLandmarks> findHumanoidLandmarks(const SolidField& field) {
  if (field.mainComponent < 0) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a closed or nearly closed body, found no solid volume");
  }
  HumanoidLandmarks marks;
  const float maxDepth = measureSolid(field, marks);
  const int seed = torsoSeed(field, marks);
  if (seed < 0)
    return makeError(ErrorCode::kInvalidData, "expected a torso at mid height, found no solid there");
  marks.seed = centreOf(field, seed);
  const VoxelDistances geodesic = voxelShortestPaths(field, seed);
  const VoxelDistances medial = voxelShortestPaths(field, seed, medialWeights(field, maxDepth));
  Result<Extremities> ends = findExtremities(field, geodesic, marks);
  if (!ends) return ends.error();
  const ExtremityPaths paths{tracePath(medial, ends->head), tracePath(medial, ends->leftFoot),
                             tracePath(medial, ends->rightFoot), tracePath(medial, ends->leftHand),
                             tracePath(medial, ends->rightHand)};
  marks.crotch = findCrotch(field, paths, marks);
  placePelvisAndPaths(field, paths, marks);
  const Vec3 head = centreOf(field, ends->head);
  const Vec3 feet = 0.5f * (centreOf(field, ends->leftFoot) + centreOf(field, ends->rightFoot));
  const Vec3 trunkDirection = (head - marks.pelvis).normalized();
  const Vec3 legDirection = (marks.pelvis - feet).normalized();
  if (!(trunkDirection.y() > kUprightCosine) || !(legDirection.y() > kUprightCosine)) {
    return makeError(
        ErrorCode::kInvalidData,
        "expected an upright body (pelvis above the feet, head above the pelvis along +Y), found the "
        "head at " +
            describe(head) + ", the pelvis at " + describe(marks.pelvis) + " and the feet at " +
            describe(feet));
  }
  marks.notes.push_back(
      "extremities: head top " + describe(head) + ", hands " + describe(centreOf(field, ends->leftHand)) +
      " and " + describe(centreOf(field, ends->rightHand)) + ", feet " +
      describe(centreOf(field, ends->leftFoot)) + " and " + describe(centreOf(field, ends->rightFoot)));
  return marks;
}

}  // namespace rigforge
