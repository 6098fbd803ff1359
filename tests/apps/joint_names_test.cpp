// Joint names that contain ':' (Mixamo's "mixamorig:LeftArm") in every argument and document that names
// joints: ik --chain ROOT:EFFECTOR (split where both sides are joints), ik --chain ROOT --to EFFECTOR, the
// ik-armature file (--armature), and the chain map (match -o, retarget --map). render --weights is tested
// with the renderer (render_test.cpp).
#include "joint_names.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "apps/joint_turn.hpp"
#include "apps/mixamo_character.hpp"
#include "cli.hpp"
#include "rigforge/document/atomic_file.hpp"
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
using testing::kMixamoPrefix;
using testing::runCli;

Skeleton namesOnly(const std::vector<std::string>& names) {
  Skeleton skeleton;
  for (const std::string& name : names) skeleton.addJoint(name, skeleton.jointCount() - 1);
  return skeleton;
}

TEST(JointNames, APairIsSplitWhereBothSidesAreJoints) {
  const Skeleton skeleton = namesOnly({"mixamorig:Hips", "mixamorig:LeftArm", "mixamorig:LeftHand"});
  Result<cli::JointPair> pair =
      cli::splitJointPair(skeleton, "mixamorig:LeftArm:mixamorig:LeftHand", "--chain", "rig.glb");
  ASSERT_TRUE(pair.ok()) << pair.error().toString();
  EXPECT_EQ(pair->root, "mixamorig:LeftArm");
  EXPECT_EQ(pair->effector, "mixamorig:LeftHand");
}

TEST(JointNames, NoSplitOrSeveralSplitsAreUsageErrorsListingWhatWasTried) {
  const Skeleton skeleton = namesOnly({"a", "a:b", "b:c", "c", "mixamorig:LeftHand"});
  Result<cli::JointPair> twoWays = cli::splitJointPair(skeleton, "a:b:c", "--chain", "rig.glb");
  ASSERT_FALSE(twoWays.ok());
  EXPECT_EQ(twoWays.error().code, ErrorCode::kUsage);
  EXPECT_EQ(
      twoWays.error().toString(),
      "rig.glb:--chain: expected ROOT:EFFECTOR naming two joints one way, found \"a:b:c\" naming 2 pairs "
      "(\"a\" + \"b:c\", \"a:b\" + \"c\"); give ROOT with --to EFFECTOR");

  Result<cli::JointPair> none = cli::splitJointPair(skeleton, "a:mixamorig:LeftHnd", "--chain", "rig.glb");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().toString(),
            "rig.glb:--chain: expected ROOT:EFFECTOR naming two joints, found \"a:mixamorig:LeftHnd\" (tried "
            "\"a\" + \"mixamorig:LeftHnd\", \"a:mixamorig\" + \"LeftHnd\"); close matches for "
            "\"mixamorig:LeftHnd\": \"mixamorig:LeftHand\", \"a\", \"a:b\"");

  Result<cli::JointPair> bare = cli::splitJointPair(skeleton, "LeftHand", "--chain", "rig.glb");
  ASSERT_FALSE(bare.ok());
  EXPECT_NE(bare.error().message.find("--to EFFECTOR"), std::string::npos) << bare.error().message;
  EXPECT_NE(bare.error().message.find("close matches: \"mixamorig:LeftHand\""), std::string::npos)
      << bare.error().message;
}

TEST(JointNames, CloseMatchesLookPastANamespacePrefix) {
  const std::vector<std::string> names = {"mixamorig:Hips", "mixamorig:LeftHandIndex1", "mixamorig:LeftHand",
                                          "mixamorig:RightHand", "LeftHandle"};
  EXPECT_EQ(cli::closeJointNames(names, "lefthand"),
            "\"mixamorig:LeftHand\", \"LeftHandle\", \"mixamorig:RightHand\"");
  EXPECT_EQ(cli::closeJointNames({"Hips", "LeftHand"}, "mixamorig:LeftHand"), "\"LeftHand\", \"Hips\"");
  EXPECT_EQ(cli::closeJointNames({}, "Hips"), "none");
}

