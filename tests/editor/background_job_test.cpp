#include "rigforge/editor/background_job.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

namespace rigforge::editor {
namespace {

using namespace std::chrono_literals;

// Polls `condition` every millisecond for up to 10 s; true once it holds.
template <typename Condition>
bool jobEventually(Condition condition) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// A long call as the library makes them: reports every millisecond until cancelled, for at most 60 s.
Result<int> jobLoopUntilCancelled(const ProgressCallback& progress) {
  const auto started = std::chrono::steady_clock::now();
  for (int step = 0; std::chrono::steady_clock::now() - started < 60s; ++step) {
    if (!reportProgress(progress, 0.001f * static_cast<float>(step % 1000), "looping"))
      return cancelledError("looping");
    std::this_thread::sleep_for(1ms);
  }
  return 0;
}

TEST(BackgroundJob, RunsReportsAndHandsOverItsResultOnce) {
  BackgroundJob<int> job("Rigging HUMAN.blend", [](const ProgressCallback& progress) -> Result<int> {
    if (!reportProgress(progress, 0.5f, "fitting the skeleton"))
      return cancelledError("fitting the skeleton");
    if (!reportProgress(progress, 1.0f, "writing the rig")) return cancelledError("writing the rig");
    return 42;
  });
  EXPECT_EQ(job.label(), "Rigging HUMAN.blend");
  job.wait();
  EXPECT_TRUE(job.finished());
  EXPECT_FALSE(job.cancelRequested());
  EXPECT_FLOAT_EQ(job.fraction(), 1.0f);
  EXPECT_EQ(job.stage(), "writing the rig");
  std::optional<Result<int>> result = job.takeResult();
  ASSERT_TRUE(result.has_value());
  ASSERT_TRUE(result->ok()) << result->error().toString();
  EXPECT_EQ(result->value(), 42);
  EXPECT_FALSE(job.takeResult().has_value()) << "taken once";
}

TEST(BackgroundJob, ProgressIsReadableWhileItRuns) {
  std::atomic<bool> release{false};
  BackgroundJob<int> job("Retargeting 01_01.bvh", [&](const ProgressCallback& progress) -> Result<int> {
    if (!reportProgress(progress, 0.25f, "imitating")) return cancelledError("imitating");
    while (!release.load()) std::this_thread::sleep_for(1ms);
    return 1;
  });
  ASSERT_TRUE(jobEventually([&] { return job.fraction() == 0.25f; }));
  EXPECT_EQ(job.stage(), "imitating");
  EXPECT_FALSE(job.finished());
  EXPECT_FALSE(job.takeResult().has_value()) << "nothing to take while running";
  release = true;
  job.wait();
  std::optional<Result<int>> result = job.takeResult();
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(result->ok());
}

TEST(BackgroundJob, CancelStopsALongJobPromptly) {
  BackgroundJob<int> job("Weights", jobLoopUntilCancelled);
  ASSERT_TRUE(jobEventually([&] { return job.stage() == "looping"; }));
  const auto cancelled = std::chrono::steady_clock::now();
  job.cancel();
  EXPECT_TRUE(job.cancelRequested());
  ASSERT_TRUE(jobEventually([&] { return job.finished(); }));
  EXPECT_LT(std::chrono::steady_clock::now() - cancelled, 1s);
  std::optional<Result<int>> result = job.takeResult();
  ASSERT_TRUE(result.has_value());
  ASSERT_FALSE(result->ok());
  EXPECT_EQ(result->error().code, ErrorCode::kCancelled);
}

TEST(BackgroundJob, DestroyingARunningJobCancelsAndJoins) {
  auto returned = std::make_shared<std::atomic<bool>>(false);
  auto job = std::make_unique<BackgroundJob<int>>("Weights", [returned](const ProgressCallback& progress) {
    Result<int> result = jobLoopUntilCancelled(progress);
    returned->store(true);
    return result;
  });
  ASSERT_TRUE(jobEventually([&] { return job->stage() == "looping"; }));
  EXPECT_FALSE(returned->load());
  const auto destroyed = std::chrono::steady_clock::now();
  job.reset();
  EXPECT_TRUE(returned->load()) << "the function returned before the job was gone";
  EXPECT_LT(std::chrono::steady_clock::now() - destroyed, 1s);
}

TEST(BackgroundJob, AnErrorResultPassesThrough) {
  BackgroundJob<int> job("Opening walk.bvh", [](const ProgressCallback&) -> Result<int> {
    return makeError(ErrorCode::kParse, "expected 96 channel values, found 95", "walk.bvh", "812");
  });
  job.wait();
  std::optional<Result<int>> result = job.takeResult();
  ASSERT_TRUE(result.has_value());
  ASSERT_FALSE(result->ok());
  EXPECT_EQ(result->error().code, ErrorCode::kParse);
  EXPECT_EQ(result->error().toString(), "walk.bvh:812: expected 96 channel values, found 95");
  EXPECT_FLOAT_EQ(job.fraction(), 0.0f) << "nothing reported";
  EXPECT_EQ(job.stage(), "");
}

}  // namespace
}  // namespace rigforge::editor
