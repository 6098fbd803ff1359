#include "rigforge/retarget/retarget_side.hpp"

#include <string>

#include "rigforge/armature/joint_usage.hpp"
#include "rigforge/retarget/rest_alignment.hpp"

namespace rigforge {

namespace {

Error onFile(Error error, const Character& character) {
  if (error.file.empty()) error.file = character.source.file;
  return error;
}

// What retargeting needs of a skeleton's limbs, or an error saying what was found instead.
Status checkRetargetable(const Character& character, const Skeleton& skeleton,
                         const ArmatureAnalysis& analysis, const char* role) {
  const LimbSet& limbs = analysis.limbs;
  const int legs = (limbs.find(LimbLabel::kLegL) >= 0 ? 1 : 0) + (limbs.find(LimbLabel::kLegR) >= 0 ? 1 : 0);
  const int arms = (limbs.find(LimbLabel::kArmL) >= 0 ? 1 : 0) + (limbs.find(LimbLabel::kArmR) >= 0 ? 1 : 0);
  const bool spine = limbs.find(LimbLabel::kSpine) >= 0;
  if (legs == 2 && spine) return {};
  std::string found = std::to_string(skeleton.jointCount()) + " joints in " +
                      std::to_string(limbs.limbs.size()) + " chains: " + std::to_string(legs) + " legs, " +
                      std::to_string(arms) + " arms, " + (spine ? "a spine" : "no spine");
  if (!character.meshes.empty() && character.skins.empty())
    found += "; a mesh without a skin: rig it first with `rigforge rig`";
  return makeError(
      ErrorCode::kInvalidData,
      std::string("expected a humanoid ") + role + " skeleton (two legs and a spine), found " + found,
      character.source.file);
}

}  // namespace

Result<RetargetSide> prepareRetargetSide(const Character& character, int skeletonIndex,
                                         const AnimationClip* clip, const ReferencePoseChoice& choice,
                                         const char* role) {
  RetargetSide side;
  side.skeleton = skeletonIndex >= 0 ? skeletonIndex : mainSkeletonIndex(character);
  if (side.skeleton < 0) {
    return makeError(ErrorCode::kInvalidData,
                     std::string("expected a ") + role + " with a skeleton, found " +
                         (character.meshes.empty() ? std::string("none")
                                                   : "a mesh without one: rig it first with `rigforge rig`"),
                     character.source.file);
  }
  if (side.skeleton >= static_cast<int>(character.skeletons.size())) {
    return makeError(ErrorCode::kUsage,
                     "expected a skeleton index below " + std::to_string(character.skeletons.size()) +
                         ", found " + std::to_string(side.skeleton),
                     character.source.file);
  }
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(side.skeleton)];
  if (skeleton.empty())
    return makeError(ErrorCode::kInvalidData,
                     std::string("expected a ") + role + " skeleton with joints, found none",
                     character.source.file);
  const JointUsage usage = computeJointUsage(character, side.skeleton);
  Result<ReferencePose> reference = chooseReferencePose(skeleton, clip, choice, usage);
  if (!reference) {
    // A skeleton that is no humanoid in any pose says so rather than that none of its poses stands.
    Result<ArmatureAnalysis> rest = analyzeSkeleton(skeleton, usage);
    if (rest) {
      if (Status status = checkRetargetable(character, skeleton, *rest, role); !status) return status.error();
    }
    Error error = onFile(reference.error(), character);
    error.message = std::string(role) + " reference pose: " + error.message;
    return error;
  }
  if (Status status = checkRetargetable(character, skeleton, reference->analysis, role); !status)
    return status.error();
  side.reference = std::move(*reference);
  side.hull = makeBodyHull(character, side.skeleton, side.reference.skeleton.restPose,
                           snappedUp(side.reference.analysis.frame));
  return side;
}

}  // namespace rigforge