// The Mixamo-named walk and a reachable target for its left hand: 15 cm towards the body, 10 cm forward and
// 5 cm down from the hand at rest.
struct MixamoCase {
  std::string file;
  Skeleton skeleton;
  Vec3 target = Vec3::Zero();
};

MixamoCase mixamoCase(const std::string& dir) {
  MixamoCase c;
  c.file = testing::writeMixamoNamedWalk(dir);
  c.skeleton = loadCharacter(c.file).value().skeletons[0];
  const std::vector<Vec3> rest = computeJointPositions(c.skeleton, Pose::rest(c.skeleton));
  const Vec3 arm = rest[c.skeleton.findJoint("mixamorig:LeftArm")];
  const Vec3 hand = rest[c.skeleton.findJoint("mixamorig:LeftHand")];
  c.target = hand + 0.15f * (arm - hand).normalized() + Vec3(0.0f, -0.05f, 0.1f);
  return c;
}

Vec3 solvedPosition(const std::string& path, const std::string& joint) {
  const Character solved = loadCharacter(path).value();
  const Skeleton& skeleton = solved.skeletons[0];
  const Pose pose = samplePose(skeleton, solved.clips.at(0), 0.0f);
  return computeJointPositions(skeleton, pose)[skeleton.findJoint(joint)];
}

TEST(JointNames, IkChainTakesMixamoNamesAsOnePairOrWithTo) {
  const std::string dir = testing::outputDir("joint_names_ik");
  const MixamoCase c = mixamoCase(dir);
  for (const bool withTo : {false, true}) {
    const std::string out = dir + (withTo ? "/to.glb" : "/pair.glb");
    std::vector<std::string> arguments = {"ik", c.file, "--target", coordinates(c.target), "-o", out};
    if (withTo) {
      arguments.insert(arguments.end(), {"--chain", "mixamorig:LeftArm", "--to", "mixamorig:LeftHand"});
    } else {
      arguments.insert(arguments.end(), {"--chain", "mixamorig:LeftArm:mixamorig:LeftHand"});
    }
    const CliRun run = runCli(arguments);
    ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
    EXPECT_NE(run.out.find(": converged"), std::string::npos) << run.out;
    EXPECT_LT((solvedPosition(out, "mixamorig:LeftHand") - c.target).norm(), 1e-3f);
    EXPECT_TRUE(testing::passesGltfValidator(out));
  }
}

TEST(JointNames, IkArmatureFileTakesMixamoNames) {
  const std::string dir = testing::outputDir("joint_names_armature");
  const MixamoCase c = mixamoCase(dir);
  IkArmature armature;
  armature.chains.push_back({makeChain(c.skeleton, "mixamorig:LeftArm", "mixamorig:LeftHand").value(), 0});
  ASSERT_TRUE(saveArmature(armature, dir + "/arm.json", c.skeleton).ok());
  Result<std::string> text = readFileText(dir + "/arm.json");
  ASSERT_TRUE(text.ok());
  EXPECT_NE(text->find("\"mixamorig:LeftArm\""), std::string::npos) << *text;
  const std::string out = dir + "/arm.glb";
  const CliRun run =
      runCli({"ik", c.file, "--armature", dir + "/arm.json", "--target", coordinates(c.target), "-o", out});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_LT((solvedPosition(out, "mixamorig:LeftHand") - c.target).norm(), 1e-3f);
}

