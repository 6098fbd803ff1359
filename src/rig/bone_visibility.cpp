#include "rigforge/rig/bone_visibility.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace rigforge {

namespace {

constexpr int kLeafSize = 4;
constexpr int kMaxDepth = 60;
constexpr int kStackSize = 2 * kMaxDepth + 4;

// Slab test of the segment origin + t·direction, t in [tMin, tMax], against a box.
bool segmentHitsBox(const Vec3& origin, const Vec3& inverseDirection, float tMin, float tMax,
                    const Vec3& lower, const Vec3& upper) {
  for (int axis = 0; axis < 3; ++axis) {
    float t0 = (lower[axis] - origin[axis]) * inverseDirection[axis];
    float t1 = (upper[axis] - origin[axis]) * inverseDirection[axis];
    if (t0 > t1) std::swap(t0, t1);
    // A NaN (0 · inf on a slab boundary) leaves the bounds alone: both comparisons are false.
    if (t0 > tMin) tMin = t0;
    if (t1 < tMax) tMax = t1;
    if (tMin > tMax) return false;
  }
  return true;
}

}  // namespace

TriangleBvh::TriangleBvh(std::span<const Vec3> positions, std::span<const std::uint32_t> indices) {
  const std::size_t count = indices.size() / 3;
  std::vector<Triangle> triangles;
  std::vector<Vec3> centroids;
  triangles.reserve(count);
  centroids.reserve(count);
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t i0 = indices[3 * t], i1 = indices[3 * t + 1], i2 = indices[3 * t + 2];
    if (i0 >= positions.size() || i1 >= positions.size() || i2 >= positions.size()) continue;
    const Vec3& a = positions[i0];
    const Vec3& b = positions[i1];
    const Vec3& c = positions[i2];
    triangles.push_back({a, b - a, c - a, {i0, i1, i2}});
    centroids.push_back((a + b + c) / 3.0f);
  }
  if (triangles.empty()) return;
  std::vector<int> order(triangles.size());
  std::iota(order.begin(), order.end(), 0);
  triangles_ = triangles;
  nodes_.reserve(2 * triangles.size() / kLeafSize + 8);
  nodes_.emplace_back();
  build(0, 0, static_cast<int>(order.size()), order, centroids, 0);
  for (std::size_t i = 0; i < order.size(); ++i) triangles_[i] = triangles[order[i]];
}

void TriangleBvh::build(int node, int begin, int end, std::vector<int>& order,
                        const std::vector<Vec3>& centroids, int depth) {
  Vec3 lower = Vec3::Constant(std::numeric_limits<float>::max());
  Vec3 upper = Vec3::Constant(-std::numeric_limits<float>::max());
  Vec3 centroidLower = lower;
  Vec3 centroidUpper = upper;
  for (int i = begin; i < end; ++i) {
    const Triangle& triangle = triangles_[order[i]];
    const Vec3 b = triangle.a + triangle.edge1;
    const Vec3 c = triangle.a + triangle.edge2;
    lower = lower.cwiseMin(triangle.a).cwiseMin(b).cwiseMin(c);
    upper = upper.cwiseMax(triangle.a).cwiseMax(b).cwiseMax(c);
    centroidLower = centroidLower.cwiseMin(centroids[order[i]]);
    centroidUpper = centroidUpper.cwiseMax(centroids[order[i]]);
  }
  nodes_[node].lower = lower;
  nodes_[node].upper = upper;
  int axis = 0;
  const Vec3 extent = centroidUpper - centroidLower;
  extent.maxCoeff(&axis);
  if (end - begin <= kLeafSize || depth >= kMaxDepth || !(extent[axis] > 0.0f)) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end, [&](int a, int b) {
    return centroids[a][axis] < centroids[b][axis] || (centroids[a][axis] == centroids[b][axis] && a < b);
  });
  const int left = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build(left, begin, middle, order, centroids, depth + 1);
  build(left + 1, middle, end, order, centroids, depth + 1);
}

bool TriangleBvh::segmentBlocked(const Vec3& from, const Vec3& to, std::uint32_t ignoreVertex,
                                 float tMin) const {
  if (nodes_.empty()) return false;
  const Vec3 direction = to - from;
  const Vec3 inverseDirection(1.0f / direction.x(), 1.0f / direction.y(), 1.0f / direction.z());
  const float tMax = 1.0f - tMin;
  if (!(tMin < tMax)) return false;
  int stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!segmentHitsBox(from, inverseDirection, tMin, tMax, node.lower, node.upper)) continue;
    if (node.count == 0) {
      stack[top++] = node.first;
      stack[top++] = node.first + 1;
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      const Triangle& triangle = triangles_[i];
      if (triangle.vertex[0] == ignoreVertex || triangle.vertex[1] == ignoreVertex ||
          triangle.vertex[2] == ignoreVertex) {
        continue;
      }
      // Möller–Trumbore with an unnormalized direction: t is the segment parameter.
      const Vec3 p = direction.cross(triangle.edge2);
      const float determinant = triangle.edge1.dot(p);
      const float scale = triangle.edge1.norm() * triangle.edge2.norm() * direction.norm();
      if (!(std::abs(determinant) > 1e-7f * scale)) continue;
      const float inverse = 1.0f / determinant;
      const Vec3 s = from - triangle.a;
      const float u = s.dot(p) * inverse;
      if (u < 0.0f || u > 1.0f) continue;
      const Vec3 q = s.cross(triangle.edge1);
      const float v = direction.dot(q) * inverse;
      if (v < 0.0f || u + v > 1.0f) continue;
      const float t = triangle.edge2.dot(q) * inverse;
      if (t >= tMin && t <= tMax) return true;
    }
  }
  return false;
}

}  // namespace rigforge
