#pragma once

#include <vector>

#include "rigforge/armature/body_frame.hpp"
#include "rigforge/armature/chain_extraction.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/core/character.hpp"

namespace rigforge {

// Choices of the whole armature analysis.
struct ArmatureOptions {
  ChainExtractionOptions chains;  // see extractLimbs
  float profileThreshold = 0.6f;  // fraction of names a profile must know to count as matched
  bool useNames = true;           // false: labels and matching from geometry only (profile left null, its
                                  // best name and fraction still reported)
};

// Everything the armature layer knows about one skeleton: its labelled limbs, its body frame and the name
// profile it follows. This is what skeleton matching compares and what retargeting consumes.
struct ArmatureAnalysis {
  int skeleton = 0;                     // index into Character::skeletons (0 for analyzeSkeleton)
  std::string skeletonName;             // Skeleton::name
  std::vector<std::string> jointNames;  // copy of the skeleton's joint names (chain maps refer to them)
  std::vector<int> parents;             // copy of the skeleton's parents
  std::vector<Vec3> restPositions;      // per joint, model space, metres, rest pose
  LimbSet limbs;                        // labelled limbs and joint roles
  BodyFrame frame;                      // up, facing, pelvis, height
  ProfileMatch profile;                 // best name profile (profile == nullptr when none matched)
};

// Analyses skeleton `skeletonIndex` of `character` (its skins and clips give the joint usage). Fails for an
// index out of range or an invalid or empty skeleton.
Result<ArmatureAnalysis> analyzeArmature(const Character& character, int skeletonIndex,
                                         const ArmatureOptions& options = {});
// The same for a bare skeleton with optional usage evidence.
Result<ArmatureAnalysis> analyzeSkeleton(const Skeleton& skeleton, const JointUsage& usage = {},
                                         const ArmatureOptions& options = {});

// Per joint of the analysed skeleton, the canonical joint its name stands for: from the matched profile,
// else from any built-in profile (guessCanonicalJoint); nullopt for names no profile knows.
std::vector<std::optional<CanonicalJoint>> canonicalJointNames(const ArmatureAnalysis& analysis);

// The skeleton a character's motion or skin lives on: the one most clips and skins refer to, ties broken by
// joint count; -1 for a character without skeletons.
int mainSkeletonIndex(const Character& character);

}  // namespace rigforge
