#include "rigforge/core/progress.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rigforge {
namespace {

TEST(Progress, AnEmptyCallbackNeverCancels) {
  EXPECT_TRUE(reportProgress({}, 0.5f, "solving"));
  EXPECT_FALSE(progressRange({}, 0.2f, 0.7f)) << "a step under no callback reports nothing either";
}

TEST(Progress, ReportsClampedFractionsAndPassesTheAnswerBack) {
  std::vector<float> fractions;
  std::string stage;
  bool goOn = true;
  const ProgressCallback progress = [&](float fraction, std::string_view name) {
    fractions.push_back(fraction);
    stage = name;
    return goOn;
  };
  EXPECT_TRUE(reportProgress(progress, -0.5f, "preparing"));
  EXPECT_TRUE(reportProgress(progress, 1.5f, "baking"));
  goOn = false;
  EXPECT_FALSE(reportProgress(progress, 0.5f, "baking"));
  EXPECT_EQ(fractions, (std::vector<float>{0.0f, 1.0f, 0.5f}));
  EXPECT_EQ(stage, "baking");
}

TEST(Progress, ARangeMapsAStepsOwnFractionsIntoTheJobs) {
  std::vector<float> fractions;
  const ProgressCallback progress = [&](float fraction, std::string_view) {
    fractions.push_back(fraction);
    return fraction < 0.6f;
  };
  const ProgressCallback step = progressRange(progress, 0.2f, 0.7f);
  ASSERT_TRUE(step);
  EXPECT_TRUE(reportProgress(step, 0.0f, "weights"));
  EXPECT_TRUE(reportProgress(step, 0.5f, "weights"));
  EXPECT_FALSE(reportProgress(step, 1.0f, "weights")) << "the job's answer reaches the step";
  EXPECT_TRUE(reportProgress(progressRange(step, 0.5f, 1.0f), 0.0f, "weights")) << "ranges nest";
  ASSERT_EQ(fractions.size(), 4u);
  EXPECT_FLOAT_EQ(fractions[0], 0.2f);
  EXPECT_FLOAT_EQ(fractions[1], 0.45f);
  EXPECT_FLOAT_EQ(fractions[2], 0.7f);
  EXPECT_FLOAT_EQ(fractions[3], 0.45f);
}

TEST(Progress, ACancelledCallIsAnErrorOfItsOwnKind) {
  const Error error = cancelledError("solving");
  EXPECT_EQ(error.code, ErrorCode::kCancelled);
  EXPECT_NE(error.message.find("solving"), std::string::npos);
}

}  // namespace
}  // namespace rigforge
