#pragma once

#include <cmath>
#include <random>
#include <string>

#include "rigforge/core/character.hpp"

namespace rigforge::testing {

// A skinned cylinder for glTF writer tests and the load benchmark: `rings` × `segments` vertices around a
// chain of `jointCount` joints along +Y (1.8 m tall), each vertex bound to `influences` (4 or 8) joints
// around its height with weights from a fixed-seed jitter, and one clip "wave" with a LINEAR rotation track
// per joint, a CUBICSPLINE root translation and a STEP scale track.
inline Character syntheticSkinnedCylinder(int rings, int segments, int jointCount, int influences, int keys) {
  Character character;
  character.name = "cylinder";
  Skeleton skeleton;
  skeleton.name = "rig";
  const float height = 1.8f;
  const float step = height / static_cast<float>(jointCount - 1);
  for (int j = 0; j < jointCount; ++j) {
    Transform rest;
    rest.translation = j == 0 ? Vec3::Zero() : Vec3(0, step, 0);
    skeleton.addJoint("joint_" + std::to_string(j), j - 1, rest);
  }
  Skin skin;
  skin.name = "skin";
  for (int j = 0; j < jointCount; ++j) {
    skin.joints.push_back(j);
    Mat4 inverse = Mat4::Identity();
    inverse(1, 3) = -step * static_cast<float>(j);
    skin.inverseBindMatrices.push_back(inverse);
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<float> jitter(0.0f, 0.1f);
  Primitive primitive;
  for (int r = 0; r < rings; ++r) {
    const float y = height * static_cast<float>(r) / static_cast<float>(rings - 1);
    for (int s = 0; s < segments; ++s) {
      const float angle = 2.0f * 3.14159265f * static_cast<float>(s) / static_cast<float>(segments);
      primitive.positions.emplace_back(0.15f * std::cos(angle), y, 0.15f * std::sin(angle));
      primitive.normals.emplace_back(std::cos(angle), 0.0f, std::sin(angle));
      primitive.texcoords0.emplace_back(static_cast<float>(s) / static_cast<float>(segments),
                                        static_cast<float>(r) / static_cast<float>(rings - 1));
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = static_cast<std::uint32_t>(r * segments + s);
      const std::uint32_t b = static_cast<std::uint32_t>(r * segments + (s + 1) % segments);
      const std::uint32_t c = a + static_cast<std::uint32_t>(segments);
      const std::uint32_t d = b + static_cast<std::uint32_t>(segments);
      primitive.indices.insert(primitive.indices.end(), {a, c, b, b, c, d});
    }
  }
  VertexInfluences& bound = primitive.influences;
  bound.perVertex = influences;
  for (const Vec3& position : primitive.positions) {
    const int nearest = std::min(jointCount - 1, static_cast<int>(std::lround(position.y() / step)));
    std::uint16_t joints[8];
    float weights[8];
    for (int k = 0; k < influences; ++k) {
      joints[k] = static_cast<std::uint16_t>(
          std::clamp(nearest + (k % 2 == 0 ? k / 2 : -(k + 1) / 2), 0, jointCount - 1));
      weights[k] = 1.0f / static_cast<float>(k + 1) + jitter(random);
    }
    for (int k = 1; k < influences; ++k) {
      for (int m = 0; m < k; ++m) {
        if (joints[m] == joints[k]) weights[k] = 0.0f;
      }
    }
    normalizeInfluences(joints, weights, influences);
    bound.joints.insert(bound.joints.end(), joints, joints + influences);
    bound.weights.insert(bound.weights.end(), weights, weights + influences);
  }
  Mesh mesh;
  mesh.name = "body";
  mesh.primitives.push_back(std::move(primitive));
  character.meshes.push_back(std::move(mesh));
  character.skins.push_back(std::move(skin));
  character.instances.push_back(MeshInstance{0, 0, 0, 0});

  AnimationClip clip;
  clip.name = "wave";
  for (int j = 0; j < jointCount; ++j) {
    JointTracks& tracks = clip.tracksFor(j);
    for (int k = 0; k < keys; ++k) {
      const float time = static_cast<float>(k) / 30.0f;
      tracks.rotation.times.push_back(time);
      tracks.rotation.values.push_back(
          Quat(Eigen::AngleAxisf(0.2f * std::sin(time * 4.0f + j), Vec3::UnitZ())));
    }
  }
  JointTracks& root = clip.tracksFor(0);
  root.translation.interpolation = Interpolation::kCubicSpline;
  root.scale.interpolation = Interpolation::kStep;
  for (int k = 0; k < keys; ++k) {
    const float time = static_cast<float>(k) / 30.0f;
    root.translation.times.push_back(time);
    root.translation.values.insert(root.translation.values.end(),
                                   {Vec3(0, 0.1f, 0), Vec3(0, 0.05f * std::sin(time), 0), Vec3(0, -0.1f, 0)});
    root.scale.times.push_back(time);
    root.scale.values.push_back(Vec3::Constant(1.0f + 0.01f * static_cast<float>(k % 3)));
  }
  character.clips.push_back(std::move(clip));
  character.skeletons.push_back(std::move(skeleton));

  Material material;
  material.name = "skin";
  material.baseColorFactor = Vec4(0.8f, 0.6f, 0.5f, 1.0f);
  material.extensionsJson = R"({"KHR_materials_clearcoat":{"clearcoatFactor":0.5}})";
  material.extrasJson = R"({"note":"synthetic"})";
  character.materials.push_back(material);
  character.meshes[0].primitives[0].material = 0;
  return character;
}

}  // namespace rigforge::testing
