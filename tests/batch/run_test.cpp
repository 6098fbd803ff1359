#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/batch/batch_run.hpp"
#include "rigforge/batch/batch_status.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "support/gltf_validator.hpp"
#include "support/skinned_humanoid.hpp"
#include "support/test_paths.hpp"

extern char** environ;

namespace rigforge {
namespace {

namespace fs = std::filesystem;

constexpr int kMotions = 12;
constexpr int kMotionFrames = 40;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// The mesh of a generated humanoid as OBJ text: a static scan to rig.
std::string objOf(const SyntheticHumanoid& humanoid) {
  std::ostringstream obj;
  for (const Vec3& p : humanoid.mesh.positions) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (size_t t = 0; t < humanoid.mesh.indices.size(); t += 3) {
    obj << "f " << humanoid.mesh.indices[t] + 1 << " " << humanoid.mesh.indices[t + 1] + 1 << " "
        << humanoid.mesh.indices[t + 2] + 1 << "\n";
  }
  return obj.str();
}

// CMU 01_01 cut into `kMotions` BVH files of `kMotionFrames` frames each (the header kept, the frames after
// it taken from further and further into the walk).
void writeMotions(const fs::path& folder) {
  const std::string bvh = readText(testing::modelPath("BVH/01_01.bvh"));
  const size_t motion = bvh.find("MOTION");
  std::istringstream lines(bvh.substr(motion));
  std::string line;
  std::getline(lines, line);  // MOTION
  std::getline(lines, line);  // Frames:
  std::string frameTime;
  std::getline(lines, frameTime);
  std::vector<std::string> frames;
  while (std::getline(lines, line)) {
    if (!line.empty()) frames.push_back(line);
  }
  ASSERT_GE(frames.size(), static_cast<size_t>(kMotions * kMotionFrames * 4));
  for (int m = 0; m < kMotions; ++m) {
    std::ostringstream cut;
    cut << bvh.substr(0, motion) << "MOTION\nFrames: " << kMotionFrames << "\n" << frameTime << "\n";
    for (int f = 0; f < kMotionFrames; ++f)
      cut << frames[static_cast<size_t>(m * kMotionFrames * 4 + f)] << "\n";
    char name[32];
    std::snprintf(name, sizeof name, "walk-%02d.bvh", m);
    writeText(folder / name, cut.str());
  }
}

// The inputs of the batch: three humanoid scans and one file that is not a mesh, twelve short walks and one
// character rigged already.
fs::path writeInputs(const fs::path& base) {
  const fs::path folder = base / "inputs";
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    Result<SyntheticHumanoid> humanoid = generateHumanoid(randomHumanoidParams(seed, 0.02f));
    EXPECT_TRUE(humanoid.ok());
    if (humanoid.ok())
      writeText(folder / "scans" / ("scan-" + std::to_string(seed) + ".obj"), objOf(*humanoid));
  }
  writeText(folder / "scans" / "scan-broken.obj", "this is not a mesh\nv 1 2\nf 7 8 9\n");
  writeMotions(folder / "motions");
  const Character skinned = testing::skinnedSyntheticHumanoid(randomHumanoidParams(5, 0.02f));
  EXPECT_TRUE(saveCharacter(skinned, (folder / "rigged-5.glb").string()).ok());
  return folder;
}

// A manifest over those inputs writing under `root`: 4 rig jobs and 12 × 5 retargets (64 jobs; the broken
// scan fails, and so do the 12 retargets onto it).
fs::path writeManifest(const fs::path& inputs, const fs::path& root, const std::string& retargetExtra = "") {
  const std::string manifest = R"({"rigforge": "batch", "version": 1, "name": "library",
    "jobs": [
      {"name": "scans", "rig": {"meshes": [")" +
                               (inputs / "scans/*.obj").string() +
                               R"("], "output": "rigged/{mesh}.glb", "weights": "nearest"}},
      {"name": "walks", "retarget": {"motions": [")" +
                               (inputs / "motions/*.bvh").string() +
                               R"("], "characters": [{"outputsOf": "scans"}, ")" +
                               (inputs / "rigged-5.glb").string() +
                               R"("], "output": "out/{character}/{motion}.glb")" + retargetExtra + R"(}}]})";
  writeText(root / "library.json", manifest);
  return root / "library.json";
}

