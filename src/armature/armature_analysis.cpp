#include "rigforge/armature/armature_analysis.hpp"

#include "limb_labels.hpp"
#include "name_tokens.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

namespace {

// +1 for a name that says left, -1 for right, 0 otherwise.
int nameSide(const std::string& name) {
  const std::vector<std::string> tokens = armature_detail::nameTokens(name);
  for (const std::string& token : tokens) {
    if (token == "left" || token == "l") return 1;
    if (token == "right" || token == "r") return -1;
  }
  return 0;
}

}  // namespace

Result<ArmatureAnalysis> analyzeSkeleton(const Skeleton& skeleton, const JointUsage& usage,
                                         const ArmatureOptions& options) {
  if (skeleton.empty())
    return makeError(ErrorCode::kInvalidData, "expected a skeleton with joints, found none");
  if (Status status = skeleton.validate(); !status) return status.error();
  ArmatureAnalysis analysis;
  analysis.skeletonName = skeleton.name;
  analysis.jointNames = skeleton.jointNames;
  analysis.parents = skeleton.parents;
  analysis.restPositions = computeJointPositions(skeleton, Pose::rest(skeleton));
  analysis.limbs = extractLimbs(skeleton, usage, options.chains);
  std::vector<bool> consider(static_cast<size_t>(skeleton.jointCount()));
  std::vector<int> leftHint(static_cast<size_t>(skeleton.jointCount()));
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const size_t i = static_cast<size_t>(j);
    consider[i] = analysis.limbs.roles[i] == JointRole::kChain;
    leftHint[i] = nameSide(skeleton.jointNames[i]);
  }
  analysis.profile = detectNameProfile(skeleton, consider, options.profileThreshold);
  analysis.frame = detectBodyFrame(skeleton, analysis.restPositions, analysis.limbs, leftHint);
  // Geometry only: the best profile is still reported by name, but nothing downstream may use it.
  if (!options.useNames) analysis.profile.profile = nullptr;
  const bool named = analysis.profile.profile != nullptr;
  labelLimbs(skeleton, analysis.restPositions, analysis.frame, analysis.limbs,
             named ? analysis.profile.canonical : std::vector<std::optional<CanonicalJoint>>{});
  return analysis;
}

Result<ArmatureAnalysis> analyzeArmature(const Character& character, int skeletonIndex,
                                         const ArmatureOptions& options) {
  if (skeletonIndex < 0 || skeletonIndex >= static_cast<int>(character.skeletons.size())) {
    return makeError(ErrorCode::kUsage,
                     "expected a skeleton index below " + std::to_string(character.skeletons.size()) +
                         ", found " + std::to_string(skeletonIndex),
                     character.source.file);
  }
  Result<ArmatureAnalysis> analysis = analyzeSkeleton(character.skeletons[static_cast<size_t>(skeletonIndex)],
                                                      computeJointUsage(character, skeletonIndex), options);
  if (!analysis) {
    Error error = analysis.error();
    if (error.file.empty()) error.file = character.source.file;
    return error;
  }
  analysis->skeleton = skeletonIndex;
  return analysis;
}

std::vector<std::optional<CanonicalJoint>> canonicalJointNames(const ArmatureAnalysis& analysis) {
  std::vector<std::optional<CanonicalJoint>> names(analysis.jointNames.size());
  for (size_t j = 0; j < names.size(); ++j) {
    if (j < analysis.profile.canonical.size()) names[j] = analysis.profile.canonical[j];
    if (!names[j]) names[j] = guessCanonicalJoint(analysis.jointNames[j]);
  }
  return names;
}

int mainSkeletonIndex(const Character& character) {
  int best = -1;
  int bestUses = -1;
  for (int s = 0; s < static_cast<int>(character.skeletons.size()); ++s) {
    int uses = 0;
    for (const AnimationClip& clip : character.clips) uses += clip.skeleton == s ? 1 : 0;
    for (const Skin& skin : character.skins) uses += skin.skeleton == s ? 1 : 0;
    const int joints = character.skeletons[static_cast<size_t>(s)].jointCount();
    if (uses > bestUses ||
        (uses == bestUses && joints > character.skeletons[static_cast<size_t>(best)].jointCount())) {
      best = s;
      bestUses = uses;
    }
  }
  return best;
}

}  // namespace rigforge
