#include "rigforge/rig/humanoid_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "mesh_point_grid.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "solid_field.hpp"
#include "voxel_paths.hpp"

namespace rigforge {
namespace {

// Where a standing humanoid has what, as fractions of its height (as humanoid_landmarks.cpp finds them).
constexpr float kDeepestLow = 0.3f;           // the deepest point is searched between these heights
constexpr float kDeepestHigh = 0.75f;         //
constexpr float kLegTipBand = 0.25f;          // leg-like: tip below this height
constexpr float kHeadTipBand = 0.75f;         // head-like: tip above this height …
constexpr float kHeadTipHalfWidth = 0.1f;     // … and within this distance of the centre line
constexpr float kHeadAboveShoulders = 0.03f;  // the head joint at least this far above both upper arms

// Cue weights in the geometric mean, and the floor that keeps a zero cue from making it undefined.
constexpr float kCountWeight = 2.0f;
constexpr float kShapeWeight = 1.0f;
constexpr float kLowestCue = 0.01f;

std::string formatCue(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

// 1 at or below `good`, 0 at or beyond `bad`, linear between (either order).
float rampScore(float value, float good, float bad) {
  const float t = (value - good) / (bad - good);
  return std::clamp(1.0f - t, 0.0f, 1.0f);
}

Vec3 cellCentre(const SolidField& field, int cell) {
  const Eigen::Vector3i& d = field.grid.dims;
  return field.grid.centre(cell % d.x(), (cell / d.x()) % d.y(), cell / (d.x() * d.y()));
}

int persistenceRoot(std::vector<int>& parent, int cell) {
  while (parent[cell] != cell) {
    parent[cell] = parent[parent[cell]];
    cell = parent[cell];
  }
  return cell;
}

// Peaks of `distance` over the solid cells that stand out by at least `prominence` (0-dimensional
// persistence: cells are added from the farthest down, a component is born at its peak and dies when it
// meets one with a higher peak; the global peak never dies and stands out by its whole distance).
std::vector<int> prominentPeaks(const SolidField& field, const std::vector<float>& distance,
                                float prominence) {
  std::vector<int> order;
  for (int cell = 0; cell < field.grid.cellCount(); ++cell) {
    if (std::isfinite(distance[cell])) order.push_back(cell);
  }
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return distance[a] != distance[b] ? distance[a] > distance[b] : a < b; });
  std::vector<int> parent(field.grid.cellCount(), -1);
  std::vector<int> peakOf(field.grid.cellCount(), -1);  // per component root, its highest cell
  std::vector<int> peaks;
  const Eigen::Vector3i& dims = field.grid.dims;
  std::vector<int> roots;
  for (const int cell : order) {
    const int x = cell % dims.x(), y = (cell / dims.x()) % dims.y(), z = cell / (dims.x() * dims.y());
    roots.clear();
    for (int oz = std::max(0, z - 1); oz <= std::min(dims.z() - 1, z + 1); ++oz) {
      for (int oy = std::max(0, y - 1); oy <= std::min(dims.y() - 1, y + 1); ++oy) {
        for (int ox = std::max(0, x - 1); ox <= std::min(dims.x() - 1, x + 1); ++ox) {
          const int other = field.grid.index(ox, oy, oz);
          if (parent[other] < 0) continue;
          const int root = persistenceRoot(parent, other);
          if (std::find(roots.begin(), roots.end(), root) == roots.end()) roots.push_back(root);
        }
      }
    }
    if (roots.empty()) {
      parent[cell] = cell;
      peakOf[cell] = cell;
      continue;
    }
    const int elder = *std::max_element(roots.begin(), roots.end(), [&](int a, int b) {
      return distance[peakOf[a]] != distance[peakOf[b]] ? distance[peakOf[a]] < distance[peakOf[b]]
                                                        : peakOf[a] > peakOf[b];
    });
    for (const int root : roots) {
      if (root == elder) continue;
      if (distance[peakOf[root]] - distance[cell] >= prominence) peaks.push_back(peakOf[root]);
      parent[root] = elder;
    }
    parent[cell] = elder;
  }
  if (!order.empty()) peaks.push_back(peakOf[persistenceRoot(parent, order.front())]);
  return peaks;
}

// Area-weighted surface samples drawn with a fixed seed.
std::vector<Vec3> checkSurfaceSamples(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                      int count, std::uint32_t seed) {
  std::vector<double> cumulative;
  double total = 0.0;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vec3& a = positions[indices[t]];
    total += 0.5 * double((positions[indices[t + 1]] - a).cross(positions[indices[t + 2]] - a).norm());
    cumulative.push_back(total);
  }
  std::vector<Vec3> samples;
  if (!(total > 0.0)) return samples;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const size_t t = std::min<size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), uniform(rng) * total) - cumulative.begin(),
        cumulative.size() - 1);
    const float r1 = float(std::sqrt(uniform(rng))), r2 = float(uniform(rng));
    const Vec3& a = positions[indices[3 * t]];
    const Vec3& b = positions[indices[3 * t + 1]];
    const Vec3& c = positions[indices[3 * t + 2]];
    samples.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c);
  }
  return samples;
}