BatchPlan planOf(const fs::path& manifest) {
  Result<BatchPlan> plan = loadBatch(manifest.string());
  EXPECT_TRUE(plan.ok()) << plan.error().toString();
  return plan ? *plan : BatchPlan{};
}

// Every output file under `root/rigged` and `root/out`, relative to root, with its bytes.
std::map<std::string, std::string> outputsUnder(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const char* part : {"rigged", "out"}) {
    if (!fs::exists(root / part)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / part)) {
      if (entry.is_regular_file() && entry.path().extension() == ".glb")
        files[fs::relative(entry.path(), root).string()] = readText(entry.path());
    }
  }
  return files;
}

int lineCount(const fs::path& path) {
  std::ifstream in(path);
  int count = 0;
  for (std::string line; std::getline(in, line);) ++count;
  return count;
}

// Starts the CLI on the manifest, kills it (SIGKILL) once its log holds `killAfter` lines, and returns
// whether it was still running then.
bool runCliAndKill(const fs::path& manifest, const fs::path& log, int killAfter) {
  const std::string cli = RIGFORGE_CLI_EXE;
  std::vector<std::string> arguments = {cli, "batch", manifest.string(), "--jobs", "1"};
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(spawned, 0);
  if (spawned != 0) return false;
  bool running = true;
  for (int waited = 0; waited < 6000; ++waited) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      running = false;
      break;
    }
    if (lineCount(log) >= killAfter) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (running) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  return running;
}

