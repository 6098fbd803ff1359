#include "rigforge/armature/chain_extraction.hpp"

#include <gtest/gtest.h>

#include "support/humanoid_skeleton.hpp"

namespace rigforge {
namespace {

// Every limb is a parent→child chain and every chain joint belongs to exactly one limb.
void expectWellFormed(const Skeleton& skeleton, const LimbSet& set) {
  std::vector<int> owner(static_cast<size_t>(skeleton.jointCount()), -1);
  for (size_t l = 0; l < set.limbs.size(); ++l) {
    const Limb& limb = set.limbs[l];
    ASSERT_FALSE(limb.joints.empty());
    for (size_t k = 1; k < limb.joints.size(); ++k) {
      EXPECT_EQ(skeleton.parents[static_cast<size_t>(limb.joints[k])], limb.joints[k - 1]) << limb.name;
    }
    for (int joint : limb.joints) {
      EXPECT_EQ(owner[static_cast<size_t>(joint)], -1);
      owner[static_cast<size_t>(joint)] = static_cast<int>(l);
    }
    if (limb.parentLimb >= 0) {
      EXPECT_EQ(set.limbOfJoint[static_cast<size_t>(skeleton.parents[static_cast<size_t>(limb.root())])],
                limb.parentLimb);
    }
  }
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    EXPECT_EQ(owner[static_cast<size_t>(j)] >= 0, set.roles[static_cast<size_t>(j)] == JointRole::kChain)
        << skeleton.jointNames[static_cast<size_t>(j)];
    EXPECT_EQ(owner[static_cast<size_t>(j)], set.limbOfJoint[static_cast<size_t>(j)]);
  }
}

const Limb* limbStartingAt(const Skeleton& skeleton, const LimbSet& set, const std::string& name) {
  const int joint = skeleton.findJoint(name);
  for (const Limb& limb : set.limbs) {
    if (limb.root() == joint) return &limb;
  }
  return nullptr;
}

std::vector<std::string> namesOf(const Skeleton& skeleton, const Limb& limb) {
  std::vector<std::string> names;
  for (int joint : limb.joints) names.push_back(skeleton.jointNames[static_cast<size_t>(joint)]);
  return names;
}

TEST(ChainExtraction, HumanoidChainsWithRootSegmentAndEndSites) {
  const Skeleton skeleton = testing::makeHumanoid({});
  const LimbSet set = extractLimbs(skeleton);
  expectWellFormed(skeleton, set);
  // Root segment, 2 legs, spine, neck, 2 arms, 10 fingers.
  EXPECT_EQ(set.limbs.size(), 17u);
  EXPECT_EQ(namesOf(skeleton, set.limbs[0]), std::vector<std::string>{"mixamorig:Hips"});
  const Limb* leg = limbStartingAt(skeleton, set, "mixamorig:LeftUpLeg");
  ASSERT_NE(leg, nullptr);
  EXPECT_EQ(leg->jointCount(), 4);
  EXPECT_EQ(skeleton.jointNames[static_cast<size_t>(leg->tip)], "mixamorig:LeftToe_End");
  EXPECT_EQ(set.roles[static_cast<size_t>(skeleton.findJoint("mixamorig:HeadTop_End"))], JointRole::kEndSite);

  ChainExtractionOptions withEnds;
  withEnds.endSitesInChains = true;
  const LimbSet ends = extractLimbs(skeleton, {}, withEnds);
  expectWellFormed(skeleton, ends);
  EXPECT_EQ(limbStartingAt(skeleton, ends, "mixamorig:LeftUpLeg")->jointCount(), 5);
}

// A leg with a pole bone and a twist bone at the knee, an IK target under the root and a facial rig.
Skeleton riggedLeg() {
  Skeleton s;
  const int root = s.addJoint("$dummy_root", kNoParent);
  const int hips = s.addJoint("Hips", root, Transform{Vec3(0, 1, 0)});
  s.addJoint("Foot_IK_ctrl", root, Transform{Vec3(0.1f, 0, 0)});
  const int thigh = s.addJoint("Thigh_L", hips, Transform{Vec3(0.1f, -0.05f, 0)});
  const int knee = s.addJoint("Knee_L", thigh, Transform{Vec3(0, -0.45f, 0)});
  s.addJoint("KneePole_L", knee, Transform{Vec3(0, 0, 0.3f)});
  s.addJoint("ShinTwist_L", knee, Transform{Vec3(0, -0.2f, 0)});
  const int ankle = s.addJoint("Ankle_L", knee, Transform{Vec3(0, -0.42f, 0)});
  s.addJoint("Toe_L", ankle, Transform{Vec3(0, -0.05f, 0.12f)});
  const int spine = s.addJoint("Spine", hips, Transform{Vec3(0, 0.2f, 0)});
  const int head = s.addJoint("Head", spine, Transform{Vec3(0, 0.5f, 0)});
  s.addJoint("Jaw", head, Transform{Vec3(0, 0, 0.05f)});
  s.addJoint("Eye_L", head, Transform{Vec3(0.03f, 0.05f, 0.08f)});
  s.addJoint("Eye_R", head, Transform{Vec3(-0.03f, 0.05f, 0.08f)});
  const int pony = s.addJoint("Ponytail1", head, Transform{Vec3(0, 0.1f, -0.1f)});
  s.addJoint("Ponytail2", pony, Transform{Vec3(0, -0.1f, -0.05f)});
  return s;
}

TEST(ChainExtraction, HelpersAndStubsAreSetAsideWithoutSplittingLimbs) {
  const Skeleton skeleton = riggedLeg();
  const LimbSet set = extractLimbs(skeleton);
  expectWellFormed(skeleton, set);
  const auto role = [&](const char* name) {
    return set.roles[static_cast<size_t>(skeleton.findJoint(name))];
  };
  EXPECT_EQ(role("KneePole_L"), JointRole::kHelper);
  EXPECT_EQ(role("ShinTwist_L"), JointRole::kHelper);
  EXPECT_EQ(role("Foot_IK_ctrl"), JointRole::kHelper);
  EXPECT_EQ(role("$dummy_root"), JointRole::kChain);  // no usage evidence: only names decide
  EXPECT_EQ(role("Jaw"), JointRole::kStub);
  EXPECT_EQ(role("Eye_L"), JointRole::kStub);
  const Limb* leg = limbStartingAt(skeleton, set, "Thigh_L");
  ASSERT_NE(leg, nullptr);
  EXPECT_EQ(namesOf(skeleton, *leg), (std::vector<std::string>{"Thigh_L", "Knee_L", "Ankle_L", "Toe_L"}));
  // The face ends the spine chain at the head; the ponytail is a limb of its own.
  const Limb* spine = limbStartingAt(skeleton, set, "Spine");
  ASSERT_NE(spine, nullptr);
  EXPECT_EQ(namesOf(skeleton, *spine), (std::vector<std::string>{"Spine", "Head"}));
  ASSERT_NE(limbStartingAt(skeleton, set, "Ponytail1"), nullptr);

  ChainExtractionOptions thesis;
  thesis.keepHelpers = true;
  thesis.keepStubs = true;
  const LimbSet split = extractLimbs(skeleton, {}, thesis);
  expectWellFormed(skeleton, split);
  // As in the thesis's Figure 3.7: the leg now ends at the knee.
  EXPECT_EQ(namesOf(skeleton, *limbStartingAt(skeleton, split, "Thigh_L")),
            (std::vector<std::string>{"Thigh_L", "Knee_L"}));
  EXPECT_NE(limbStartingAt(skeleton, split, "Jaw"), nullptr);
}

TEST(ChainExtraction, UsageSetsAsideUnskinnedStillBonesButKeepsKeyJoints) {
  const Skeleton skeleton = riggedLeg();
  JointUsage usage;
  usage.hasSkin = true;
  usage.skinned.assign(static_cast<size_t>(skeleton.jointCount()), true);
  usage.animated.assign(static_cast<size_t>(skeleton.jointCount()), false);
  const auto unskin = [&](const char* name) {
    usage.skinned[static_cast<size_t>(skeleton.findJoint(name))] = false;
  };
  unskin("$dummy_root");
  unskin("Ponytail1");
  unskin("Ponytail2");
  unskin("Ankle_L");  // a key joint: stays
  unskin("Toe_L");
  const LimbSet set = extractLimbs(skeleton, usage);
  expectWellFormed(skeleton, set);
  const auto role = [&](const char* name) {
    return set.roles[static_cast<size_t>(skeleton.findJoint(name))];
  };
  EXPECT_EQ(role("$dummy_root"), JointRole::kRootHelper);
  EXPECT_EQ(role("Ponytail1"), JointRole::kHelper);
  EXPECT_EQ(role("Toe_L"), JointRole::kHelper);
  EXPECT_EQ(role("Ankle_L"), JointRole::kChain);
  EXPECT_EQ(set.limbs[0].name, "Hips");
  EXPECT_EQ(set.limbs[0].parentLimb, -1);
  EXPECT_EQ(namesOf(skeleton, *limbStartingAt(skeleton, set, "Thigh_L")),
            (std::vector<std::string>{"Thigh_L", "Knee_L", "Ankle_L"}));
  // Animation alone keeps a bone.
  usage.animated[static_cast<size_t>(skeleton.findJoint("Toe_L"))] = true;
  EXPECT_EQ(extractLimbs(skeleton, usage).roles[static_cast<size_t>(skeleton.findJoint("Toe_L"))],
            JointRole::kChain);
}

TEST(ChainExtraction, SeveralRootsAndDeepChainsWithoutRecursion) {
  Skeleton skeleton;
  int parent = skeleton.addJoint("a0", kNoParent);
  for (int i = 1; i < 20000; ++i)
    parent = skeleton.addJoint("a" + std::to_string(i), parent, Transform{Vec3(0, 0.001f, 0)});
  skeleton.addJoint("prop", kNoParent);
  const LimbSet set = extractLimbs(skeleton);
  ASSERT_EQ(set.limbs.size(), 2u);
  EXPECT_EQ(set.limbs[0].jointCount(), 20000);
  EXPECT_EQ(set.limbs[1].name, "prop");
}

}  // namespace
}  // namespace rigforge
