#include "rigforge/armature/joint_usage.hpp"

namespace rigforge {

namespace {

constexpr float kChangeTolerance = 1e-5f;

bool differ(const Vec3& a, const Vec3& b) { return (a - b).cwiseAbs().maxCoeff() > kChangeTolerance; }
bool differ(const Quat& a, const Quat& b) {
  // q and -q are the same rotation.
  return std::min((a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff(),
                  (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff()) > kChangeTolerance;
}

template <typename Value>
bool changes(const Track<Value>& track) {
  for (int k = 1; k < track.keyCount(); ++k) {
    if (differ(track.keyValue(k), track.keyValue(0))) return true;
  }
  return false;
}

void markSkinned(const Character& character, int skeletonIndex, JointUsage& usage) {
  const int jointCount = static_cast<int>(usage.skinned.size());
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0 || instance.skin >= static_cast<int>(character.skins.size())) continue;
    if (instance.mesh < 0 || instance.mesh >= static_cast<int>(character.meshes.size())) continue;
    const Skin& skin = character.skins[static_cast<size_t>(instance.skin)];
    if (skin.skeleton != skeletonIndex) continue;
    for (const Primitive& primitive : character.meshes[static_cast<size_t>(instance.mesh)].primitives) {
      const VertexInfluences& influences = primitive.influences;
      for (size_t i = 0; i < influences.weights.size() && i < influences.joints.size(); ++i) {
        if (influences.weights[i] <= 0.0f || influences.joints[i] >= skin.joints.size()) continue;
        const int joint = skin.joints[influences.joints[i]];
        if (joint < 0 || joint >= jointCount) continue;
        usage.skinned[static_cast<size_t>(joint)] = true;
        usage.hasSkin = true;
      }
    }
  }
}

void markAnimated(const Character& character, int skeletonIndex, JointUsage& usage) {
  const int jointCount = static_cast<int>(usage.animated.size());
  for (const AnimationClip& clip : character.clips) {
    if (clip.skeleton != skeletonIndex) continue;
    for (const JointTracks& tracks : clip.tracks) {
      if (tracks.joint < 0 || tracks.joint >= jointCount) continue;
      if (changes(tracks.translation) || changes(tracks.rotation) || changes(tracks.scale)) {
        usage.animated[static_cast<size_t>(tracks.joint)] = true;
        usage.hasAnimation = true;
      }
    }
  }
}

}  // namespace

bool JointUsage::unused(int joint) const {
  if (!hasSkin) return false;
  if (joint < 0 || joint >= static_cast<int>(skinned.size())) return false;
  const size_t j = static_cast<size_t>(joint);
  return !skinned[j] && !animated[j];
}

JointUsage computeJointUsage(const Character& character, int skeletonIndex) {
  JointUsage usage;
  if (skeletonIndex < 0 || skeletonIndex >= static_cast<int>(character.skeletons.size())) return usage;
  const size_t count =
      static_cast<size_t>(character.skeletons[static_cast<size_t>(skeletonIndex)].jointCount());
  usage.skinned.assign(count, false);
  usage.animated.assign(count, false);
  markSkinned(character, skeletonIndex, usage);
  markAnimated(character, skeletonIndex, usage);
  return usage;
}

}  // namespace rigforge
