#include "rigforge/core/humanoid_joint.hpp"

#include <gtest/gtest.h>

#include <string>

#include "rigforge/armature/canonical_joint.hpp"
#include "rigforge/armature/name_profile.hpp"

namespace rigforge {
namespace {

TEST(HumanoidJoint, EveryFittedJointIsTheCanonicalJointTheMixamoProfileNamesIt) {
  const NameProfile* mixamo = findNameProfile("mixamo");
  ASSERT_NE(mixamo, nullptr);
  for (int i = 0; i < kHumanoidJointCount; ++i) {
    const HumanoidJoint joint = static_cast<HumanoidJoint>(i);
    const std::string name(humanoidJointName(joint));
    EXPECT_EQ(mixamo->find(name), canonicalJointOf(joint)) << name;
  }
}

TEST(HumanoidJoint, ParentsFollowTheCanonicalLimbs) {
  for (int i = 1; i < kHumanoidJointCount; ++i) {
    const HumanoidJoint joint = static_cast<HumanoidJoint>(i);
    const HumanoidJoint parent = humanoidJointParent(joint);
    ASSERT_LT(static_cast<int>(parent), i) << humanoidJointName(joint);
    const LimbLabel own = limbLabelOf(canonicalJointOf(joint));
    const LimbLabel above = limbLabelOf(canonicalJointOf(parent));
    const bool limbRoot = own != above;
    EXPECT_TRUE(!limbRoot || limbLabelOf(canonicalJointOf(parent)) == LimbLabel::kSpine ||
                own == LimbLabel::kSpine)
        << humanoidJointName(joint) << " hangs from " << humanoidJointName(parent);
  }
  EXPECT_EQ(humanoidJointParent(HumanoidJoint::kHips), HumanoidJoint::kCount);
}

TEST(CanonicalJoint, TextFormsRoundTrip) {
  for (int i = 0; i < kCanonicalJointCount; ++i) {
    const CanonicalJoint joint = static_cast<CanonicalJoint>(i);
    EXPECT_EQ(parseCanonicalJoint(toString(joint)), joint) << toString(joint);
  }
  EXPECT_EQ(parseCanonicalJoint("UpperArm.L"), std::nullopt);
}

}  // namespace
}  // namespace rigforge
