#include "rigforge/eval/rig_metrics_inside.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rigforge {

namespace {

using InsideVec = Eigen::Vector3d;

// `count` directions spread over the sphere (a Fibonacci spiral, turned off the main axes so that rays do
// not run along the grid-aligned edges and faces common in generated meshes).
std::vector<InsideVec> insideRayDirections(int count) {
  std::vector<InsideVec> directions;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const Eigen::AngleAxisd tilt(0.3711, InsideVec(0.5377, 0.3119, 0.7833).normalized());
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i + 0.1234;
    directions.push_back(tilt * InsideVec(r * std::cos(phi), r * std::sin(phi), z));
  }
  return directions;
}

// Möller–Trumbore: does the ray origin + t·direction, t > 0, cross triangle (a, b, c)?
bool insideRayHitsTriangle(const InsideVec& origin, const InsideVec& direction, const InsideVec& a,
                           const InsideVec& b, const InsideVec& c) {
  const InsideVec e1 = b - a;
  const InsideVec e2 = c - a;
  const InsideVec p = direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-15) return false;
  const double inv = 1.0 / det;
  const InsideVec s = origin - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const InsideVec q = s.cross(e1);
  const double v = direction.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) * inv > 0.0;
}

}  // namespace

double insideVoteFraction(const Vec3& point, std::span<const Vec3> positions,
                          std::span<const std::uint32_t> indices, const InsideTestOptions& options) {
  const int count = std::clamp(options.directions, 1, 32);
  const std::vector<InsideVec> directions = insideRayDirections(count);
  std::array<int, 32> crossings{};
  const InsideVec origin = point.cast<double>();
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    if (indices[t] >= positions.size() || indices[t + 1] >= positions.size() ||
        indices[t + 2] >= positions.size())
      continue;
    const InsideVec a = positions[indices[t]].cast<double>();
    const InsideVec b = positions[indices[t + 1]].cast<double>();
    const InsideVec c = positions[indices[t + 2]].cast<double>();
    for (int d = 0; d < count; ++d) {
      if (insideRayHitsTriangle(origin, directions[static_cast<size_t>(d)], a, b, c)) ++crossings[d];
    }
  }
  int odd = 0;
  for (int d = 0; d < count; ++d) odd += crossings[d] % 2;
  return static_cast<double>(odd) / count;
}

JointsInside jointsInsideMesh(std::span<const std::string> names, std::span<const Vec3> joints,
                              std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              const InsideTestOptions& options) {
  JointsInside result;
  for (size_t j = 0; j < joints.size(); ++j) {
    const double vote = insideVoteFraction(joints[j], positions, indices, options);
    result.votes.push_back(vote);
    if (vote > 0.5) {
      ++result.inside;
    } else {
      ++result.outside;
      result.outsideNames.push_back(j < names.size() ? names[j] : std::to_string(j));
    }
  }
  return result;
}

}  // namespace rigforge
