#include "rigforge/armature/name_profile.hpp"

#include <gtest/gtest.h>

#include <map>

#include "rigforge/io/character_file.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

TEST(NameProfile, EveryBuiltinProfileParsesInOrder) {
  std::vector<std::string> names;
  for (const NameProfile& profile : builtinNameProfiles()) {
    names.push_back(profile.name);
    EXPECT_FALSE(profile.description.empty());
    EXPECT_FALSE(profile.jointName(CanonicalJoint::kHead).empty()) << profile.name;
    EXPECT_FALSE(profile.jointName(CanonicalJoint::kLowerLegR).empty()) << profile.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"mixamo", "cmu", "biovision", "vrm", "unity", "godot", "smpl",
                                             "unreal"}));
}

TEST(NameProfile, JointNamesForGeneratedSkeletons) {
  EXPECT_EQ(*profileJointName("mixamo", CanonicalJoint::kUpperArmL), "LeftArm");
  EXPECT_EQ(*profileJointName("mixamo", CanonicalJoint::kUpperArmL, true), "mixamorig:LeftArm");
  EXPECT_EQ(*profileJointName("vrm", CanonicalJoint::kLowerLegR), "rightLowerLeg");
  EXPECT_EQ(*profileJointName("unity", CanonicalJoint::kSpine1), "Chest");
  EXPECT_EQ(*profileJointName("unreal", CanonicalJoint::kToesL), "ball_l");
  EXPECT_EQ(*profileJointName("godot", CanonicalJoint::kThumb1R), "RightThumbMetacarpal");
  EXPECT_EQ(*profileJointName("smpl", CanonicalJoint::kHandL), "left_wrist");
  EXPECT_EQ(profileJointName("blender", CanonicalJoint::kHead).error().code, ErrorCode::kUsage);
  EXPECT_EQ(profileJointName("mixamo", CanonicalJoint::kNeck1).error().code, ErrorCode::kUnsupported);
}

TEST(NameProfile, RenamingBetweenConventions) {
  const std::map<std::string, std::string> names =
      profileRenaming(*findNameProfile("mixamo"), *findNameProfile("vrm"));
  EXPECT_EQ(names.at("LeftForeArm"), "leftLowerArm");
  EXPECT_EQ(names.at("mixamorig:LeftForeArm"), "leftLowerArm");
  EXPECT_EQ(names.at("Hips"), "hips");
  EXPECT_EQ(names.count("leftLowerArm"), 0u) << "only the names mixamo accepts";
}

TEST(NameProfile, NamesCompareIgnoringCaseSeparatorsAndPrefixes) {
  const NameProfile& mixamo = *findNameProfile("mixamo");
  EXPECT_EQ(mixamo.find("mixamorig:LeftForeArm"), CanonicalJoint::kLowerArmL);
  EXPECT_EQ(mixamo.find("mixamorig_LeftForeArm"), CanonicalJoint::kLowerArmL);
  EXPECT_EQ(mixamo.find("Armature|mixamorig:RIGHTUPLEG"), CanonicalJoint::kUpperLegR);
  EXPECT_EQ(mixamo.find("LeftForeArmTwist"), std::nullopt);
  EXPECT_EQ(findNameProfile("smpl")->find("m_avg_L_Knee"), CanonicalJoint::kLowerLegL);
  EXPECT_EQ(findNameProfile("smpl")->find("left_knee"), CanonicalJoint::kLowerLegL);
  EXPECT_EQ(findNameProfile("cmu")->find("LThumb"), CanonicalJoint::kThumb1L);
  EXPECT_EQ(guessCanonicalJoint("calf_r"), CanonicalJoint::kLowerLegR);
  for (int j = 0; j < kCanonicalJointCount; ++j) {
    EXPECT_EQ(parseCanonicalJoint(toString(static_cast<CanonicalJoint>(j))), static_cast<CanonicalJoint>(j));
  }
  EXPECT_EQ(limbLabelOf(CanonicalJoint::kIndex2R), LimbLabel::kIndexR);
  EXPECT_EQ(limbLabelOf(CanonicalJoint::kToesL), LimbLabel::kLegL);
  EXPECT_EQ(limbLabelOf(CanonicalJoint::kShoulderR), LimbLabel::kArmR);
  EXPECT_EQ(limbLabelOf(CanonicalJoint::kSpine3), LimbLabel::kSpine);
  EXPECT_EQ(limbLabelOf(CanonicalJoint::kPinky3L), LimbLabel::kPinkyL);
}

TEST(NameProfile, DetectsTheConventionOfRealAndSyntheticSkeletons) {
  const auto detect = [](const std::string& file) {
    Result<Character> character = loadCharacter(testing::modelPath(file));
    EXPECT_TRUE(character.ok());
    return detectNameProfile(character->skeletons[0]);
  };
  const ProfileMatch cmu = detect("BVH/01_01.bvh");
  ASSERT_NE(cmu.profile, nullptr);
  EXPECT_EQ(cmu.profile->name, "cmu");
  EXPECT_EQ(cmu.canonical[1], CanonicalJoint::kHipL);  // LHipJoint
  const ProfileMatch boxing = detect("BVH/Boxing_Toes.bvh");
  ASSERT_NE(boxing.profile, nullptr);
  EXPECT_EQ(boxing.profile->name, "biovision");
  EXPECT_EQ(detect("X/BCN_Epileptic.X").profile, nullptr);
  const ProfileMatch mixamo = detectNameProfile(testing::makeHumanoid({}));
  ASSERT_NE(mixamo.profile, nullptr);
  EXPECT_EQ(mixamo.profile->name, "mixamo");

  // VRM and Unity names differ only in case: exact case breaks the tie.
  Skeleton vrm;
  int parent = vrm.addJoint("hips", kNoParent);
  for (const char* name : {"spine", "chest", "upperChest", "neck", "head"})
    parent = vrm.addJoint(name, parent);
  EXPECT_EQ(detectNameProfile(vrm).profile->name, "vrm");
}

TEST(NameProfile, BadProfilesAreRejectedWithTheirJsonPath) {
  const auto parse = [](const std::string& joints) {
    return parseNameProfile(
        R"({"rigforge": "name-profile", "version": 1, "name": "x", "colour": 1, "joints": )" + joints + "}",
        "x.json");
  };
  Result<NameProfileFile> good = parse(R"({"hips": "Pelvis", "head": ["Head", "Kopf"]})");
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good->profile.find("kopf"), CanonicalJoint::kHead);
  ASSERT_EQ(good->warnings.size(), 1u);
  EXPECT_NE(good->warnings[0].find("/colour"), std::string::npos);
  EXPECT_EQ(parse(R"({"elbow.L": "E"})").error().location, "/joints/elbow.L");
  EXPECT_EQ(parse(R"({"hips": 3})").error().location, "/joints/hips");
  EXPECT_EQ(parse(R"({"hips": ["a", 3]})").error().location, "/joints/hips/1");
  EXPECT_EQ(parse(R"({"hips": "A", "head": "a"})").error().location, "/joints");
  EXPECT_EQ(parse(R"([])").error().location, "/joints");
  EXPECT_EQ(
      parseNameProfile(R"({"rigforge": "name-profile", "version": 2, "name": "x", "joints": {}})", "x.json")
          .error()
          .code,
      ErrorCode::kUnsupported);
}

}  // namespace
}  // namespace rigforge
