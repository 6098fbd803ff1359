#include "rigforge/rig/body_frame.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "mesh_point_grid.hpp"
#include "rigforge/core/length_unit.hpp"

namespace rigforge {

namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

// Area-weighted surface samples drawn with a fixed seed.
std::vector<Vec3> sampleSurface(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                const std::vector<double>& cumulativeArea, int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const auto uniform = [&rng] { return rng() / 4294967296.0; };
  std::vector<Vec3> samples;
  samples.reserve(count);
  const double total = cumulativeArea.back();
  for (int i = 0; i < count; ++i) {
    const double pick = uniform() * total;
    const size_t t = std::min<size_t>(
        std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), pick) - cumulativeArea.begin(),
        cumulativeArea.size() - 1);
    const float r1 = float(std::sqrt(uniform())), r2 = float(uniform());
    const Vec3& a = positions[indices[3 * t]];
    const Vec3& b = positions[indices[3 * t + 1]];
    const Vec3& c = positions[indices[3 * t + 2]];
    samples.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c);
  }
  return samples;
}

// Mean distance from the mirrored samples to the nearest target sample.
float mirrorError(const std::vector<Vec3>& queries, const PointGrid& targets, const Vec3& centre,
                  const Vec3& normal) {
  double sum = 0.0;
  for (const Vec3& p : queries) {
    const Vec3 mirrored = p - 2.0f * normal.dot(p - centre) * normal;
    float distance = 0.0f;
    targets.nearest(mirrored, &distance);
    sum += distance;
  }
  return float(sum / std::max<size_t>(1, queries.size()));
}

// Samples whose height above the lowest point (along `up`, as a fraction of the range) is in [from, to).
template <typename F>
void forSlab(const std::vector<Vec3>& samples, const Vec3& centre, const Vec3& up, float low, float range,
             float from, float to, F&& visit) {
  for (const Vec3& p : samples) {
    const float h = ((p - centre).dot(up) - low) / range;
    if (h >= from && h < to) visit(p - centre);
  }
}

// Share of a slab's samples near the mirror plane: low for two legs, high for a head.
float centreOccupancy(const std::vector<Vec3>& samples, const Vec3& centre, const Vec3& up, const Vec3& left,
                      float low, float range, float from, float to) {
  float lo = 1e30f, hi = -1e30f;
  std::vector<float> xs;
  forSlab(samples, centre, up, low, range, from, to, [&](const Vec3& d) {
    xs.push_back(d.dot(left));
    lo = std::min(lo, xs.back());
    hi = std::max(hi, xs.back());
  });
  if (xs.size() < 10) return -1.0f;
  const float band = 0.1f * (hi - lo);
  return float(std::count_if(xs.begin(), xs.end(), [band](float x) { return std::abs(x) < band; })) /
         float(xs.size());
}

}  // namespace

Transform MeshBodyFrame::meshToCanonical() const {
  Transform change;
  change.rotation = toCanonical();
  change.scale = Vec3::Constant(metresPerUnit);
  change.translation = -metresPerUnit * (change.rotation * origin);
  return change;
}

namespace {

Status checkTriangles(std::span<const Vec3> positions, std::span<const std::uint32_t> indices) {
  if (indices.size() < 3 || indices.size() % 3 != 0) {
    return makeError(ErrorCode::kInvalidData,
                     "expected at least one triangle (a multiple of 3 indices), found " +
                         std::to_string(indices.size()) + " indices",
                     {}, "indices");
  }
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= positions.size()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a vertex index below " + std::to_string(positions.size()) + ", found " +
                           std::to_string(indices[i]),
                       {}, "indices[" + std::to_string(i) + "]");
    }
    if (!positions[indices[i]].allFinite()) {
      return makeError(ErrorCode::kInvalidData, "expected finite vertex coordinates, found a NaN or infinity",
                       {}, "positions[" + std::to_string(indices[i]) + "]");
    }
  }
  return {};
}

