#include "rigforge/retarget/body_hull.hpp"

#include <algorithm>
#include <limits>

#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"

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

// The indices of the points of `cloud` (in a joint's space) extreme along each support direction of the
// joint's frame and of the model's (`toJoint`: model → joint rotation), without repeats.
std::vector<size_t> extremes(const std::vector<Vec3>& cloud, const Quat& toJoint) {
  static const std::vector<Vec3> axes = supportDirections();
  std::vector<Vec3> directions = axes;
  for (const Vec3& axis : axes) directions.push_back(toJoint * axis);
  std::vector<size_t> kept;
  for (const Vec3& direction : directions) {
    size_t best = 0;
    for (size_t i = 1; i < cloud.size(); ++i) {
      if (cloud[i].dot(direction) > cloud[best].dot(direction)) best = i;
    }
    if (std::find(kept.begin(), kept.end(), best) == kept.end()) kept.push_back(best);
  }
  return kept;
}

Vec3 apply(const Transform& transform, const Vec3& point) {
  return transform.translation + transform.rotation * transform.scale.cwiseProduct(point);
}

Vec3 toLocal(const Transform& transform, const Vec3& point) {
  return (transform.rotation.conjugate() * (point - transform.translation)).cwiseQuotient(transform.scale);
}

Vec3 place(const BodyHull::Point& point, std::span<const Transform> world) {
  Vec3 sum = Vec3::Zero();
  for (size_t i = 0; i < 4; ++i) {
    if (point.weights[i] > 0.0f)
      sum += point.weights[i] * apply(world[static_cast<size_t>(point.joints[i])], point.local[i]);
  }
  return sum;
}

}  // namespace

BodyHull makeBodyHull(const Character& character, int skeletonIndex, std::span<const Transform> pose,
                      const Vec3& up) {
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(skeletonIndex)];
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  std::vector<Transform> world(joints);
  computeWorldTransforms(skeleton.parents, pose, world);
  std::vector<Mat4> model(joints);
  for (size_t j = 0; j < joints; ++j) model[j] = world[j].matrix();
  // Per joint, the vertices it carries most: in its own space (for choosing extremes) and as hull points.
  std::vector<std::vector<Vec3>> clouds(joints);
  std::vector<std::vector<BodyHull::Point>> candidates(joints);
  for (const MeshInstance& instance : character.instances) {
    if (instance.skeleton != skeletonIndex || instance.mesh < 0) continue;
    const Mesh& mesh = character.meshes[static_cast<size_t>(instance.mesh)];
    const Skin* skin = instance.skin >= 0 ? &character.skins[static_cast<size_t>(instance.skin)] : nullptr;
    std::vector<Mat4> skinMatrices;
    if (skin) {
      skinMatrices.resize(skin->joints.size());
      computeSkinMatrices(*skin, model, skinMatrices);
    }
    for (const Primitive& primitive : mesh.primitives) {
      const VertexInfluences& influences = primitive.influences;
      Primitive posed;
      const bool skinned = skin && !influences.empty() && skinPrimitive(primitive, skinMatrices, posed).ok();
      for (int v = 0; v < primitive.vertexCount(); ++v) {
        const Vec3& position = primitive.positions[static_cast<size_t>(v)];
        BodyHull::Point point;
        int strongest = -1;
        Vec3 placed = position;
        if (skinned) {
          const size_t first = static_cast<size_t>(v * influences.perVertex);
          for (size_t i = 0; i < 4 && i < static_cast<size_t>(influences.perVertex); ++i) {
            const size_t entry = influences.joints[first + i];
            if (entry >= skin->joints.size()) break;
            const Vec4 local = skin->inverseBindMatrices[entry] * position.homogeneous();
            point.joints[i] = skin->joints[entry];
            point.weights[i] = influences.weights[first + i];
            point.local[i] = local.head<3>();
          }
          const float total = point.weights[0] + point.weights[1] + point.weights[2] + point.weights[3];
          if (total <= 0.0f) continue;
          for (float& weight : point.weights) weight /= total;
          strongest = point.joints[0];
          placed = posed.positions[static_cast<size_t>(v)];
        } else if (!skin && instance.node >= 0) {
          strongest = instance.node;
          point.joints[0] = instance.node;
          point.local[0] = position;
          placed = apply(world[static_cast<size_t>(instance.node)], position);
        } else {
          continue;
        }
        clouds[static_cast<size_t>(strongest)].push_back(
            toLocal(world[static_cast<size_t>(strongest)], placed));
        candidates[static_cast<size_t>(strongest)].push_back(point);
      }
    }
  }
  BodyHull hull;
  hull.fromSkin = std::any_of(clouds.begin(), clouds.end(), [](const auto& cloud) { return !cloud.empty(); });
  hull.offsets.push_back(0);
  float lowest = std::numeric_limits<float>::max();
  for (size_t j = 0; j < joints; ++j) {
    if (clouds[j].empty()) {
      BodyHull::Point origin;
      origin.joints[0] = static_cast<int>(j);
      hull.points.push_back(origin);
      if (!hull.fromSkin) lowest = std::min(lowest, world[j].translation.dot(up));
    } else {
      for (size_t index : extremes(clouds[j], world[j].rotation.conjugate())) {
        hull.points.push_back(candidates[j][index]);
        lowest = std::min(lowest, place(candidates[j][index], world).dot(up));
      }
    }
    hull.offsets.push_back(static_cast<int>(hull.points.size()));
  }
  hull.floor = lowest == std::numeric_limits<float>::max() ? 0.0f : lowest;
  return hull;
}

void HullHeights::measure(std::span<const Transform> world, const Vec3& up) {
  axes_.resize(world.size());
  for (size_t j = 0; j < world.size(); ++j) {
    const Transform& transform = world[j];
    axes_[j] << transform.scale.cwiseProduct(transform.rotation.conjugate() * up),
        transform.translation.dot(up);
  }
}

float HullHeights::lowest(const BodyHull& hull, int joint) const {
  float lowest = std::numeric_limits<float>::max();
  for (const BodyHull::Point& point : hull.pointsOf(joint)) {
    float height = 0.0f;
    for (size_t i = 0; i < 4; ++i) {
      if (point.weights[i] <= 0.0f) continue;
      const Vec4& axis = axes_[static_cast<size_t>(point.joints[i])];
      height += point.weights[i] * (axis.w() + axis.head<3>().dot(point.local[i]));
    }
    lowest = std::min(lowest, height);
  }
  return lowest;
}

}  // namespace rigforge
