#include "rigforge/kinematics/stick_figure.hpp"

#include <algorithm>
#include <array>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

namespace {

// Appends one octahedral bone from `from` to `to` with flat-shaded faces, all vertices bound to `skinJoint`.
void appendBone(Primitive& primitive, const Vec3& from, const Vec3& to, float radius, float bulgeAt,
                std::uint16_t skinJoint) {
  const Vec3 axis = (to - from).normalized();
  const Vec3 helper = std::abs(axis.y()) < 0.9f ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 side = axis.cross(helper).normalized();
  const Vec3 up = side.cross(axis);
  const Vec3 bulge = from + (to - from) * bulgeAt;
  const std::array<Vec3, 4> ring = {bulge + side * radius, bulge + up * radius, bulge - side * radius,
                                    bulge - up * radius};
  const auto addTriangle = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 normal = (b - a).cross(c - a).normalized();
    for (const Vec3& corner : {a, b, c}) {
      primitive.indices.push_back(static_cast<std::uint32_t>(primitive.positions.size()));
      primitive.positions.push_back(corner);
      primitive.normals.push_back(normal);
      for (int slot = 0; slot < 4; ++slot) {
        primitive.influences.joints.push_back(slot == 0 ? skinJoint : 0);
        primitive.influences.weights.push_back(slot == 0 ? 1.0f : 0.0f);
      }
    }
  };
  for (int i = 0; i < 4; ++i) {
    const Vec3& a = ring[i];
    const Vec3& b = ring[(i + 1) % 4];
    addTriangle(from, b, a);
    addTriangle(to, a, b);
  }
}

}  // namespace

Status addStickFigure(Character& character, int skeletonIndex, const StickFigureOptions& options) {
  if (skeletonIndex < 0 || skeletonIndex >= static_cast<int>(character.skeletons.size()) ||
      character.skeletons[skeletonIndex].empty()) {
    return makeError(ErrorCode::kUsage, "stick figure: expected a skeleton with joints");
  }
  const Skeleton& skeleton = character.skeletons[skeletonIndex];
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));

  Skin skin;
  skin.name = skeleton.name + "_sticks";
  skin.skeleton = skeletonIndex;
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    skin.joints.push_back(joint);
    skin.inverseBindMatrices.push_back(model[joint].inverse());
  }

  Primitive primitive;
  primitive.influences.perVertex = 4;
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    const int parent = skeleton.parents[joint];
    if (parent == kNoParent) continue;
    const Vec3 from = model[parent].topRightCorner<3, 1>();
    const Vec3 to = model[joint].topRightCorner<3, 1>();
    const float length = (to - from).norm();
    if (length < 1e-5f) continue;
    const float radius = std::clamp(length * options.thicknessRatio, options.minRadius, options.maxRadius);
    appendBone(primitive, from, to, radius, options.bulgeAt, static_cast<std::uint16_t>(parent));
  }
  if (primitive.positions.empty()) {
    return makeError(ErrorCode::kInvalidData, "stick figure: expected at least one bone of non-zero length");
  }

  Material material;
  material.name = "sticks";
  material.baseColorFactor = options.color;
  material.metallicFactor = 0.0f;
  material.roughnessFactor = 0.6f;
  primitive.material = static_cast<int>(character.materials.size());
  character.materials.push_back(material);

  Mesh mesh;
  mesh.name = skin.name;
  mesh.primitives.push_back(std::move(primitive));
  character.instances.push_back(MeshInstance{static_cast<int>(character.meshes.size()), skeletonIndex, -1,
                                             static_cast<int>(character.skins.size())});
  character.meshes.push_back(std::move(mesh));
  character.skins.push_back(std::move(skin));
  return {};
}

}  // namespace rigforge
