#pragma once

#include <span>

#include "rigforge/core/character.hpp"

namespace rigforge {

// Linear blend skinning on the CPU: deforms positions and normals of one primitive by its joint influences.
// Like the FK job it works on caller-owned spans and never allocates. `skinMatrices` are the per-skin-joint
// products model(joint) · inverseBind(joint) (see computeSkinMatrices).
struct SkinningJob {
  int influencesPerVertex = 4;             // 1 to 8
  std::span<const std::uint16_t> joints;   // #V × influencesPerVertex indices into skinMatrices
  std::span<const float> weights;          // #V × influencesPerVertex weights summing to one per vertex
  std::span<const Mat4> skinMatrices;      // per skin joint: bind space → model space
  std::span<const Vec3> inPositions;       // #V bind-space positions, metres
  std::span<const Vec3> inNormals;         // #V bind-space unit normals, or empty
  std::span<Vec3> outPositions;            // #V model-space positions
  std::span<Vec3> outNormals;              // #V model-space unit normals (empty when inNormals is empty)

  Status validate() const;
  // Skins vertices [begin, end) (so callers can split a large mesh over threads). Assumes validate() passed.
  void run(int begin, int end) const;
  void run() const { run(0, static_cast<int>(inPositions.size())); }
};

// Per skin joint: modelMatrices[skin.joints[i]] · skin.inverseBindMatrices[i].
void computeSkinMatrices(const Skin& skin, std::span<const Mat4> modelMatrices, std::span<Mat4> out);

// Skins a whole primitive over `threadCount` threads (0 = hardware concurrency) for large meshes.
void runSkinningParallel(const SkinningJob& job, int threadCount);

}  // namespace rigforge