// The surface's area-weighted moments: its centroid, covariance and principal axes (thinnest first).
struct SurfaceMoments {
  std::vector<double> cumulativeArea;  // per triangle, the area of it and every triangle before it
  Vec3 centre = Vec3::Zero();          // area centroid, mesh space
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  std::array<Vec3, 3> axes;   // unit principal axes, by increasing spread
  Eigen::Vector3d variances;  // along each axis
};

// ∫x dA and ∫x xᵀ dA = A/12 (Σ vᵢvᵢᵀ + s sᵀ) per triangle, s = Σ vᵢ.
Result<SurfaceMoments> surfaceMoments(std::span<const Vec3> positions,
                                      std::span<const std::uint32_t> indices) {
  const size_t triangles = indices.size() / 3;
  SurfaceMoments moments;
  moments.cumulativeArea.resize(triangles);
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d shift = positions[indices[0]].cast<double>();
  for (size_t t = 0; t < triangles; ++t) {
    const Eigen::Vector3d a = positions[indices[3 * t]].cast<double>() - shift;
    const Eigen::Vector3d b = positions[indices[3 * t + 1]].cast<double>() - shift;
    const Eigen::Vector3d c = positions[indices[3 * t + 2]].cast<double>() - shift;
    const double triangleArea = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d s = a + b + c;
    area += triangleArea;
    moments.cumulativeArea[t] = area;
    first += triangleArea * s / 3.0;
    second +=
        triangleArea / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(area > 0.0)) {
    return makeError(ErrorCode::kInvalidData, "expected triangles with a non-zero total area, found 0", {},
                     "indices");
  }
  const Eigen::Vector3d mean = first / area;
  moments.covariance = second / area - mean * mean.transpose();
  moments.centre = (mean + shift).cast<float>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(moments.covariance);
  for (int i = 0; i < 3; ++i) moments.axes[i] = solver.eigenvectors().col(i).cast<float>().normalized();
  moments.variances = solver.eigenvalues();
  return moments;
}

// The state of one detection, step by step: the axes found so far and the body's extent along up.
struct FrameSearch {
  const SurfaceMoments& moments;
  const std::vector<Vec3>& queries;  // surface samples that are mirrored
  const PointGrid& targets;          // denser surface samples the mirrored ones are compared with
  MeshBodyFrame& frame;              // notes and confidences as they are decided
  Vec3 up = Vec3::Zero();
  Vec3 left = Vec3::Zero();
  Vec3 facing = Vec3::Zero();
  float axisConfidence = 1.0f;  // of the choice of the up axis among the principal axes
  float low = 0.0f;             // lowest and highest extent along up from the centre, mesh units
  float high = 0.0f;
  float range = 0.0f;
};

// Steps 1-2 without a hint: front-back is the thinnest principal axis, left-right the one of the other two
// with the better mirror plane, up the last.
void chooseAxes(FrameSearch& search) {
  const SurfaceMoments& m = search.moments;
  search.facing = m.axes[0];
  const float e1 = mirrorError(search.queries, search.targets, m.centre, m.axes[1]);
  const float e2 = mirrorError(search.queries, search.targets, m.centre, m.axes[2]);
  search.left = e1 <= e2 ? m.axes[1] : m.axes[2];
  search.up = e1 <= e2 ? m.axes[2] : m.axes[1];
  search.axisConfidence = 1.0f - std::min(e1, e2) / std::max({e1, e2, 1e-12f});
  search.frame.notes.push_back(
      format("Front-back is the thinnest principal axis (spread %.3g against %.3g and %.3g); ",
             std::sqrt(m.variances[0]), std::sqrt(m.variances[1]), std::sqrt(m.variances[2])) +
      format("of the other two, the mirror test picks left-right (error %.3g against %.3g).",
             std::min(e1, e2), std::max(e1, e2)));
}

