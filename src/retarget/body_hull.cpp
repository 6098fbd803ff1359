#include "rigforge/retarget/body_hull.hpp"

#include <algorithm>
#include <limits>

#include "rigforge/retarget/pose_world.hpp"

namespace rigforge {

namespace {

// The 26 directions of a cube's faces, edges and corners (not normalized: only their order matters).
std::vector<Vec3> supportDirections() {
  std::vector<Vec3> directions;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x != 0 || y != 0 || z != 0)
          directions.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      }
    }
  }
  return directions;
}

// The points of `cloud` extreme along each support direction, without repeats.
std::vector<Vec3> extremes(const std::vector<Vec3>& cloud) {
  static const std::vector<Vec3> directions = supportDirections();
  std::vector<Vec3> kept;
  for (const Vec3& direction : directions) {
    const auto best = std::max_element(cloud.begin(), cloud.end(), [&](const Vec3& a, const Vec3& b) {
      return a.dot(direction) < b.dot(direction);
    });
    if (std::none_of(kept.begin(), kept.end(),
                     [&](const Vec3& p) { return (p - *best).squaredNorm() < 1e-12f; }))
      kept.push_back(*best);
  }
  return kept;
}

Vec3 apply(const Transform& transform, const Vec3& point) {
  return transform.translation + transform.rotation * transform.scale.cwiseProduct(point);
}

}  // namespace

BodyHull makeBodyHull(const Character& character, int skeletonIndex, std::span<const Transform> pose,
                      const Vec3& up) {
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(skeletonIndex)];
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  std::vector<Transform> world(joints);
  computeWorldTransforms(skeleton.parents, pose, world);
  // Per joint, its vertices in joint space.
  std::vector<std::vector<Vec3>> clouds(joints);
  for (const MeshInstance& instance : character.instances) {
    if (instance.skeleton != skeletonIndex || instance.mesh < 0) continue;
    const Mesh& mesh = character.meshes[static_cast<size_t>(instance.mesh)];
    const Skin* skin = instance.skin >= 0 ? &character.skins[static_cast<size_t>(instance.skin)] : nullptr;
    for (const Primitive& primitive : mesh.primitives) {
      const VertexInfluences& influences = primitive.influences;
      for (int v = 0; v < primitive.vertexCount(); ++v) {
        const Vec3& position = primitive.positions[static_cast<size_t>(v)];
        if (skin && !influences.empty()) {
          const size_t first = static_cast<size_t>(v * influences.perVertex);
          const size_t entry = influences.joints[first];
          if (influences.weights[first] <= 0.0f || entry >= skin->joints.size()) continue;
          const int joint = skin->joints[entry];
          const Vec4 local = skin->inverseBindMatrices[entry] * position.homogeneous();
          clouds[static_cast<size_t>(joint)].push_back(local.head<3>());
        } else if (!skin && instance.node >= 0) {
          clouds[static_cast<size_t>(instance.node)].push_back(position);
        }
      }
    }
  }
  BodyHull hull;
  hull.fromSkin = std::any_of(clouds.begin(), clouds.end(), [](const auto& cloud) { return !cloud.empty(); });
  hull.offsets.push_back(0);
  float lowest = std::numeric_limits<float>::max();
  for (size_t j = 0; j < joints; ++j) {
    const std::vector<Vec3> kept = clouds[j].empty() ? std::vector<Vec3>{Vec3::Zero()} : extremes(clouds[j]);
    for (const Vec3& point : kept) {
      hull.points.push_back(point);
      if (hull.fromSkin == !clouds[j].empty()) lowest = std::min(lowest, apply(world[j], point).dot(up));
    }
    hull.offsets.push_back(static_cast<int>(hull.points.size()));
  }
  hull.floor = lowest == std::numeric_limits<float>::max() ? 0.0f : lowest;
  return hull;
}

float lowestHullPoint(const BodyHull& hull, int joint, const Transform& world, const Vec3& up) {
  float lowest = std::numeric_limits<float>::max();
  for (const Vec3& point : hull.pointsOf(joint)) lowest = std::min(lowest, apply(world, point).dot(up));
  return lowest;
}

}  // namespace rigforge
