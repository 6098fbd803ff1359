#pragma once

#include <array>
#include <cmath>
#include <string>

#include "rigforge/core/character.hpp"

namespace rigforge::testing {

// A left/right symmetric humanoid in a T-pose standing on y = 0 and facing +Z: 16 joints, one box per bone
// rigidly skinned to the bone's parent joint, and a one-second clip "wave" at 30 fps that raises the left arm
// by 80° about +Z. For render tests that need exact symmetry and known joint places.
inline Character syntheticFigure() {
  Character character;
  character.name = "figure";
  character.source.file = "synthetic-figure";
  Skeleton& skeleton = character.skeletons.emplace_back();
  skeleton.name = "figure";
  const auto add = [&](const char* name, int parent, const Vec3& offset) {
    Transform rest;
    rest.translation = offset;
    return skeleton.addJoint(name, parent, rest);
  };
  const int hips = add("hips", kNoParent, Vec3(0.0f, 1.0f, 0.0f));
  const int spine = add("spine", hips, Vec3(0.0f, 0.3f, 0.0f));
  const int neck = add("neck", spine, Vec3(0.0f, 0.2f, 0.0f));
  add("head", neck, Vec3(0.0f, 0.25f, 0.0f));
  for (const float side : {1.0f, -1.0f}) {
    const std::string s = side > 0 ? "l_" : "r_";
    const int shoulder = add((s + "shoulder").c_str(), spine, Vec3(side * 0.2f, 0.15f, 0.0f));
    const int elbow = add((s + "elbow").c_str(), shoulder, Vec3(side * 0.3f, 0.0f, 0.0f));
    add((s + "hand").c_str(), elbow, Vec3(side * 0.25f, 0.0f, 0.0f));
    const int hip = add((s + "hip").c_str(), hips, Vec3(side * 0.12f, -0.05f, 0.0f));
    const int knee = add((s + "knee").c_str(), hip, Vec3(0.0f, -0.45f, 0.0f));
    add((s + "foot").c_str(), knee, Vec3(0.0f, -0.45f, 0.04f));
  }

  // Model-space rest positions for the boxes and the inverse bind matrices.
  std::vector<Vec3> world(skeleton.jointCount());
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.parents[j];
    world[j] = skeleton.restPose[j].translation + (parent == kNoParent ? Vec3::Zero() : world[parent]);
  }
  Skin& skin = character.skins.emplace_back();
  skin.name = "figure";
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    skin.joints.push_back(j);
    Mat4 inverseBind = Mat4::Identity();
    inverseBind.topRightCorner<3, 1>() = -world[j];
    skin.inverseBindMatrices.push_back(inverseBind);
  }
  Mesh& mesh = character.meshes.emplace_back();
  mesh.name = "body";
  Primitive& primitive = mesh.primitives.emplace_back();
  primitive.influences.perVertex = 4;
  primitive.material = 0;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.parents[j];
    if (parent == kNoParent) continue;
    const Vec3 lo = world[parent].cwiseMin(world[j]) - Vec3::Constant(0.05f);
    const Vec3 hi = world[parent].cwiseMax(world[j]) + Vec3::Constant(0.05f);
    // Four vertices per face with the face's normal, so the shading is flat and exactly symmetric.
    const std::array<std::array<int, 4>, 6> faces = {
        {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
    const std::array<Vec3, 6> normals = {-Vec3::UnitZ(), Vec3::UnitZ(),  -Vec3::UnitY(),
                                         Vec3::UnitY(),  -Vec3::UnitX(), Vec3::UnitX()};
    for (int f = 0; f < 6; ++f) {
      const std::uint32_t base = static_cast<std::uint32_t>(primitive.positions.size());
      for (int corner : faces[f]) {
        primitive.positions.emplace_back(corner & 1 ? hi.x() : lo.x(), corner & 2 ? hi.y() : lo.y(),
                                         corner & 4 ? hi.z() : lo.z());
        primitive.normals.push_back(normals[f]);
        for (int slot = 0; slot < 4; ++slot) {
          primitive.influences.joints.push_back(slot == 0 ? static_cast<std::uint16_t>(parent) : 0);
          primitive.influences.weights.push_back(slot == 0 ? 1.0f : 0.0f);
        }
      }
      for (std::uint32_t index : {0u, 1u, 2u, 0u, 2u, 3u}) primitive.indices.push_back(base + index);
    }
  }
  MeshInstance& instance = character.instances.emplace_back();
  instance.mesh = 0;
  instance.skin = 0;
  Material& material = character.materials.emplace_back();
  material.name = "skin";
  material.baseColorFactor = Vec4(0.5f, 0.5f, 0.55f, 1.0f);

  AnimationClip& clip = character.clips.emplace_back();
  clip.name = "wave";
  JointTracks& tracks = clip.tracksFor(skeleton.findJoint("l_shoulder"));
  for (int key = 0; key <= 30; ++key) {
    const float angle = 80.0f * 3.14159265f / 180.0f * static_cast<float>(key) / 30.0f;
    tracks.rotation.times.push_back(static_cast<float>(key) / 30.0f);
    tracks.rotation.values.push_back(Quat(Eigen::AngleAxisf(angle, Vec3::UnitZ())));
  }
  return character;
}

}  // namespace rigforge::testing
