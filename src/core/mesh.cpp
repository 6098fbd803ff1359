#include "rigforge/core/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace rigforge {

int Mesh::vertexCount() const {
  int count = 0;
  for (const Primitive& primitive : primitives) count += primitive.vertexCount();
  return count;
}

int Mesh::triangleCount() const {
  int count = 0;
  for (const Primitive& primitive : primitives) count += primitive.triangleCount();
  return count;
}

float normalizeInfluences(std::uint16_t* joints, float* weights, int count) {
  std::array<int, kMaxInfluences> order{};
  std::iota(order.begin(), order.begin() + count, 0);
  // Stable so equal weights keep their file order and a second normalization changes nothing.
  std::stable_sort(order.begin(), order.begin() + count,
                   [&](int a, int b) { return weights[a] > weights[b]; });
  std::array<std::uint16_t, kMaxInfluences> sortedJoints{};
  std::array<float, kMaxInfluences> sortedWeights{};
  float sum = 0.0f;
  for (int i = 0; i < count; ++i) {
    sortedJoints[i] = joints[order[i]];
    sortedWeights[i] = std::max(weights[order[i]], 0.0f);
    sum += sortedWeights[i];
  }
  for (int i = 0; i < count; ++i) {
    const bool unused = sortedWeights[i] == 0.0f;
    joints[i] = unused ? 0 : sortedJoints[i];
    weights[i] = sum > 0.0f ? sortedWeights[i] / sum : (i == 0 ? 1.0f : 0.0f);
  }
  if (sum == 0.0f && count > 0) joints[0] = sortedJoints[0];
  return sum;
}

std::vector<Vec3> computeVertexNormals(std::span<const Vec3> positions,
                                       std::span<const std::uint32_t> indices) {
  std::vector<Vec3> normals(positions.size(), Vec3::Zero());
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    if (i0 >= positions.size() || i1 >= positions.size() || i2 >= positions.size()) continue;
    const Vec3 face = (positions[i1] - positions[i0]).cross(positions[i2] - positions[i0]);
    normals[i0] += face;
    normals[i1] += face;
    normals[i2] += face;
  }
  for (Vec3& n : normals) {
    const float length = n.norm();
    n = length > 0.0f && std::isfinite(length) ? Vec3(n / length) : Vec3(Vec3::UnitY());
  }
  return normals;
}

}  // namespace rigforge
