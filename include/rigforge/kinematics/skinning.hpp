#pragma once

#include <span>

#include "rigforge/core/character.hpp"

namespace rigforge {

// Linear blend skinning on the CPU: deforms positions and normals of one primitive by its joint influences.
// Like the FK job it works on caller-owned spans and never allocates. `skinMatrices` are the per-skin-joint
// products model(joint) · inverseBind(joint) (see computeSkinMatrices). Each vertex blends the affine parts
// of its joints' matrices by weight, B = Σ wᵢ·Mᵢ; positions are B·p. Normals use the inverse transpose of
// B's 3×3 part (computed as its cofactor matrix, signed by the determinant) and are then renormalized, so
// they stay perpendicular to the surface under non-uniform scale too. Tangents (optional) use B's 3×3 part
// and are renormalized, keeping their w sign. A degenerate blend (zero-length result) keeps the input
// direction, so no NaN is ever written.
struct SkinningJob {
  int influencesPerVertex = 4;            // 1 to 8
  std::span<const std::uint16_t> joints;  // #V × influencesPerVertex indices into skinMatrices
  std::span<const float> weights;         // #V × influencesPerVertex weights summing to one per vertex
  std::span<const Mat4> skinMatrices;     // per skin joint: bind space → model space
  std::span<const Vec3> inPositions;      // #V bind-space positions, metres
  std::span<const Vec3> inNormals = {};   // #V bind-space unit normals, or empty
  std::span<Vec3> outPositions;           // #V model-space positions
  std::span<Vec3> outNormals = {};        // #V model-space unit normals (empty when inNormals is empty)
  std::span<const Vec4> inTangents = {};  // #V bind-space unit tangents (xyz), bitangent sign (w), or empty
  std::span<Vec4> outTangents = {};       // #V model-space tangents (empty when inTangents is empty)

  Status validate() const;
  // Skins vertices [begin, end) (so callers can split a large mesh over threads). Assumes validate() passed.
  void run(int begin, int end) const;
  void run() const { run(0, static_cast<int>(inPositions.size())); }
};

// Per skin joint: modelMatrices[skin.joints[i]] · skin.inverseBindMatrices[i].
void computeSkinMatrices(const Skin& skin, std::span<const Mat4> modelMatrices, std::span<Mat4> out);

// Skins a whole primitive over `threadCount` threads (0 = hardware concurrency) for large meshes. Each thread
// runs the same per-vertex code on its own range, so the result is bitwise equal to `job.run()`.
void runSkinningParallel(const SkinningJob& job, int threadCount);

// Convenience (allocates): writes into `out` the positions, normals and tangents of `primitive` skinned by
// `skinMatrices` (other attributes of `out` are left alone). Fails when the primitive has no influences or
// an influence names a joint outside `skinMatrices`.
Status skinPrimitive(const Primitive& primitive, std::span<const Mat4> skinMatrices, Primitive& out);

}  // namespace rigforge
