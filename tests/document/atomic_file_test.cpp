#include "rigforge/document/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndReadsBack) {
  const std::string dir = testing::outputDir("atomic_write");
  const std::string path = dir + "/out.txt";
  ASSERT_TRUE(writeFileAtomically(path, "hello").ok());
  Result<std::string> text = readFileText(path);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(*text, "hello");
  ASSERT_TRUE(writeFileAtomically(path, "replaced").ok());
  EXPECT_EQ(*readFileText(path), "replaced");
  // Nothing but the output is left in the folder: the temporary file was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, FailureLeavesExistingFileAndNoTemporary) {
  const std::string dir = testing::outputDir("atomic_failure");
  const std::string missingFolder = dir + "/no/such/folder/out.txt";
  const Status status = writeFileAtomically(missingFolder, "data");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::kIo);
  EXPECT_EQ(status.error().file, missingFolder);

  const std::string folderAsTarget = dir + "/folder";
  fs::create_directories(folderAsTarget);
  EXPECT_FALSE(writeFileAtomically(folderAsTarget, "data").ok());
  EXPECT_TRUE(fs::is_directory(folderAsTarget));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, ReadErrorsNameTheFile) {
  Result<std::vector<std::uint8_t>> missing = readFileBytes("/nonexistent/file.bvh");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().toString().find("/nonexistent/file.bvh"), std::string::npos);
  EXPECT_FALSE(readFileBytes(testing::outputDir("atomic_read_folder")).ok());
}

TEST(AtomicFile, TemporariesOfKilledWritersAreRemovedAndThoseOfLiveOnesKept) {
  const fs::path folder = testing::outputDir("atomic_abandoned");
  const fs::path output = folder / "walk.glb";
  // A process id that no longer runs: a child that has exited and been waited for.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  waitpid(child, nullptr, 0);
  const fs::path abandoned = folder / (".walk.glb.tmp-" + std::to_string(child) + "-17");
  const fs::path live = folder / (".walk.glb.tmp-" + std::to_string(getpid()) + "-18");
  const fs::path other = folder / (".run.glb.tmp-" + std::to_string(child) + "-19");
  for (const fs::path& path : {abandoned, live, other}) std::ofstream(path) << "half";
  EXPECT_EQ(removeAbandonedTemporaries(output.string()), 1);
  EXPECT_FALSE(fs::exists(abandoned));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
}

}  // namespace
}  // namespace rigforge
