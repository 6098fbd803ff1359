#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge::testing {

// Counts directed edges: a closed, consistently wound manifold mesh uses every edge exactly once in each
// direction. Returns the number of edges that break this (0 for a watertight, consistently oriented mesh).
inline int countBadEdges(const std::vector<std::uint32_t>& indices) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    for (int c = 0; c < 3; ++c) ++directed[{indices[t + c], indices[t + (c + 1) % 3]}];
  }
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad;
  }
  return bad;
}

// Signed volume enclosed by a triangle mesh (positive when wound counter-clockwise seen from outside).
inline double signedVolume(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices) {
  double volume = 0.0;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Eigen::Vector3d a = positions[indices[t]].cast<double>();
    const Eigen::Vector3d b = positions[indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = positions[indices[t + 2]].cast<double>();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

// Generalized winding number of a point (about 1 inside a closed outward mesh, 0 outside).
inline double windingNumber(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices,
                            const Vec3& point) {
  double total = 0.0;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Eigen::Vector3d a = (positions[indices[t]] - point).cast<double>();
    const Eigen::Vector3d b = (positions[indices[t + 1]] - point).cast<double>();
    const Eigen::Vector3d c = (positions[indices[t + 2]] - point).cast<double>();
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * 3.14159265358979323846);
}

}  // namespace rigforge::testing
