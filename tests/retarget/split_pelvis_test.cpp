#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "rigforge/retarget/retarget_side.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/synthetic_motion.hpp"
#include "support/test_paths.hpp"

// A split pelvis (3ds Max's Biped, BCN_Epileptic): the legs hang from one child of the pelvis and the spine
// from another, so the joint both legs hang from does not carry the upper body. Root motion put on that joint
// left the upper body at its rest place while the legs walked off, and the spine's IK pulled the chest to a
// goal that had moved with the legs: the upper body folded forward in every frame, with exit 0.
namespace rigforge {
namespace {

// Angle between two directions, degrees (180 when either is zero).
float splitPelvisAngle(const Vec3& a, const Vec3& b) {
  if (a.squaredNorm() < 1e-12f || b.squaredNorm() < 1e-12f) return 180.0f;
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f)) * 180.0f /
         static_cast<float>(M_PI);
}

// The worst angle, over every frame of a run, between the target's pelvis → neck direction as baked and the
// source's (through the body alignment), and the same angle in the reference poses.
struct SpineAngles {
  float worst = 0.0f;  // degrees
  float rest = 0.0f;   // degrees
};

SpineAngles splitPelvisSpineAngles(const Retargeter& retargeter, const RetargetRecord& record,
                                   const AnimationClip& clip, const std::string& sourcePelvis,
                                   const std::string& sourceNeck, const std::string& targetPelvis,
                                   const std::string& targetNeck) {
  const Skeleton& source = retargeter.source();
  const Skeleton& target = retargeter.target();
  const int sp = source.findJoint(sourcePelvis), sn = source.findJoint(sourceNeck);
  const int tp = target.findJoint(targetPelvis), tn = target.findJoint(targetNeck);
  EXPECT_TRUE(sp >= 0 && sn >= 0 && tp >= 0 && tn >= 0);
  if (sp < 0 || sn < 0 || tp < 0 || tn < 0) return {180.0f, 180.0f};
  const auto at = [](const std::vector<Vec3>& positions, int joint) {
    return positions[static_cast<size_t>(joint)];
  };
  SpineAngles angles;
  const std::vector<Vec3> sourceRest = computeJointPositions(source, Pose::rest(source));
  const std::vector<Vec3> targetRest = computeJointPositions(target, Pose::rest(target));
  angles.rest = splitPelvisAngle(retargeter.alignment() * (at(sourceRest, sn) - at(sourceRest, sp)),
                                 at(targetRest, tn) - at(targetRest, tp));
  ClipSampler sampler(source, clip);
  Pose pose = Pose::rest(source);
  for (int f = 0; f < record.frames; ++f) {
    sampler.sample(record.times[static_cast<size_t>(f)], pose);
    const std::vector<Vec3> positions = computeJointPositions(source, pose);
    const size_t base = static_cast<size_t>(f * record.joints);
    const Vec3 targetSpine = record.finalPositions[base + static_cast<size_t>(tn)] -
                             record.finalPositions[base + static_cast<size_t>(tp)];
    angles.worst = std::max(
        angles.worst,
        splitPelvisAngle(retargeter.alignment() * (at(positions, sn) - at(positions, sp)), targetSpine));
  }
  return angles;
}

// Mean and largest distance of the chain effectors from their IK goals over a run, metres.
std::pair<double, double> splitPelvisEffectorError(const RetargetRecord& record) {
  double sum = 0.0, worst = 0.0;
  for (size_t i = 0; i < record.goals.size(); ++i) {
    const double error = (record.effectors[i] - record.goals[i]).norm();
    sum += error;
    worst = std::max(worst, error);
  }
  return {record.goals.empty() ? 0.0 : sum / static_cast<double>(record.goals.size()), worst};
}