TEST(BatchRun, SixtyFourJobsRunSkipWhatIsDoneAndResumeAfterAKillWithTheSameOutputs) {
  const fs::path base = testing::outputDir("BatchRun");
  const fs::path inputs = writeInputs(base);
  const fs::path reference = base / "reference";
  const fs::path killed = base / "killed";
  const BatchPlan plan = planOf(writeManifest(inputs, reference));
  ASSERT_EQ(plan.jobs.size(), 64u);
  ASSERT_EQ(plan.stages, 2);

  // A whole run: every good job done, the broken scan and the retargets onto it reported.
  BatchRunOptions options;
  options.jobs = 2;
  Result<BatchRunSummary> first = runBatch(plan, options);
  ASSERT_TRUE(first.ok()) << first.error().toString();
  EXPECT_EQ(first->done, 51);
  EXPECT_EQ(first->failed, 13);
  for (const BatchJobResult& result : first->results) {
    const BatchJob& job = plan.jobs[static_cast<size_t>(result.job)];
    const bool broken = job.input.find("scan-broken") != std::string::npos ||
                        job.character.find("scan-broken") != std::string::npos;
    EXPECT_EQ(result.state == BatchJobState::kFailed, broken) << job.name << ": " << result.error;
    if (broken) {
      EXPECT_NE(result.error.find("scan-broken"), std::string::npos) << result.error;
    }
  }
  const std::map<std::string, std::string> made = outputsUnder(reference);
  ASSERT_EQ(made.size(), 51u);
  std::vector<std::string> glbs;
  for (const auto& [path, bytes] : made) {
    glbs.push_back((reference / path).string());
    Result<Character> loaded = loadCharacter(glbs.back());
    ASSERT_TRUE(loaded.ok()) << path;
    EXPECT_EQ(loaded->skins.size(), 1u) << path;
    if (path.rfind("out/", 0) == 0) {
      ASSERT_EQ(loaded->clips.size(), 1u) << path;
      EXPECT_NEAR(loaded->clips[0].duration(), (kMotionFrames - 1) / 120.0, 1e-3) << path;
    }
  }
  EXPECT_TRUE(testing::passesGltfValidator(glbs));
  // The log has one line per job, each with its state.
  const fs::path log = reference / "library.batch" / "log.jsonl";
  EXPECT_EQ(lineCount(log), 64);

  // A second run skips everything done and tries the failures again.
  const auto stamp = fs::last_write_time(reference / "out/rigged-5/walk-00.glb");
  Result<BatchRunSummary> second = runBatch(plan, options);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->skipped, 51);
  EXPECT_EQ(second->failed, 13);
  EXPECT_EQ(second->done, 0);
  EXPECT_EQ(fs::last_write_time(reference / "out/rigged-5/walk-00.glb"), stamp);
  Result<BatchStatusReport> status = batchStatus(plan);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ(status->done, 51);
  EXPECT_EQ(status->failed, 13);

  // The CLI killed part-way (it writes one line per finished job), then resumed: the same outputs, byte for
  // byte, and nothing half-written in between.
  const BatchPlan killedPlan = planOf(writeManifest(inputs, killed));
  const fs::path killedLog = killed / "library.batch" / "log.jsonl";
  EXPECT_TRUE(runCliAndKill(killed / "library.json", killedLog, 20)) << "the run ended before it was killed";
  Result<BatchStatusReport> partial = batchStatus(killedPlan);
  ASSERT_TRUE(partial.ok());
  EXPECT_GT(partial->missing, 0);
  EXPECT_GE(partial->done, 10);
  // What the kill left is whole: every output loads (a temporary file of the job in flight may remain).
  for (const auto& [path, bytes] : outputsUnder(killed))
    EXPECT_TRUE(loadCharacter((killed / path).string()).ok()) << path;
  Result<BatchRunSummary> resumed = runBatch(killedPlan, options);
  ASSERT_TRUE(resumed.ok());
  for (const auto& entry : fs::recursive_directory_iterator(killed)) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << "left behind: " << entry.path();
  }
  EXPECT_EQ(resumed->skipped + resumed->done, 51);
  EXPECT_GE(resumed->skipped, partial->done);
  EXPECT_EQ(outputsUnder(killed), made);

  // Changed bytes of one motion re-run its jobs only; changed options re-run their group.
  writeMotions(inputs / "motions");  // the same bytes again: nothing re-runs for a newer file time
  writeText(inputs / "motions" / "walk-03.bvh", readText(inputs / "motions" / "walk-04.bvh"));
  Result<BatchRunSummary> edited = runBatch(plan, options);
  ASSERT_TRUE(edited.ok());
  EXPECT_EQ(edited->done, 4);  // walk-03 onto the three rigged scans and the rigged character
  const BatchPlan fps30 = planOf(writeManifest(inputs, reference, R"(, "fps": 30)"));
  Result<BatchRunSummary> changed = runBatch(fps30, options);
  ASSERT_TRUE(changed.ok());
  EXPECT_EQ(changed->done, 48);
  EXPECT_EQ(changed->skipped, 3);
}

TEST(BatchRun, AShardRunsItsShareAndTheLogNamesIt) {
  const fs::path base = testing::outputDir("BatchShardRun");
  const fs::path inputs = writeInputs(base);
  const fs::path root = base / "out";
  const BatchPlan plan = planOf(writeManifest(inputs, root));
  BatchRunOptions options;
  options.stage = 0;
  options.shard = {1, 3};
  Result<BatchRunSummary> shard = runBatch(plan, options);
  ASSERT_TRUE(shard.ok());
  const std::vector<int> share = shardJobs(plan, 0, {1, 3});
  ASSERT_EQ(shard->results.size(), share.size());
  for (size_t i = 0; i < share.size(); ++i) EXPECT_EQ(shard->results[i].job, share[i]);
  EXPECT_EQ(shard->log, (root / "library.batch" / "logs" / "stage-0-shard-1-of-3.jsonl").string());
  std::ifstream log(shard->log);
  std::string line;
  ASSERT_TRUE(std::getline(log, line));
  const nlohmann::json entry = nlohmann::json::parse(line);
  EXPECT_EQ(entry["shard"], "1/3");
  EXPECT_EQ(entry["stage"], 0);
  EXPECT_FALSE(entry["key"].get<std::string>().empty());
}

}  // namespace
}  // namespace rigforge