// Step 2 with a hint: up is the hinted mesh axis; of the surface's principal axes in the horizontal plane,
// left-right is the one with the better mirror plane.
void chooseAxesAround(FrameSearch& search, UpAxis hint) {
  const SurfaceMoments& m = search.moments;
  search.up = upVector(hint);
  const Eigen::Vector3d u = search.up.cast<double>();
  const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - u * u.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> planar(projector * m.covariance * projector);
  // Eigenvalue 0 belongs to `up`; the other two span the horizontal plane.
  std::array<Vec3, 2> horizontal;
  int n = 0;
  for (int i = 0; i < 3 && n < 2; ++i) {
    const Vec3 axis = planar.eigenvectors().col(i).cast<float>().normalized();
    if (std::abs(axis.dot(search.up)) < 0.5f) horizontal[n++] = axis;
  }
  const float e1 = mirrorError(search.queries, search.targets, m.centre, horizontal[0]);
  const float e2 = mirrorError(search.queries, search.targets, m.centre, horizontal[1]);
  search.left = e1 <= e2 ? horizontal[0] : horizontal[1];
  search.facing = e1 <= e2 ? horizontal[1] : horizontal[0];
  search.frame.notes.push_back(
      std::string("Up is ") + toString(hint) +
      format(" as requested; the mirror test picks left-right (error %.3g against %.3g).", std::min(e1, e2),
             std::max(e1, e2)));
}

// Extent along up, ignoring the outermost 0.05% of the vertices at each end (fins and spikes of a scan).
void measureAlongUp(FrameSearch& search, std::span<const Vec3> positions) {
  std::vector<float> heights;
  heights.reserve(positions.size());
  for (const Vec3& p : positions) heights.push_back((p - search.moments.centre).dot(search.up));
  const size_t skip = heights.size() / 2000;
  std::nth_element(heights.begin(), heights.begin() + skip, heights.end());
  search.low = heights[skip];
  std::nth_element(heights.begin(), heights.end() - 1 - skip, heights.end());
  search.high = heights[heights.size() - 1 - skip];
  search.range = std::max(search.high - search.low, 1e-12f);
}

// Step 3: two legs leave the middle of a slab near the feet empty while the head fills the middle of the
// slab near the top; when that is inconclusive, the area centroid lies above mid-height.
void chooseUpSign(FrameSearch& search) {
  const Vec3& centre = search.moments.centre;
  const float bottom =
      centreOccupancy(search.queries, centre, search.up, search.left, search.low, search.range, 0.03f, 0.15f);
  const float top =
      centreOccupancy(search.queries, centre, search.up, search.left, search.low, search.range, 0.85f, 0.97f);
  const float strength =
      (bottom < 0 || top < 0) ? 0.0f : std::abs(top - bottom) / std::max({top, bottom, 1e-6f});
  bool flip = false;
  float signConfidence = 0.0f;
  if (strength >= 0.3f) {
    flip = bottom > top;
    signConfidence = std::min(1.0f, strength);
    search.frame.notes.push_back(
        format("Up's sign: the middle of the slab near the feet is %.0f%% occupied against %.0f%% "
               "near the head (two legs against one head).",
               100.0 * std::min(top, bottom), 100.0 * std::max(top, bottom)));
  } else {
    const float centroidHeight = -search.low / search.range;
    flip = centroidHeight < 0.5f;
    signConfidence = std::min(1.0f, std::abs(centroidHeight - 0.5f) * 10.0f) * 0.5f;
    search.frame.notes.push_back(
        format("Up's sign from the area centroid (at %.0f%% of the height): the slab test was "
               "inconclusive (%.0f%% against %.0f%% central occupancy).",
               100.0 * std::max(centroidHeight, 1.0f - centroidHeight), 100.0 * bottom, 100.0 * top));
  }
  if (flip) {
    search.up = -search.up;
    std::swap(search.low, search.high);
    search.low = -search.low;
    search.high = -search.high;
  }
  search.frame.upConfidence = std::min(search.axisConfidence, signConfidence);
}

