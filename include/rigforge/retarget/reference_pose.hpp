#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/core/animation.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// How the retargeter picks the pose it treats as a side's neutral, standing pose: every rest correction
// and the body frame come from world bone directions in that pose. Maya- and MotionBuilder-style BVH files
// have a zero pose that lies along +X (joint axes along the bones); their standing pose exists only in the
// frames.
enum class ReferencePoseRule {
  kAuto,   // the rest pose when it stands, otherwise the clip's most T- or A-like standing frame
  kRest,   // the rest pose, standing or not
  kFirst,  // the clip's first frame
  kFrame,  // the clip's frame `ReferencePoseChoice::frame`
};

// A reference-pose rule with its frame, as `--source-pose` and `--target-pose` take it.
struct ReferencePoseChoice {
  ReferencePoseRule rule = ReferencePoseRule::kAuto;
  int frame = 0;  // clip frame index (from 0) for kFrame
};

// Parses "auto", "rest", "first" or a frame number (from 0); nullopt for anything else.
std::optional<ReferencePoseChoice> parseReferencePoseChoice(std::string_view text);

// How upright one pose of a skeleton is, measured on its labelled limbs in model space.
struct StandingMeasure {
  bool standing = false;     // legs and spine point opposite ways, within 35°, and the legs are straight
  float upright = -1.0f;     // cosine between the spine (pelvis → shoulders) and the reversed mean leg
  float legStraight = 0.0f;  // mean over the legs of |hip → ankle| / leg path length, in [0, 1]
  float armSpread = 0.0f;    // mean over the arms of straightness × min(1, angle from down / 45°), [0, 1]
  float square = 0.0f;       // how square the hips' left-right line is to a horizontal axis, [0, 1]
  Vec3 up = Vec3::UnitY();   // model space: unit direction from the feet to the shoulders
  std::string problem;       // empty when standing, else what is wrong ("legs and spine 90° apart")

  // The rule's ranking of standing frames: upright, straight legs, spread arms, square to the axes.
  float score() const { return upright + legStraight + armSpread + 0.5f * square; }
};

// Measures the pose whose model positions are `positions` (one per joint) with `analysis`'s limb labels.
StandingMeasure measureStanding(const ArmatureAnalysis& analysis, const std::vector<Vec3>& positions);

// Which pose was a side's reference and why (for reports).
struct ReferencePoseInfo {
  int frame = -1;           // clip frame the pose came from; -1 for the rest pose
  float time = 0.0f;        // seconds into the clip, 0 for the rest pose
  float turn = 0.0f;        // degrees the frame was turned about up to square its hips to the axes
  StandingMeasure measure;  // of the chosen pose
  std::string reason;       // one sentence: which pose and why

  bool isRest() const { return frame < 0; }
};

// The pose the retargeter uses for one side: the skeleton with that pose as its rest pose, its analysis,
// the skeleton's own rest pose (which a baked clip is keyed against) and why it was chosen.
struct ReferencePose {
  Skeleton skeleton;               // the input skeleton with the reference pose as rest pose
  ArmatureAnalysis analysis;       // analysis of `skeleton`
  std::vector<Transform> ownRest;  // per joint, local: the input skeleton's own rest pose
  ReferencePoseInfo info;
};

// Picks the reference pose of `skeleton` by `choice`. kAuto: the rest pose when it stands and faces the
// same way up as the clip's standing frames; otherwise, among the first frame and up to 120 frames spread
// evenly over `clip`, the standing one with the highest StandingMeasure::score. A pose taken from a frame
// is turned about its up axis through the pelvis until the hips' left-right line lies on the nearest
// horizontal principal axis, as a rest pose's does, so the output keeps the source's heading. `clip` may
// be null (a target without clips). When no pose stands (a creature), kAuto takes the rest pose and says
// so. `usage` and `options` are passed to analyzeSkeleton. Fails with kInvalidData when kFirst/kFrame have
// no clip or the frame is out of range, and for invalid skeletons.
Result<ReferencePose> chooseReferencePose(const Skeleton& skeleton, const AnimationClip* clip,
                                          const ReferencePoseChoice& choice, const JointUsage& usage = {},
                                          const ArmatureOptions& options = {});

}  // namespace rigforge
