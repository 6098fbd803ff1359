#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rigforge/io/character_file.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// Every report a progress callback heard.
struct ProgressLog {
  std::vector<float> fractions;
  std::vector<std::string> stages;
};

// CMU 01_01 (2752 frames) retargeted onto a Mixamo-like target, with `progress` in the options.
Result<CharacterRetarget> retargetWalk(const ProgressCallback& progress) {
  static const Character source = loadCharacter(testing::modelPath("BVH/01_01.bvh")).value();
  static const Character target = [] {
    Character character;
    character.skeletons.push_back(testing::makeHumanoid());
    return character;
  }();
  static const RetargetSide targetSide = prepareRetargetSide(target, 0, nullptr, {}, "target").value();
  CharacterRetargetOptions options;
  options.retarget.bake.recordPoses = true;  // the positions compared below
  options.progress = progress;
  return retargetCharacter(source, 0, target, targetSide, options);
}

TEST(RetargetProgress, RisesThroughEveryStageToOne) {
  ProgressLog log;
  Result<CharacterRetarget> result = retargetWalk([&](float fraction, std::string_view stage) {
    log.fractions.push_back(fraction);
    log.stages.emplace_back(stage);
    return true;
  });
  ASSERT_TRUE(result.ok()) << result.error().toString();
  EXPECT_EQ(result->record.frames, 2752);
  ASSERT_GT(log.fractions.size(), 40u) << "every 64 frames of each pass";
  EXPECT_LT(log.fractions.size(), 400u) << "not per frame";
  for (size_t i = 1; i < log.fractions.size(); ++i)
    EXPECT_GE(log.fractions[i], log.fractions[i - 1]) << "report " << i << " (" << log.stages[i] << ")";
  EXPECT_FLOAT_EQ(log.fractions.front(), 0.0f);
  EXPECT_FLOAT_EQ(log.fractions.back(), 1.0f);
  const std::set<std::string> stages(log.stages.begin(), log.stages.end());
  for (const char* stage : {"preparing", "imitating", "contacts", "solving", "baking"})
    EXPECT_TRUE(stages.count(stage)) << stage;
}

// 30 % falls in the preparation (up to 50 %), 70 % in the run's IK solve.
TEST(RetargetProgress, ACallbackReturningFalseCancelsAtOnce) {
  int fullRun = 0;
  ASSERT_TRUE(retargetWalk([&](float, std::string_view) { return ++fullRun > 0; }).ok());
  for (const auto& [cut, stage] : {std::pair{0.3f, "preparing"}, std::pair{0.7f, "solving"}}) {
    const float threshold = cut;  // a plain variable: clang 14 cannot capture a structured binding
    int calls = 0;
    int callsWhenCancelled = 0;
    std::string cancelledStage;
    Result<CharacterRetarget> result = retargetWalk([&](float fraction, std::string_view name) {
      ++calls;
      if (fraction < threshold) return true;
      if (callsWhenCancelled == 0) {
        callsWhenCancelled = calls;
        cancelledStage = name;
      }
      return false;
    });
    ASSERT_FALSE(result.ok()) << threshold;
    EXPECT_EQ(result.error().code, ErrorCode::kCancelled);
    EXPECT_EQ(cancelledStage, stage) << threshold;
    EXPECT_NE(result.error().message.find(stage), std::string::npos) << result.error().message;
    EXPECT_GT(callsWhenCancelled, 1);
    EXPECT_EQ(calls, callsWhenCancelled) << "the call stops at the first false";
    EXPECT_LT(calls, fullRun) << "without finishing";
  }
}

TEST(RetargetProgress, TheRetargetersRunReportsOnItsOwn) {
  int calls = 0;
  float last = -1.0f;
  Result<CharacterRetarget> first = retargetWalk({});
  ASSERT_TRUE(first.ok()) << first.error().toString();
  const Character source = loadCharacter(testing::modelPath("BVH/01_01.bvh")).value();
  Result<RetargetResult> run =
      first->retargeter.run(source.clips[0], 0, [&](float fraction, std::string_view) {
        ++calls;
        EXPECT_GE(fraction, last);
        last = fraction;
        return true;
      });
  ASSERT_TRUE(run.ok()) << run.error().toString();
  EXPECT_GT(calls, 40);
  EXPECT_FLOAT_EQ(last, 1.0f);
  EXPECT_TRUE(run->record.finalPositions == first->record.finalPositions) << "progress changes nothing";
}

}  // namespace
}  // namespace rigforge
