#include "rigforge/retarget/joint_indexing.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

// A straight vertical chain of `count` joints with the given bone lengths, joint indices from `first`.
struct StraightChain {
  Limb limb;
  std::vector<Vec3> positions;
  BodyFrame frame;

  StraightChain(std::vector<float> bones, int first = 0) {
    positions.assign(static_cast<size_t>(first), Vec3::Zero());
    Vec3 at = Vec3::Zero();
    positions.push_back(at);
    limb.joints.push_back(first);
    for (float bone : bones) {
      at += Vec3(0.0f, bone, 0.0f);
      positions.push_back(at);
      limb.joints.push_back(static_cast<int>(positions.size()) - 1);
    }
  }
  ChainGeometry geometry() const { return {&limb, positions, &frame}; }
};

TEST(JointIndexing, NamesRoundTrip) {
  for (JointIndexing mode : {JointIndexing::kArcLength, JointIndexing::kByIndex, JointIndexing::kNearest})
    EXPECT_EQ(parseJointIndexing(toString(mode)), mode);
  EXPECT_FALSE(parseJointIndexing("arc"));
}

TEST(JointIndexing, EqualChainsMapJointToJointInEveryMode) {
  const StraightChain source({0.1f, 0.2f, 0.3f});
  StraightChain target({0.2f, 0.4f, 0.6f}, 10);
  target.frame.height = 2.0f;  // twice the source: the same shape in normalized body space
  for (JointIndexing mode : {JointIndexing::kArcLength, JointIndexing::kByIndex, JointIndexing::kNearest}) {
    const std::vector<JointSample> samples = mapChainJoints(source.geometry(), target.geometry(), mode);
    ASSERT_EQ(samples.size(), 4u);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(samples[static_cast<size_t>(i)].a, i) << toString(mode);
      EXPECT_FLOAT_EQ(samples[static_cast<size_t>(i)].t, 0.0f);
    }
  }
}

TEST(JointIndexing, ArcLengthDistributesTwoSpineJointsOverFour) {
  const StraightChain source({0.3f});                 // 2 joints
  const StraightChain target({0.1f, 0.1f, 0.1f}, 5);  // 4 joints
  const std::vector<JointSample> samples =
      mapChainJoints(source.geometry(), target.geometry(), JointIndexing::kArcLength);
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[0].a, 0);
  EXPECT_NEAR(samples[1].t, 1.0f / 3.0f, 1e-5f);
  EXPECT_NEAR(samples[2].t, 2.0f / 3.0f, 1e-5f);
  EXPECT_EQ(samples[1].a, 0);
  EXPECT_EQ(samples[1].b, 1);
  EXPECT_EQ(samples[3].a, 1);
}

TEST(JointIndexing, AnchorsSkipAHipOffsetBone) {
  // Source leg: hip offset, thigh, shin, foot, toe (CMU); target: thigh, shin, foot, toe.
  const StraightChain source({0.1f, 0.45f, 0.45f, 0.12f});
  const StraightChain target({0.4f, 0.4f, 0.1f}, 20);
  const auto sourceCore = findTwoBoneCore(source.limb, source.positions);
  const auto targetCore = findTwoBoneCore(target.limb, target.positions);
  ASSERT_TRUE(sourceCore && targetCore);
  EXPECT_EQ(*sourceCore, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(*targetCore, (std::array<int, 3>{0, 1, 2}));
  std::vector<std::pair<int, int>> anchors;
  for (int i = 0; i < 3; ++i)
    anchors.emplace_back((*sourceCore)[static_cast<size_t>(i)], (*targetCore)[static_cast<size_t>(i)]);
  const std::vector<JointSample> samples =
      mapChainJoints(source.geometry(), target.geometry(), JointIndexing::kArcLength, anchors);
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[0].a, 1);  // thigh ← thigh, not the hip offset
  EXPECT_EQ(samples[1].a, 2);
  EXPECT_EQ(samples[2].a, 3);
  EXPECT_EQ(samples[3].a, 4);
}

TEST(JointIndexing, ExtraTargetJointsWithoutSourceBonesStayUnmatched) {
  const StraightChain source({0.4f, 0.4f});           // thigh, shin, foot
  const StraightChain target({0.1f, 0.4f, 0.4f}, 3);  // hip offset, thigh, shin, foot
  const std::vector<JointSample> samples = mapChainJoints(
      source.geometry(), target.geometry(), JointIndexing::kArcLength, {{0, 1}, {1, 2}, {2, 3}});
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_FALSE(samples[0].valid());
  EXPECT_EQ(samples[1].a, 0);
  EXPECT_EQ(samples[3].a, 2);
}

TEST(JointIndexing, ByIndexAndNearestPickOneJoint) {
  const StraightChain source({0.1f, 0.1f, 0.1f, 0.1f, 0.1f});  // 6 joints
  const StraightChain target({0.25f, 0.25f});                  // 3 joints
  const auto byIndex = mapChainJoints(source.geometry(), target.geometry(), JointIndexing::kByIndex);
  EXPECT_EQ(byIndex[1].a, 3);  // round(0.5 · 5) = 3 (2.5 rounds away from zero)
  EXPECT_EQ(byIndex[1].t, 0.0f);
  const auto nearest = mapChainJoints(source.geometry(), target.geometry(), JointIndexing::kNearest);
  EXPECT_TRUE(nearest[1].a == 2 || nearest[1].a == 3);  // 0.25 lies between the joints at 0.2 and 0.3
}

}  // namespace
}  // namespace rigforge
