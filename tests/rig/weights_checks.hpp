#pragma once

// Checks shared by the skin-weights tests.

#include <gtest/gtest.h>

#include <cmath>

#include "rigforge/core/mesh.hpp"

namespace rigforge::testing {

// Weight of skeleton joint `joint` at vertex `v` (0 when it is not among the vertex's influences).
inline float weightOf(const VertexInfluences& influences, int v, int joint) {
  for (int k = 0; k < influences.perVertex; ++k) {
    if (influences.joints[v * influences.perVertex + k] == joint) {
      return influences.weights[v * influences.perVertex + k];
    }
  }
  return 0.0f;
}

// Every vertex has finite weights, sorted, summing to one, with at least one influence.
inline void expectValidInfluences(const VertexInfluences& influences, int vertexCount) {
  ASSERT_EQ(influences.vertexCount(), vertexCount);
  for (int v = 0; v < vertexCount; ++v) {
    float sum = 0.0f;
    for (int k = 0; k < influences.perVertex; ++k) {
      const float w = influences.weights[v * influences.perVertex + k];
      ASSERT_TRUE(std::isfinite(w));
      ASSERT_GE(w, 0.0f);
      if (k > 0) {
        ASSERT_LE(w, influences.weights[v * influences.perVertex + k - 1]);
      }
      sum += w;
    }
    ASSERT_NEAR(sum, 1.0f, 1e-5f) << "vertex " << v;
    ASSERT_GT(influences.weights[v * influences.perVertex], 0.0f);
  }
}

}  // namespace rigforge::testing
