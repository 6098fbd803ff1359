#include "character_shape.hpp"

#include <algorithm>
#include <limits>

namespace rigforge::io_detail {

namespace {

// Triangles whose area is below this fraction of the squared extent of their mesh count as having none.
constexpr float kNoAreaFraction = 1e-10f;

// True when some triangle of `mesh` has an area, relative to the mesh's extent; false also for a mesh
// without triangles.
bool hasArea(const Mesh& mesh) {
  Vec3 low = Vec3::Constant(std::numeric_limits<float>::max());
  Vec3 high = -low;
  for (const Primitive& primitive : mesh.primitives) {
    for (const Vec3& p : primitive.positions) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  const float extent = (high - low).squaredNorm();
  for (const Primitive& primitive : mesh.primitives) {
    for (size_t t = 0; t + 2 < primitive.indices.size(); t += 3) {
      const Vec3& a = primitive.positions[primitive.indices[t]];
      const Vec3 normal = (primitive.positions[primitive.indices[t + 1]] - a)
                              .cross(primitive.positions[primitive.indices[t + 2]] - a);
      if (normal.norm() > kNoAreaFraction * extent) return true;
    }
  }
  return false;
}

// True when some joint of skeleton `s` with a parent is away from it, at rest or in a clip key.
bool hasBoneLength(const Character& character, int s) {
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(s)];
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    if (skeleton.parents[joint] != kNoParent && skeleton.restPose[joint].translation != Vec3::Zero())
      return true;
  }
  for (const AnimationClip& clip : character.clips) {
    if (clip.skeleton != s) continue;
    for (const JointTracks& tracks : clip.tracks) {
      if (skeleton.parents[tracks.joint] == kNoParent) continue;
      const std::vector<Vec3>& values = tracks.translation.values;
      if (std::any_of(values.begin(), values.end(), [](const Vec3& v) { return v != Vec3::Zero(); }))
        return true;
    }
  }
  return false;
}

}  // namespace

Status checkCharacterHasShape(const Character& character, const std::string& path) {
  if (!character.meshes.empty()) {
    if (std::any_of(character.meshes.begin(), character.meshes.end(), hasArea)) return {};
    return makeError(
        ErrorCode::kInvalidData,
        "expected triangles with some area, found only degenerate ones (a point or a line) in every "
        "mesh",
        path, "meshes[0] '" + character.meshes.front().name + "'");
  }
  for (int s = 0; s < static_cast<int>(character.skeletons.size()); ++s) {
    const Skeleton& skeleton = character.skeletons[static_cast<size_t>(s)];
    if (skeleton.jointCount() < 2 || hasBoneLength(character, s)) continue;
    return makeError(ErrorCode::kInvalidData,
                     "expected bones of some length, found all " + std::to_string(skeleton.jointCount()) +
                         " joints at the root's position (every bone of zero length)",
                     path, "skeleton '" + skeleton.name + "'");
  }
  return {};
}

}  // namespace rigforge::io_detail
