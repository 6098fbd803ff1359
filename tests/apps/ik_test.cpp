#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "apps/cli_run.hpp"
#include "cli.hpp"
#include "rigforge/ik/armature_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::CliRun;
using testing::coordinates;
using testing::runCli;

// The CMU file's left hand at rest, moved 15 cm towards the body, 10 cm forward and 5 cm down: reachable
// for the arm, which is straight at rest (a target beside a straight arm's hand would be out of reach).
struct CmuCase {
  std::string file = testing::modelPath("BVH/01_01.bvh");
  Character character;
  Vec3 target = Vec3::Zero();
};

CmuCase cmuCase() {
  CmuCase c;
  c.character = loadCharacter(c.file).value();
  const Skeleton& skeleton = c.character.skeletons[0];
  const std::vector<Vec3> rest = computeJointPositions(skeleton, Pose::rest(skeleton));
  const Vec3 inwards =
      (rest[skeleton.findJoint("LeftArm")] - rest[skeleton.findJoint("LeftHand")]).normalized();
  c.target = rest[skeleton.findJoint("LeftHand")] + 0.15f * inwards + Vec3(0.0f, -0.05f, 0.1f);
  return c;
}

Vec3 solvedJoint(const std::string& path, const char* joint) {
  const Character solved = loadCharacter(path).value();
  EXPECT_EQ(solved.clips.size(), 1u);
  if (path.ends_with(".glb")) {
    EXPECT_EQ(solved.clips[0].name, "ik") << "BVH files carry no clip name";
  }
  const Skeleton& skeleton = solved.skeletons[solved.clips[0].skeleton];
  const Pose pose = samplePose(skeleton, solved.clips[0], 0.0f);
  return computeJointPositions(skeleton, pose)[skeleton.findJoint(joint)];
}

TEST(IkVerb, SolvesTheCmuLeftArmAndWritesAOneFrameClip) {
  const CmuCase c = cmuCase();
  const std::string out = testing::outputDir("ik_verb") + "/arm.glb";
  const CliRun run = runCli({"ik", c.file, "--chain", "LeftArm:LeftHand", "--target", coordinates(c.target),
                             "--solver", "dls", "--param", "damping=0.02", "-o", out});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_NE(run.out.find(": converged"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("LeftArm:LeftHand"), std::string::npos) << run.out;
  EXPECT_LT((solvedJoint(out, "LeftHand") - c.target).norm(), 1e-3f);
  EXPECT_TRUE(testing::passesGltfValidator(out));
}

TEST(IkVerb, SolvesTwoChainsFromAnArmatureFileOnAClipFrame) {
  const CmuCase c = cmuCase();
  const std::string dir = testing::outputDir("ik_verb_armature");
  const Skeleton& skeleton = c.character.skeletons[0];
  IkArmature armature;
  armature.mode = ArmatureMode::kMultiFabrik;
  for (const auto& [root, effector] :
       {std::pair{"LeftArm", "LeftHand"}, std::pair{"RightArm", "RightHand"}}) {
    IkChain chain = makeChain(skeleton, root, effector).value();
    armature.chains.push_back({chain, 0});
  }
  ASSERT_TRUE(saveArmature(armature, dir + "/arms.json", skeleton).ok());
  const Pose frame =
      samplePose(skeleton, c.character.clips[0], c.character.clips[0].startTime() + 10.0f / 120.0f);
  const std::vector<Vec3> at = computeJointPositions(skeleton, frame);
  const Vec3 left = at[skeleton.findJoint("LeftHand")] + Vec3(0.05f, 0.0f, 0.0f);
  const Vec3 right = at[skeleton.findJoint("RightHand")] + Vec3(0.0f, 0.05f, 0.0f);
  const CliRun run = runCli({"ik", c.file, "--armature", dir + "/arms.json", "--clip",
                             c.character.clips[0].name, "--frame", "10", "--target", coordinates(left),
                             "--target", coordinates(right), "--tolerance", "1e-4", "-o", dir + "/arms.bvh"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_NE(run.out.find("multi-fabrik"), std::string::npos) << run.out;
  EXPECT_LT((solvedJoint(dir + "/arms.bvh", "LeftHand") - left).norm(), 2e-3f);
  EXPECT_LT((solvedJoint(dir + "/arms.bvh", "RightHand") - right).norm(), 2e-3f);
}

TEST(IkVerb, BadInputIsOneLineWithTheRightExitCode) {
  const CmuCase c = cmuCase();
  const std::string out = testing::outputDir("ik_verb_errors") + "/never.glb";
  const std::string target = coordinates(c.target);
  struct Case {
    std::vector<std::string> arguments;
    int exitCode;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {{"--chain", "LeftArm:LeftHand", "--target", "1,2"}, cli::kExitBadUsage, "x,y,z"},
      {{"--chain", "LeftArm:LeftHand", "--target", "nan,0,0"}, cli::kExitBadUsage, "x,y,z"},
      {{"--chain", "LeftArm:Nowhere", "--target", target}, cli::kExitBadUsage, "Nowhere"},
      {{"--chain", "LeftHand:LeftArm", "--target", target}, cli::kExitBadUsage, "below"},
      {{"--chain", "LeftArm:LeftHand", "--target", target, "--solver", "fabrk"}, cli::kExitBadUsage, "fabrk"},
      {{"--chain", "LeftArm:LeftHand", "--target", target, "--param", "damping=-1"},
       cli::kExitBadUsage,
       "damping"},
      {{"--chain", "LeftArm:LeftHand"}, cli::kExitBadUsage, "--target"},
      {{"--chain", "LeftArm:LeftHand", "--target", target, "--clip", "nope"}, cli::kExitBadUsage, "nope"},
      {{"--chain", "LeftArm:LeftHand", "--target", target, "--mode", "all"}, cli::kExitBadUsage, "--mode"},
      {{"--target", target}, cli::kExitBadUsage, "--chain"},
  };
  for (const Case& each : cases) {
    std::vector<std::string> arguments = {"ik", c.file, "-o", out};
    arguments.insert(arguments.end(), each.arguments.begin(), each.arguments.end());
    const CliRun run = runCli(arguments);
    EXPECT_EQ(run.exitCode, each.exitCode) << each.arguments[1] << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_NE(run.err.find(each.fragment), std::string::npos) << run.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runCli({"ik", "--help"}).exitCode, cli::kExitSuccess);
}

}  // namespace
}  // namespace rigforge
