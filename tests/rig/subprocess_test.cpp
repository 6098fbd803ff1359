#include "rigforge/rig/subprocess.hpp"

#include <gtest/gtest.h>

#include "rigforge/document/atomic_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

TEST(Subprocess, PassesArgumentsVerbatimAndCapturesStreams) {
  const std::string folder = testing::outputDir("subprocess_streams");
  SubprocessSpec spec;
  spec.arguments = {"sh", "-c", "printf '%s|' \"$@\"; echo oops >&2; exit 4", "sh", "a b", "$HOME", "it's"};
  spec.stdoutPath = folder + "/out.txt";
  spec.stderrPath = folder + "/err.txt";
  Result<SubprocessOutcome> outcome = runSubprocess(spec);
  ASSERT_TRUE(outcome) << outcome.error().toString();
  EXPECT_EQ(outcome->exitCode, 4);
  EXPECT_FALSE(outcome->timedOut);
  EXPECT_EQ(*readFileText(spec.stdoutPath), "a b|$HOME|it's|");
  EXPECT_EQ(*readFileText(spec.stderrPath), "oops\n");
}

TEST(Subprocess, RunsInTheWorkingFolder) {
  const std::string folder = testing::outputDir("subprocess_folder");
  SubprocessSpec spec;
  spec.arguments = {"sh", "-c", "pwd > here.txt"};
  spec.workingDirectory = folder;
  ASSERT_TRUE(runSubprocess(spec));
  Result<std::string> here = readFileText(folder + "/here.txt");
  ASSERT_TRUE(here);
  EXPECT_NE(here->find("subprocess_folder"), std::string::npos);
}

TEST(Subprocess, KillsTheWholeGroupAtTheTimeLimit) {
  SubprocessSpec spec;
  spec.arguments = {"sh", "-c", "sleep 30 & sleep 30"};
  spec.timeoutSeconds = 0.3;
  Result<SubprocessOutcome> outcome = runSubprocess(spec);
  ASSERT_TRUE(outcome);
  EXPECT_TRUE(outcome->timedOut);
  EXPECT_EQ(outcome->exitCode, 128 + 9);
}

TEST(Subprocess, RejectsMissingProgramsFoldersAndEmptyCommands) {
  SubprocessSpec missing;
  missing.arguments = {"rigforge-no-such-program"};
  Result<SubprocessOutcome> outcome = runSubprocess(missing);
  ASSERT_FALSE(outcome);
  EXPECT_NE(outcome.error().message.find("rigforge-no-such-program"), std::string::npos);
  SubprocessSpec folder;
  folder.arguments = {"true"};
  folder.workingDirectory = "/nonexistent/folder";
  EXPECT_FALSE(runSubprocess(folder));
  EXPECT_FALSE(runSubprocess(SubprocessSpec{}));
}

}  // namespace
}  // namespace rigforge