// Mean distance from the samples mirrored across x = their mean x to the nearest sample.
float mirrorMismatch(const std::vector<Vec3>& samples) {
  if (samples.empty()) return 0.0f;
  double centre = 0.0;
  for (const Vec3& p : samples) centre += p.x();
  centre /= double(samples.size());
  const PointGrid grid(samples);
  double sum = 0.0;
  for (const Vec3& p : samples) {
    float distance = 0.0f;
    grid.nearest(Vec3(float(2.0 * centre) - p.x(), p.y(), p.z()), &distance);
    sum += distance;
  }
  return float(sum / double(samples.size()));
}

std::string countPhrase(int count, const char* what) {
  return (count == 0 ? std::string("no ") : std::to_string(count) + " ") + what;
}

HumanoidCue headCue(const HumanoidConfidence& c, std::span<const Vec3> joints, float height) {
  HumanoidCue cue{"head",
                  c.heads == 1   ? 1.0f
                  : c.heads == 0 ? 0.05f
                                 : std::pow(0.5f, float(c.heads - 1)),
                  countPhrase(c.heads, "head-like extremities")};
  if (joints.size() == static_cast<size_t>(kHumanoidJointCount)) {
    const float head = joints[static_cast<int>(HumanoidJoint::kHead)].y();
    const float shoulders = std::max(joints[static_cast<int>(HumanoidJoint::kLeftArm)].y(),
                                     joints[static_cast<int>(HumanoidJoint::kRightArm)].y());
    const float above = (head - shoulders) / height;
    if (above < kHeadAboveShoulders) cue.score *= 0.3f;
    cue.found += formatCue(", the fitted head %.2f of the height above the shoulders", above);
  }
  return cue;
}

HumanoidCue insideCue(const SolidField& field, std::span<const Vec3> joints) {
  int inside = 0, total = 0;
  const auto solidAt = [&](const Vec3& p) {
    const Eigen::Vector3i at = field.grid.cellOf(p);
    return field.component[field.grid.index(at.x(), at.y(), at.z())] >= 0;
  };
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    const HumanoidJoint parent = humanoidJointParent(static_cast<HumanoidJoint>(j));
    if (parent == HumanoidJoint::kCount || static_cast<HumanoidJoint>(j) == HumanoidJoint::kHeadTop) continue;
    total += 2;
    inside += solidAt(joints[j]) ? 1 : 0;
    inside += solidAt(0.5f * (joints[j] + joints[static_cast<int>(parent)])) ? 1 : 0;
  }
  const float share = total > 0 ? float(inside) / float(total) : 0.0f;
  return {"joints inside", rampScore(share, 0.95f, 0.6f),
          std::to_string(inside) + " of " + std::to_string(total) + " joints and bone midpoints inside"};
}

// The weighted geometric mean of the cues (limbs and head count twice).
float scoreOf(const std::vector<HumanoidCue>& cues) {
  double weighted = 0.0, weights = 0.0;
  for (const HumanoidCue& cue : cues) {
    const float weight = cue.name == "limbs" || cue.name == "head" ? kCountWeight : kShapeWeight;
    weighted += weight * std::log(std::max(cue.score, kLowestCue));
    weights += weight;
  }
  return float(std::exp(weighted / weights));
}

}  // namespace

std::string HumanoidConfidence::found() const {
  return countPhrase(legs, "leg-like") + ", " + countPhrase(arms, "arm-like") + " and " +
         countPhrase(heads, "head-like extremities");
}

std::string HumanoidConfidence::summary() const {
  std::string out = formatCue("%.2f (", score);
  for (size_t i = 0; i < cues.size(); ++i) {
    out += (i > 0 ? ", " : "") + cues[i].name + formatCue(" %.2f", cues[i].score);
  }
  return out + ")";
}

std::string HumanoidConfidence::refusal() const {
  return "expected a humanoid (one head, two arms, two legs), found " + found() +
         formatCue(": humanoid confidence %.2f below %.2f", score, kHumanoidThreshold) + summary().substr(4);
}