TEST(JointNames, BadMixamoChainsAreOneLineUsageErrorsWithCloseMatches) {
  const std::string dir = testing::outputDir("joint_names_ik_errors");
  const MixamoCase c = mixamoCase(dir);
  const std::string out = dir + "/never.glb";
  const std::string target = coordinates(c.target);
  struct Case {
    std::vector<std::string> arguments;
    std::string fragment;
  };
  const std::vector<Case> cases = {
      {{"--chain", "mixamorig:LeftArm:mixamorig:LeftHnd"},
       "close matches for \"mixamorig:LeftHnd\": \"mixamorig:LeftHand\""},
      {{"--chain", "LeftArm:LeftHand"}, "tried \"LeftArm\" + \"LeftHand\""},
      {{"--chain", "mixamorig:LeftArm", "--to", "LeftHand"},
       "--to: expected the name of one of its joints, found \"LeftHand\"; close matches: "
       "\"mixamorig:LeftHand\""},
      {{"--chain", "LeftArm", "--to", "mixamorig:LeftHand"},
       "--chain: expected the name of one of its joints, found \"LeftArm\"; close matches: "
       "\"mixamorig:LeftArm\""},
      {{"--chain", "mixamorig:LeftArm"}, "found one joint name, \"mixamorig:LeftArm\"; give its effector"},
      {{"--chain", "mixamorig:LeftArm", "--chain", "mixamorig:RightArm", "--to", "mixamorig:LeftHand"},
       "expected one --to EFFECTOR per --chain ROOT (2), found 1"},
      {{"--chain", "mixamorig:LeftHand:mixamorig:LeftArm"},
       "--chain: expected \"mixamorig:LeftArm\" to lie below"},
  };
  for (const Case& each : cases) {
    std::vector<std::string> arguments = {"ik", c.file, "-o", out, "--target", target};
    arguments.insert(arguments.end(), each.arguments.begin(), each.arguments.end());
    const CliRun run = runCli(arguments);
    EXPECT_EQ(run.exitCode, cli::kExitBadUsage) << each.arguments[1] << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_NE(run.err.find(each.fragment), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("mixamo_walk.glb"), std::string::npos) << run.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

// match writes a chain map naming the Mixamo joints; edited (the left arm dropped) and given back with
// --map, retarget follows it onto the Mixamo walk: the left arm keeps its rest pose, the right arm swings.
TEST(JointNames, ChainMapsFromMatchCarryMixamoNamesIntoRetarget) {
  const std::string dir = testing::outputDir("joint_names_map");
  const std::string target = testing::writeMixamoNamedWalk(dir);
  const std::string bvh = testing::modelPath("BVH/01_03.bvh");
  const CliRun match = runCli({"match", bvh, target, "-o", dir + "/map.json"});
  ASSERT_EQ(match.exitCode, cli::kExitSuccess) << match.err;
  Result<std::string> text = readFileText(dir + "/map.json");
  ASSERT_TRUE(text.ok());
  nlohmann::json map = nlohmann::json::parse(*text);
  ASSERT_TRUE(map.contains("chains"));
  nlohmann::json& chains = map["chains"];
  bool armR = false;
  for (const nlohmann::json& chain : chains) {
    EXPECT_TRUE(chain["target"]["root"].get<std::string>().starts_with(kMixamoPrefix)) << chain.dump();
    if (chain["label"] == "arm.R") {
      armR = true;
      EXPECT_EQ(chain["target"]["effector"], "mixamorig:RightHand") << chain.dump();
    }
  }
  EXPECT_TRUE(armR) << map.dump();
  const size_t before = chains.size();
  chains.erase(std::remove_if(chains.begin(), chains.end(),
                              [](const nlohmann::json& chain) { return chain["label"] == "arm.L"; }),
               chains.end());
  ASSERT_EQ(chains.size(), before - 1);
  ASSERT_TRUE(writeFileAtomically(dir + "/edited.json", map.dump(2)));

  const std::string out = dir + "/walk.glb";
  const CliRun run = runCli({"retarget", "--source", bvh, "--target", target, "--map", dir + "/edited.json",
                             "-o", out, "--fps", "30", "--no-contacts"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  Result<Character> walking = loadCharacter(out);
  ASSERT_TRUE(walking.ok()) << walking.error().toString();
  ASSERT_EQ(walking->clips.size(), 1u);
  EXPECT_EQ(walking->clips[0].name, "01_03");
  EXPECT_LT(testing::largestTurnFromRest(*walking, "mixamorig:LeftArm", 60, 30.0f, 5), 1e-3f);
  EXPECT_LT(testing::largestTurnFromRest(*walking, "mixamorig:LeftForeArm", 60, 30.0f, 5), 1e-3f);
  EXPECT_GT(testing::largestTurnFromRest(*walking, "mixamorig:RightArm", 60, 30.0f, 5), 0.1f);
  EXPECT_TRUE(testing::passesGltfValidator(out));
}

}  // namespace
}  // namespace rigforge