// CMU 01_01 and 01_03, whole, onto BCN_Epileptic, as `rigforge retarget` does it. Measured before the fix:
// the spine 173° and 172° from the source's, effector error mean 5.93 and 6.57 cm, max 42.7 and 47.5 cm (the
// chest short of its goal), the upper body left up to 2.8 and 1.5 m from the legs. After: 8.0° and 11.6° at
// worst, 1.4° between the rest poses; the imitated poses measure the same, so the rest is joint-angle
// imitation over spines of five and three joints in other proportions (the same walks onto HUMAN.blend
// rigged, a retarget that looks right, measure 10.9° and 14.3°: hence 15°). Effector error mean 0.001 cm, max
// 0.015 and 0.030 cm: the IK's tolerance (0.01 cm), as on every other target; 0.05 cm and 1 cm leave room for
// it.
TEST(SplitPelvis, CmuWalksOntoBcnKeepTheUpperBodyOnTheLegs) {
  Result<Character> target = loadCharacter(testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(target.ok()) << target.error().toString();
  Result<RetargetSide> side = prepareRetargetSide(*target, -1, nullptr, {}, "target");
  ASSERT_TRUE(side.ok()) << side.error().toString();
  for (const char* file : {"BVH/01_01.bvh", "BVH/01_03.bvh"}) {
    SCOPED_TRACE(file);
    Result<Character> source = loadCharacter(testing::modelPath(file));
    ASSERT_TRUE(source.ok()) << source.error().toString();
    CharacterRetargetOptions options;
    options.retarget.bake.recordPoses = true;  // the positions measured below
    Result<CharacterRetarget> run = retargetCharacter(*source, 0, *target, *side, options);
    ASSERT_TRUE(run.ok()) << run.error().toString();
    const Retargeter& retargeter = run->retargeter;
    const RetargetRecord& record = run->record;
    ASSERT_GT(record.frames, 1000);

    // The joint both the legs (through B_LowerPelvis) and the spine (through B_Root_Pelvis_T) hang from.
    EXPECT_EQ(retargeter.target().jointNames[static_cast<size_t>(retargeter.targetPelvis())],
              "B_Root_Pelvis_L");
    const SpineAngles angles = splitPelvisSpineAngles(retargeter, record, source->clips[0], "Hips", "Neck",
                                                      "B_Root_Pelvis_L", "B_Root_Neck_T");
    EXPECT_LT(angles.rest, 3.0f);
    EXPECT_LT(angles.worst, 15.0f) << "the upper body folds against the source's";
    const auto [mean, worst] = splitPelvisEffectorError(record);
    EXPECT_LT(mean, 5e-4) << "effector error mean, metres";
    EXPECT_LT(worst, 0.01) << "effector error max, metres";

    // The lower pelvis stays where it hangs from the pelvis: the upper body goes where the legs go.
    const int lower = retargeter.target().findJoint("B_LowerPelvis");
    const int spine = retargeter.target().findJoint("B_Root_Pelvis_T");
    const std::vector<Vec3> rest =
        computeJointPositions(retargeter.target(), Pose::rest(retargeter.target()));
    const float restGap = (rest[static_cast<size_t>(lower)] - rest[static_cast<size_t>(spine)]).norm();
    float gapChange = 0.0f;
    for (int f = 0; f < record.frames; ++f) {
      const size_t base = static_cast<size_t>(f * record.joints);
      const float gap = (record.finalPositions[base + static_cast<size_t>(lower)] -
                         record.finalPositions[base + static_cast<size_t>(spine)])
                            .norm();
      gapChange = std::max(gapChange, std::abs(gap - restGap));
    }
    EXPECT_LT(gapChange, 1e-4f) << "metres";
  }
}

testing::HumanoidSpec splitPelvisSpec(bool split) {
  testing::HumanoidSpec spec;
  spec.jitter = 0.0f;
  spec.fingers = false;
  spec.splitPelvis = split;
  return spec;
}

// What a synthetic run measured.
struct SplitPelvisRun {
  int pelvis = -1;            // the target joint that carried root motion
  float spineWorst = 0.0f;    // degrees, splitPelvisSpineAngles
  double effectorMean = 0.0;  // metres
  float jointWorst = 0.0f;    // metres: a target joint from the source joint of its name, worst frame
  float pelvisGap = 0.0f;     // metres: the change of the distance between the two pelvis joints, worst frame
};

SplitPelvisRun splitPelvisRun(const Skeleton& source, const Skeleton& target, RetargetOptions options) {
  options.bake.recordPoses = true;  // the positions measured below
  SplitPelvisRun measured;
  Result<ArmatureAnalysis> sourceAnalysis = analyzeSkeleton(source);
  Result<ArmatureAnalysis> targetAnalysis = analyzeSkeleton(target);
  EXPECT_TRUE(sourceAnalysis.ok() && targetAnalysis.ok());
  if (!sourceAnalysis || !targetAnalysis) return measured;
  const AnimationClip clip = testing::makeMotion(source, 240, 5);
  Result<Retargeter> retargeter =
      Retargeter::create(source, *sourceAnalysis, target, *targetAnalysis,
                         matchSkeletons(*sourceAnalysis, *targetAnalysis), options);
  EXPECT_TRUE(retargeter.ok()) << retargeter.error().toString();
  if (!retargeter) return measured;
  Result<RetargetResult> result = retargeter->run(clip);
  EXPECT_TRUE(result.ok()) << result.error().toString();
  if (!result) return measured;
  const RetargetRecord& record = result->record;
  measured.pelvis = retargeter->targetPelvis();
  measured.spineWorst = splitPelvisSpineAngles(*retargeter, record, clip, "mixamorig:Hips", "mixamorig:Neck",
                                               "mixamorig:Hips", "mixamorig:Neck")
                            .worst;
  measured.effectorMean = splitPelvisEffectorError(record).first;
  const int lower = target.findJoint("mixamorig:LowerPelvis");
  const int upper = target.findJoint("mixamorig:UpperPelvis");
  const std::vector<Vec3> rest = computeJointPositions(target, Pose::rest(target));
  const float restGap = (rest[static_cast<size_t>(lower)] - rest[static_cast<size_t>(upper)]).norm();
  for (int f = 0; f < record.frames; ++f) {
    const std::vector<Vec3> expected =
        computeJointPositions(source, samplePose(source, clip, record.times[static_cast<size_t>(f)]));
    const size_t base = static_cast<size_t>(f * record.joints);
    const float gap = (record.finalPositions[base + static_cast<size_t>(lower)] -
                       record.finalPositions[base + static_cast<size_t>(upper)])
                          .norm();
    measured.pelvisGap = std::max(measured.pelvisGap, std::abs(gap - restGap));
    for (int j = 0; j < target.jointCount(); ++j) {
      const int s = source.findJoint(target.jointNames[static_cast<size_t>(j)]);
      if (s < 0) continue;
      measured.jointWorst =
          std::max(measured.jointWorst, (record.finalPositions[static_cast<size_t>(f * record.joints + j)] -
                                         expected[static_cast<size_t>(s)])
                                            .norm());
    }
  }
  return measured;
}

RetargetOptions splitPelvisTransferOnly() {
  RetargetOptions options;
  options.contacts.enabled = false;
  options.contacts.mapFloor = false;
  return options;
}

// The class of skeletons, built in code: a humanoid whose hips carry a lower pelvis with the legs and an
// upper pelvis with the spine (every other joint where the plain humanoid has it), its walk put on itself.
// Before the fix the lower pelvis carried root motion and the upper body stayed at its rest place: joints
// 4.78 m off; after, 0.0 mm. (A bare skeleton has no floor offset to fold the spine: the spine stays within
// 0.03° either way.)
TEST(SplitPelvis, SyntheticSplitPelvisOntoItselfReproducesTheMotion) {
  const Skeleton split = testing::makeHumanoid(splitPelvisSpec(true));
  const SplitPelvisRun transfer = splitPelvisRun(split, split, splitPelvisTransferOnly());
  EXPECT_EQ(transfer.pelvis, split.findJoint("mixamorig:Hips"));
  EXPECT_LT(transfer.jointWorst, 1e-4f) << "metres";
  const SplitPelvisRun full = splitPelvisRun(split, split, {});
  EXPECT_LT(full.pelvisGap, 1e-4f) << "the upper body stays on the legs, metres";
  EXPECT_LT(full.spineWorst, 1.0f) << "degrees";
  EXPECT_LT(full.effectorMean, 5e-4) << "metres";
}

// The plain humanoid's walk onto the split one: before the fix, joints 4.78 m off. After, 4.7 cm and 4.4° at
// worst: the target's upper pelvis carries the bone that the source's hips carry (hips to spine), and joint
// indexing pairs it with the source's spine, whose sway differs from the hips' in this motion.
TEST(SplitPelvis, SyntheticPlainOntoSplitPelvisKeepsTheSpine) {
  const Skeleton plain = testing::makeHumanoid(splitPelvisSpec(false));
  const Skeleton split = testing::makeHumanoid(splitPelvisSpec(true));
  ASSERT_EQ(split.jointCount(), plain.jointCount() + 2);
  const SplitPelvisRun transfer = splitPelvisRun(plain, split, splitPelvisTransferOnly());
  EXPECT_EQ(transfer.pelvis, split.findJoint("mixamorig:Hips"));
  EXPECT_LT(transfer.jointWorst, 0.1f) << "metres";
  EXPECT_LT(transfer.spineWorst, 10.0f) << "degrees";
  const SplitPelvisRun full = splitPelvisRun(plain, split, {});
  EXPECT_LT(full.pelvisGap, 1e-4f) << "the upper body stays on the legs, metres";
  EXPECT_LT(full.spineWorst, 10.0f) << "degrees";
  EXPECT_LT(full.effectorMean, 5e-4) << "metres";
}

}  // namespace
}  // namespace rigforge
