#include "rigforge/eval/rig_evaluation.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "rigforge/eval/rig_evaluation_report.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

RigEvaluationOptions quickRigEvaluationOptions() {
  RigEvaluationOptions options;
  options.voxelSize = 0.015f;
  options.skinFrames = 8;
  options.modelsDir = testing::modelPath("");
  return options;
}

TEST(RigEvaluation, ThreeSyntheticHumanoidsMeetTheTargets) {
  RigEvaluationOptions options = quickRigEvaluationOptions();
  options.count = 3;
  options.seed = 11;
  int calls = 0;
  options.progress = [&calls](int done, int total, const std::string&) {
    EXPECT_EQ(done, calls++);
    EXPECT_EQ(total, 3);
  };
  Result<RigEvaluation> evaluation = runRigEvaluation(options);
  ASSERT_TRUE(evaluation) << evaluation.error().toString();
  EXPECT_EQ(calls, 3);
  ASSERT_EQ(evaluation->synthetic.size(), 3u);
  for (const RigCaseResult& c : evaluation->synthetic) {
    EXPECT_TRUE(c.valid) << c.name << ": " << c.error;
    EXPECT_EQ(c.joints.paired, 23) << c.name;
    EXPECT_TRUE(c.labels.ok) << c.name << ::testing::PrintToString(c.labels.problems);
    // The fitter's head-top end site sits on the surface (the extremity it was found at).
    for (const std::string& name : c.inside.outsideNames) EXPECT_EQ(name, "HeadTop_End") << c.name;
    EXPECT_LT(c.symmetry.maxPercent, 3.0) << c.name;
    EXPECT_GT(c.chamfer, 0.0);
    EXPECT_LE(c.chamfer, c.joints.mean + 1e-9) << "nearest joints are never farther than the paired ones";
    ASSERT_TRUE(c.hasSkin) << c.name;
    EXPECT_EQ(c.skin.frames, 8);
    EXPECT_EQ(c.skin.stuckVertices, 0) << c.name;
    EXPECT_LT(c.skin.meanPercent, 2.0) << c.name;
    // Heat weights tear about as many vertices on the ground-truth skeleton as on the fit
    // (docs/EVALUATION.md).
    EXPECT_LT(c.skin.tornVertices, c.vertices / 20) << c.name;
    EXPECT_LT(c.skin.tornVertices, 2 * c.skin.referenceTornVertices + 50) << c.name;
  }
  const RigEvaluationSummary& s = evaluation->summary;
  EXPECT_TRUE(s.validTargetMet);
  EXPECT_TRUE(s.meanTargetMet) << s.meanErrorPercent;
  EXPECT_TRUE(s.maxTargetMet) << s.maxErrorPercent << " in " << s.worstCase;
  const std::string markdown = rigEvaluationToMarkdown(*evaluation);
  EXPECT_NE(markdown.find("| seed 12 |"), std::string::npos);
  EXPECT_NE(markdown.find("**met**"), std::string::npos);
  EXPECT_EQ(toJson(*evaluation)["synthetic"].size(), 3u);
  EXPECT_EQ(toJson(*evaluation)["synthetic"][0]["joints"]["perJoint"].size(), 23u);
}

TEST(RigEvaluation, HumanBlendGetsAHumanoidRigThatDeformsWithoutTearing) {
  RigEvaluationOptions options = quickRigEvaluationOptions();
  options.keepDir = testing::outputDir("rig_evaluation_human");
  const RigCaseResult c = evaluateStaticMesh(testing::modelPath("BLEND/HUMAN.blend"), options);
  ASSERT_TRUE(c.valid) << c.error;
  EXPECT_TRUE(c.topology.ok);
  EXPECT_EQ(c.labels.limbs.size(), 7u) << ::testing::PrintToString(c.labels.limbs);
  // Its faint toes once made the armature layer label every limb on the wrong side; the names decide now.
  EXPECT_TRUE(c.labels.ok) << ::testing::PrintToString(c.labels.problems);
  EXPECT_FALSE(c.hasReferenceJoints);
  EXPECT_LE(c.inside.outside, 1);
  for (const std::string& name : c.inside.outsideNames) EXPECT_EQ(name, "HeadTop_End");
  EXPECT_EQ(c.symmetry.pairs, 8);
  EXPECT_LT(c.symmetry.maxPercent, 1.0);
  ASSERT_TRUE(c.hasSkin) << ::testing::PrintToString(c.notes);
  EXPECT_EQ(c.skin.frames, 8);
  EXPECT_LT(c.skin.tornVertices, c.vertices / 100) << "under 1 % (0.5 % measured, docs/EVALUATION.md)";
  EXPECT_LT(c.skin.tornVertices, c.skin.referenceTornVertices) << "heat tears less than nearest-bone weights";
  EXPECT_EQ(c.skin.stuckVertices, 0);
  EXPECT_TRUE(std::filesystem::exists(c.kept));
}

TEST(RigEvaluation, BcnMeshIsComparedWithItsOwnRig) {
  const RigCaseResult c =
      evaluateAgainstOwnRig(testing::modelPath("X/BCN_Epileptic.X"), quickRigEvaluationOptions());
  ASSERT_TRUE(c.valid) << c.error;
  ASSERT_TRUE(c.hasReferenceJoints);
  EXPECT_EQ(c.joints.paired, 21) << ::testing::PrintToString(c.joints.unpairedEvaluated);
  EXPECT_TRUE(c.topology.ok);
  EXPECT_TRUE(c.labels.ok) << ::testing::PrintToString(c.labels.problems);
  EXPECT_LE(c.inside.outside, 1);
  for (const std::string& name : c.inside.outsideNames) EXPECT_EQ(name, "HeadTop_End");
  // 2.05 % mean and 4.90 % max (Spine2: BCN counts four spine joints, Mixamo three) measured.
  EXPECT_GT(c.joints.mean, 0.0);
  EXPECT_LT(c.joints.meanPercent, 2.5);
  EXPECT_LT(c.joints.maxPercent, 5.5) << c.joints.worstJoint;
  // The left arm rests on the body; its elbow and wrist were once 19 and 31 cm off (about 2-3 cm measured
  // now, like the right arm's).
  int forearmsAndHands = 0;
  for (const JointErrorEntry& entry : c.joints.joints) {
    if (entry.name.ends_with("ForeArm") || entry.name.ends_with("Hand")) {
      ++forearmsAndHands;
      EXPECT_LT(entry.error, 0.04) << entry.name << " against " << entry.referenceName;
    }
  }
  EXPECT_EQ(forearmsAndHands, 4);
  EXPECT_LT(c.symmetry.maxPercent, 1.0);
  EXPECT_GT(c.chamfer, 0.0);
  ASSERT_TRUE(c.hasSkin) << ::testing::PrintToString(c.notes);
  EXPECT_EQ(c.skin.vertices, 15378);
  EXPECT_EQ(c.skin.stuckVertices, 0);
  EXPECT_LT(c.skin.tornVertices, c.vertices / 100) << "0.8 % measured (docs/EVALUATION.md)";
}

TEST(RigEvaluation, AMissingMotionFileIsAnError) {
  RigEvaluationOptions options = quickRigEvaluationOptions();
  options.count = 1;
  options.motion = "/nonexistent/walk.bvh";
  Result<RigEvaluation> evaluation = runRigEvaluation(options);
  ASSERT_FALSE(evaluation);
  EXPECT_EQ(evaluation.error().file, "/nonexistent/walk.bvh");
  options.motion.clear();
  options.count = -1;
  EXPECT_FALSE(runRigEvaluation(options));
}

}  // namespace
}  // namespace rigforge
