// Skins of bare skeletons: written by gltf_writer so that a skeleton without a mesh imports as an armature,
// recognised by gltf_reader so that reading such a file back gives the skeleton alone again.
#include "gltf_skeleton_skin.hpp"

#include <algorithm>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::gltf {

namespace {

// Largest difference between a read inverse bind matrix and the rest pose's, relative to the matrix's size,
// that still counts as the rest pose (float noise from other writers).
constexpr float kBindTolerance = 1e-4f;

// One skin per root of skeleton `index`, over the root's subtree in skeleton order, bound at the rest pose.
void appendRestSkins(const Skeleton& skeleton, int index, std::vector<Skin>& skins) {
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  std::vector<int> rootOf(static_cast<size_t>(skeleton.jointCount()), kNoParent);
  int roots = 0;
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    const int parent = skeleton.parents[static_cast<size_t>(joint)];
    rootOf[static_cast<size_t>(joint)] = parent == kNoParent ? joint : rootOf[static_cast<size_t>(parent)];
    roots += parent == kNoParent ? 1 : 0;
  }
  for (int root = 0; root < skeleton.jointCount(); ++root) {
    if (rootOf[static_cast<size_t>(root)] != root) continue;
    Skin skin;
    skin.name =
        roots == 1 && !skeleton.name.empty() ? skeleton.name : skeleton.jointNames[static_cast<size_t>(root)];
    skin.skeleton = index;
    for (int joint = root; joint < skeleton.jointCount(); ++joint) {
      if (rootOf[static_cast<size_t>(joint)] != root) continue;
      skin.joints.push_back(joint);
      skin.inverseBindMatrices.push_back(model[static_cast<size_t>(joint)].inverse());
    }
    skins.push_back(std::move(skin));
  }
}

bool sameBinding(const Skin& read, const Skin& rest) {
  if (read.skeleton != rest.skeleton || read.joints != rest.joints) return false;
  for (size_t k = 0; k < rest.joints.size(); ++k) {
    const Mat4& expected = rest.inverseBindMatrices[k];
    const float size = std::max(1.0f, expected.cwiseAbs().maxCoeff());
    if ((read.inverseBindMatrices[k] - expected).cwiseAbs().maxCoeff() > kBindTolerance * size) return false;
  }
  return true;
}

}  // namespace

std::vector<Skin> bareSkeletonSkins(const Character& character) {
  std::vector<Skin> skins;
  for (int s = 0; s < static_cast<int>(character.skeletons.size()); ++s) {
    const auto usesSkeleton = [s](const auto& each) { return each.skeleton == s; };
    if (std::any_of(character.skins.begin(), character.skins.end(), usesSkeleton) ||
        std::any_of(character.instances.begin(), character.instances.end(), usesSkeleton)) {
      continue;
    }
    appendRestSkins(character.skeletons[static_cast<size_t>(s)], s, skins);
  }
  return skins;
}

bool hasOnlyBareSkeletonSkins(const Character& character) {
  if (character.skins.empty() || !character.instances.empty()) return false;
  std::vector<Skin> rest;
  for (int s = 0; s < static_cast<int>(character.skeletons.size()); ++s) {
    appendRestSkins(character.skeletons[static_cast<size_t>(s)], s, rest);
  }
  return std::equal(character.skins.begin(), character.skins.end(), rest.begin(), rest.end(), sameBinding);
}

}  // namespace rigforge::gltf
