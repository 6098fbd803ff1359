#include "rigforge/core/mesh.hpp"

#include <algorithm>
#include <array>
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
  std::stable_sort(order.begin(), order.begin() + count, [&](int a, int b) { return weights[a] > weights[b]; });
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

}  // namespace rigforge