// Step 4: the feet reach forward of the shins; when that is inconclusive, the front of the head slab (nose
// and face) sticks out further from its mean than the back.
void chooseFacingSign(FrameSearch& search) {
  const Vec3& centre = search.moments.centre;
  const Vec3& up = search.up;
  const float low = search.low, range = search.range;
  double feet = 0.0, shins = 0.0;
  int feetCount = 0, shinCount = 0;
  forSlab(search.queries, centre, up, low, range, 0.0f, 0.05f, [&](const Vec3& d) {
    feet += d.dot(search.facing);
    ++feetCount;
  });
  forSlab(search.queries, centre, up, low, range, 0.12f, 0.25f, [&](const Vec3& d) {
    shins += d.dot(search.facing);
    ++shinCount;
  });
  const float reach = feetCount > 5 && shinCount > 5 ? float(feet / feetCount - shins / shinCount) : 0.0f;
  const float reachStrength = std::abs(reach) / (0.02f * range);
  if (reachStrength >= 0.25f) {
    if (reach < 0) search.facing = -search.facing;
    search.frame.facingConfidence = std::min(1.0f, reachStrength);
    search.frame.notes.push_back(format("Facing: the feet reach %.2g%% of the height ahead of the shins.",
                                        100.0 * std::abs(reach) / range));
    return;
  }
  float lo = 1e30f, hi = -1e30f;
  double sum = 0.0;
  int count = 0;
  forSlab(search.queries, centre, up, low, range, 0.86f, 0.96f, [&](const Vec3& d) {
    const float z = d.dot(search.facing);
    lo = std::min(lo, z);
    hi = std::max(hi, z);
    sum += z;
    ++count;
  });
  const float meanZ = count > 0 ? float(sum / count) : 0.0f;
  const float skew = count > 5 ? (hi - meanZ) - (meanZ - lo) : 0.0f;
  if (skew < 0) search.facing = -search.facing;
  search.frame.facingConfidence = std::min(1.0f, std::abs(skew) / (0.02f * range)) * 0.5f;
  search.frame.notes.push_back(
      format("Facing from the head's profile (nose side %.2g%% of the height further out): the "
             "feet test was inconclusive.",
             100.0 * std::abs(skew) / range));
}

// Step 5: the unit that makes the height human, else a rescale to 1.75 m.
void chooseUnit(MeshBodyFrame& frame) {
  const float range = frame.height;
  if (const LengthUnit* unit = humanHeightUnit(range, false)) {
    frame.unit = unit->name;
    frame.metresPerUnit = unit->metres;
    frame.notes.push_back(
        format("Unit: a height of %.4g units is %.3g m in ", range, range * frame.metresPerUnit) +
        frame.unit + ".");
    return;
  }
  frame.unit = "rescaled";
  frame.metresPerUnit = 1.75f / range;
  frame.notes.push_back(
      format("Rescaled: a height of %.4g units is no human height in m, cm, mm, inch, dm or ft, "
             "so it is scaled by %.4g to 1.75 m.",
             range, frame.metresPerUnit));
}

}  // namespace

Result<MeshBodyFrame> detectMeshBodyFrame(std::span<const Vec3> positions,
                                          std::span<const std::uint32_t> indices,
                                          const MeshBodyFrameOptions& options) {
  if (Status status = checkTriangles(positions, indices); !status) return status.error();
  Result<SurfaceMoments> moments = surfaceMoments(positions, indices);
  if (!moments) return moments.error();
  const std::vector<Vec3> queries =
      sampleSurface(positions, indices, moments->cumulativeArea, options.samples, options.seed);
  const PointGrid targets(
      sampleSurface(positions, indices, moments->cumulativeArea, 4 * options.samples, options.seed + 1));
  MeshBodyFrame frame;
  FrameSearch search{*moments, queries, targets, frame};
  if (!options.up) {
    chooseAxes(search);
    measureAlongUp(search, positions);
    chooseUpSign(search);
  } else {
    chooseAxesAround(search, *options.up);
    measureAlongUp(search, positions);
    frame.upConfidence = 1.0f;
  }
  search.range = search.high - search.low;
  chooseFacingSign(search);
  frame.up = search.up;
  frame.facing = search.facing;
  frame.left = search.up.cross(search.facing).normalized();
  frame.origin = moments->centre + search.low * search.up;
  frame.height = search.range;
  frame.symmetryError = mirrorError(queries, targets, moments->centre, frame.left) / search.range;
  chooseUnit(frame);
  return frame;
}

}  // namespace rigforge
