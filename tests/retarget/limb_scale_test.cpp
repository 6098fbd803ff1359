#include <gtest/gtest.h>

#include "rigforge/io/character_file.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// The first second of CMU 01_01 onto the Mixamo-like test humanoid with `options`.
CharacterRetarget limbScaleRun(const RetargetOptions& options) {
  static const Character source = [] {
    Character walk = loadCharacter(testing::modelPath("BVH/01_01.bvh")).value();
    for (JointTracks& tracks : walk.clips[0].tracks) {
      while (!tracks.rotation.times.empty() && tracks.rotation.times.back() > 1.0f) {
        tracks.rotation.times.pop_back();
        tracks.rotation.values.pop_back();
      }
      while (!tracks.translation.times.empty() && tracks.translation.times.back() > 1.0f) {
        tracks.translation.times.pop_back();
        tracks.translation.values.pop_back();
      }
    }
    return walk;
  }();
  static const Character target = [] {
    Character character;
    character.skeletons.push_back(testing::makeHumanoid());
    return character;
  }();
  static const RetargetSide side = prepareRetargetSide(target, 0, nullptr, {}, "target").value();
  CharacterRetargetOptions characterOptions;
  characterOptions.retarget = options;
  return retargetCharacter(source, 0, target, side, characterOptions).value();
}

int limbScaleChain(const Retargeter& retargeter, LimbLabel label) {
  for (size_t c = 0; c < retargeter.chains().size(); ++c) {
    if (retargeter.chains()[c].label == label) return static_cast<int>(c);
  }
  return -1;
}

TEST(LimbScale, APerChainScaleMovesOnlyThatChainsGoals) {
  RetargetOptions scaled;
  RetargetOptions copied;
  copied.limbScaleByLabel = {{LimbLabel::kArmL, 0.0f}};
  EXPECT_FLOAT_EQ(copied.limbScaleOf(LimbLabel::kArmL), 0.0f);
  EXPECT_FLOAT_EQ(copied.limbScaleOf(LimbLabel::kArmR), 1.0f);
  const CharacterRetarget a = limbScaleRun(scaled);
  const CharacterRetarget b = limbScaleRun(copied);
  const int left = limbScaleChain(a.retargeter, LimbLabel::kArmL);
  const int right = limbScaleChain(a.retargeter, LimbLabel::kArmR);
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  const RetargetChain& arm = a.retargeter.chains()[static_cast<size_t>(left)];
  ASSERT_GT(std::abs(arm.targetLength / arm.sourceLength - 1.0f), 0.05f) << "the arms must differ in length";
  const size_t chains = a.retargeter.chains().size();
  float leftMoved = 0.0f;
  float rightMoved = 0.0f;
  for (int f = 0; f < a.record.frames; ++f) {
    const size_t at = static_cast<size_t>(f) * chains;
    leftMoved =
        std::max(leftMoved, (a.record.freeTargets[at + left] - b.record.freeTargets[at + left]).norm());
    rightMoved =
        std::max(rightMoved, (a.record.freeTargets[at + right] - b.record.freeTargets[at + right]).norm());
  }
  EXPECT_GT(leftMoved, 0.01f);
  EXPECT_LT(rightMoved, 1e-6f);
}

}  // namespace
}  // namespace rigforge