Result<HumanoidCheck> HumanoidCheck::build(std::span<const Vec3> positions,
                                           std::span<const std::uint32_t> indices,
                                           const HumanoidCheckOptions& options) {
  Result<SolidField> built = buildSolidField(positions, indices, options.resolution, options.closingRadius);
  if (!built) return built.error();
  HumanoidCheck check;
  check.field_ = std::make_shared<const SolidField>(std::move(*built));
  const SolidField& field = *check.field_;
  if (field.mainComponent < 0) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a closed or nearly closed body, found no solid volume");
  }
  Vec3 low = Vec3::Constant(std::numeric_limits<float>::infinity());
  Vec3 high = -low;
  for (int cell = 0; cell < field.grid.cellCount(); ++cell) {
    if (!field.inMain(cell)) continue;
    low = low.cwiseMin(cellCentre(field, cell));
    high = high.cwiseMax(cellCentre(field, cell));
  }
  const Vec3 extent = high - low + Vec3::Constant(field.grid.voxelSize);
  const float height = check.height_ = extent.y();
  int seed = -1;
  for (int pass = 0; pass < 2 && seed < 0; ++pass) {
    for (int cell = 0; cell < field.grid.cellCount(); ++cell) {
      if (!field.inMain(cell)) continue;
      const float h = (cellCentre(field, cell).y() - low.y()) / height;
      if (pass == 0 && (h < kDeepestLow || h > kDeepestHigh)) continue;
      if (seed < 0 || field.depth[cell] > field.depth[seed]) seed = cell;
    }
  }
  const Vec3 centre = cellCentre(field, seed);
  const VoxelDistances geodesic = voxelShortestPaths(field, seed);

  HumanoidConfidence& confidence = check.mesh_;
  for (const int peak : prominentPeaks(field, geodesic.distance, options.prominence * height)) {
    const Vec3 tip = cellCentre(field, peak);
    const float h = (tip.y() - low.y()) / height;
    if (h < kLegTipBand) {
      ++confidence.legs;
    } else if (h > kHeadTipBand && std::abs(tip.x() - centre.x()) < kHeadTipHalfWidth * height) {
      ++confidence.heads;
    } else {
      ++confidence.arms;
    }
  }
  const int wrongLimbs = std::abs(confidence.legs - 2) + std::abs(confidence.arms - 2);
  confidence.cues.push_back({"limbs", std::pow(0.6f, float(wrongLimbs)),
                             countPhrase(confidence.legs, "leg-like") + " and " +
                                 countPhrase(confidence.arms, "arm-like extremities")});
  confidence.cues.push_back(headCue(confidence, {}, height));
  const float width = extent.x() / height, depth = extent.z() / height;
  const float widthScore = width < 0.15f ? rampScore(width, 0.15f, 0.05f) : rampScore(width, 1.25f, 1.7f);
  confidence.cues.push_back({"proportions", widthScore * rampScore(depth, 0.45f, 0.9f),
                             formatCue("width %.2f and depth %.2f of the height", width, depth)});
  const float mirror =
      mirrorMismatch(checkSurfaceSamples(positions, indices, options.symmetrySamples, options.seed)) / height;
  confidence.cues.push_back({"symmetry", rampScore(mirror, 0.02f, 0.08f),
                             formatCue("left/right mirror error %.3f of the height", mirror)});
  int solidCells = 0;
  for (const int cells : field.componentCells) solidCells += cells;
  const float mainShare = float(field.componentCells[field.mainComponent]) / float(std::max(1, solidCells));
  confidence.cues.push_back({"one body", rampScore(mainShare, 0.9f, 0.6f),
                             formatCue("%.0f%% of the solid in its largest piece", 100.0 * mainShare)});
  confidence.score = scoreOf(confidence.cues);
  return check;
}

float HumanoidCheck::bestWithJoints() const {
  std::vector<HumanoidCue> cues = mesh_.cues;
  cues.push_back({"joints inside", 1.0f, ""});
  return scoreOf(cues);
}

HumanoidConfidence HumanoidCheck::withJoints(std::span<const Vec3> joints) const {
  HumanoidConfidence confidence = mesh_;
  if (joints.size() != static_cast<size_t>(kHumanoidJointCount)) return confidence;
  for (HumanoidCue& cue : confidence.cues) {
    if (cue.name == "head") cue = headCue(confidence, joints, height_);
  }
  confidence.cues.push_back(insideCue(*field_, joints));
  confidence.score = scoreOf(confidence.cues);
  return confidence;
}

Result<HumanoidConfidence> assessHumanoid(std::span<const Vec3> positions,
                                          std::span<const std::uint32_t> indices,
                                          std::span<const Vec3> joints, const HumanoidCheckOptions& options) {
  Result<HumanoidCheck> check = HumanoidCheck::build(positions, indices, options);
  if (!check) return check.error();
  return check->withJoints(joints);
}

}  // namespace rigforge
