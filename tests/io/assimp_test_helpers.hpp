#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/io/assimp_import.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/test_paths.hpp"

namespace rigforge::testing {

// Loads a file of Debian's assimp-testmodels with loadWithAssimp; fails the test on an error.
inline Character loadModel(const std::string& relative, const ImportOptions& options = {}) {
  Result<Character> result = loadWithAssimp(modelPath(relative), options);
  EXPECT_TRUE(result.ok()) << (result.ok() ? std::string() : result.error().toString());
  return result.ok() ? std::move(result).value() : Character{};
}

// Model-space rest positions of one primitive of a mesh instance, placed by the instance's node (rigid).
inline std::vector<Vec3> placedPositions(const Character& character, const MeshInstance& instance,
                                         const Primitive& primitive) {
  const Skeleton& skeleton = character.skeletons[instance.skeleton];
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  const Mat4 placement = instance.node >= 0 ? model[instance.node] : Mat4::Identity();
  std::vector<Vec3> out;
  for (const Vec3& p : primitive.positions) out.push_back((placement * p.homogeneous()).head<3>());
  return out;
}

// Model-space rest positions of one primitive of a skinned instance by linear blend skinning with the skin
// matrices model(joint)·IBM (the glTF rule: the skinned node's own transform is not applied).
inline std::vector<Vec3> skinnedPositions(const Character& character, const MeshInstance& instance,
                                          const Primitive& primitive) {
  const Skin& skin = character.skins[instance.skin];
  const Skeleton& skeleton = character.skeletons[skin.skeleton];
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  std::vector<Mat4> skinMatrices;
  for (size_t i = 0; i < skin.joints.size(); ++i)
    skinMatrices.push_back(model[skin.joints[i]] * skin.inverseBindMatrices[i]);
  const VertexInfluences& influences = primitive.influences;
  std::vector<Vec3> out;
  for (int v = 0; v < primitive.vertexCount(); ++v) {
    Vec4 sum = Vec4::Zero();
    for (int k = 0; k < influences.perVertex; ++k) {
      const size_t at = static_cast<size_t>(v) * influences.perVertex + k;
      sum += influences.weights[at] *
             (skinMatrices[influences.joints[at]] * primitive.positions[v].homogeneous());
    }
    out.push_back(sum.head<3>());
  }
  return out;
}

// Model-space rest positions of everything the character shows (skinned instances by their skins).
inline std::vector<Vec3> allRestPositions(const Character& character) {
  std::vector<Vec3> out;
  for (const MeshInstance& instance : character.instances) {
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      const std::vector<Vec3> points = instance.skin >= 0 ? skinnedPositions(character, instance, primitive)
                                                          : placedPositions(character, instance, primitive);
      out.insert(out.end(), points.begin(), points.end());
    }
  }
  return out;
}

// Axis-aligned extent of `points`.
inline Vec3 extentOf(const std::vector<Vec3>& points) {
  Vec3 low = Vec3::Constant(std::numeric_limits<float>::max());
  Vec3 high = -low;
  for (const Vec3& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return points.empty() ? Vec3::Zero() : Vec3(high - low);
}

// Largest distance between corresponding points.
inline float maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  float worst = 0.0f;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return a.size() == b.size() ? worst : std::numeric_limits<float>::infinity();
}

// True when some warning of the character contains `text`.
inline bool hasWarning(const Character& character, const std::string& text) {
  return std::any_of(character.source.warnings.begin(), character.source.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// Number of distinct skeleton joints the character's skins bind.
inline int boundJointCount(const Character& character) {
  std::vector<int> joints;
  for (const Skin& skin : character.skins)
    joints.insert(joints.end(), skin.joints.begin(), skin.joints.end());
  std::sort(joints.begin(), joints.end());
  return static_cast<int>(std::unique(joints.begin(), joints.end()) - joints.begin());
}

}  // namespace rigforge::testing
