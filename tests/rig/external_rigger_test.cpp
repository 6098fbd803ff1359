#include "rigforge/rig/external_rigger.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "rigforge/document/atomic_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// A closed box 0.4 × 1.8 × 0.3 m standing on the floor: 8 corners, 12 triangles.
struct BoxMesh {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
  RigMesh view() const { return RigMesh{positions, indices}; }
};

BoxMesh box() {
  BoxMesh mesh;
  for (int corner = 0; corner < 8; ++corner) {
    mesh.positions.emplace_back(corner & 1 ? 0.2f : -0.2f, corner & 2 ? 1.8f : 0.0f,
                                corner & 4 ? 0.15f : -0.15f);
  }
  mesh.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                  2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return mesh;
}

// A scratch root of the running test's own (emptied on the test's first call), so that tests running in
// parallel do not see each other's scratch folders.
std::string scratchRoot() {
  static std::map<std::string, std::string> roots;  // test name → its scratch root
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  auto found = roots.find(test);
  if (found == roots.end())
    found = roots.emplace(test, testing::outputDir("external_rigger_scratch_" + test)).first;
  return found->second;
}

ExternalRiggerConfig scriptRigger(const std::string& script, std::vector<std::string> extra = {}) {
  ExternalRiggerConfig config;
  config.scratchRoot = scratchRoot();
  config.name = script;
  config.command = {"python3", testing::sourcePath("tests/data/riggers/" + script), "{mesh}", "{output}"};
  config.command.insert(config.command.end(), extra.begin(), extra.end());
  config.timeoutSeconds = 30.0;
  return config;
}

int scratchFolders() {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scratchRoot())) {
    if (entry.path().filename().string().rfind("rigforge-rig-", 0) == 0) ++count;
  }
  return count;
}

TEST(ExternalRigger, RunsTheToolAndBuildsASkeletonWithWeights) {
  const BoxMesh mesh = box();
  ExternalRigger rigger(scriptRigger("fake_rignet.py"));
  Result<RigResult> result = rigger.rig(mesh.view(), {});
  ASSERT_TRUE(result) << result.error().toString();
  EXPECT_EQ(scratchFolders(), 0) << "the scratch folder is removed";
  const Skeleton& skeleton = result->skeleton;
  ASSERT_EQ(skeleton.jointCount(), 3);
  EXPECT_TRUE(skeleton.validate());
  EXPECT_EQ(skeleton.jointNames, (std::vector<std::string>{"hips", "chest", "head"}));
  const std::vector<Vec3> joints = computeJointPositions(skeleton, Pose::rest(skeleton));
  EXPECT_NEAR(joints[0].y(), 0.36f, 1e-4f);
  EXPECT_NEAR(joints[2].y(), 1.62f, 1e-4f);
  const Vec3 hipsUp = skeleton.restPose[0].rotation * Vec3::UnitY();
  EXPECT_NEAR(hipsUp.y(), 1.0f, 1e-5f) << "+Y points at the child";
  ASSERT_EQ(result->influences.perVertex, 4);
  ASSERT_EQ(result->influences.vertexCount(), 8);
  for (int v = 0; v < 8; ++v) {
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k) sum += result->influences.weights[v * 4 + k];
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
  }
  EXPECT_EQ(result->influences.joints[0], 0) << "a bottom corner belongs mostly to the hips";
  EXPECT_EQ(result->influences.joints[2 * 4], 2) << "a top corner belongs mostly to the head";
  EXPECT_NE(result->report.toolStderr.find("rigged 8 vertices"), std::string::npos);
  EXPECT_TRUE(result->report.warnings.empty());
}

TEST(ExternalRigger, VerticesWithoutWeightsTakeTheirNearestJointAndAreReported) {
  const BoxMesh mesh = box();
  ExternalRigger rigger(scriptRigger("fake_rignet.py", {"--leave-unweighted", "2"}));
  AutoRigOptions options;
  options.weights.influences = 8;
  Result<RigResult> result = rigger.rig(mesh.view(), options);
  ASSERT_TRUE(result) << result.error().toString();
  EXPECT_EQ(result->influences.perVertex, 8);
  ASSERT_EQ(result->report.warnings.size(), 1u);
  EXPECT_NE(result->report.warnings[0].find("2 vertices"), std::string::npos);
  EXPECT_EQ(result->influences.joints[7 * 8], 2) << "vertex 7 (top) is bound to the head";
  EXPECT_FLOAT_EQ(result->influences.weights[7 * 8], 1.0f);
}

TEST(ExternalRigger, MalformedOutputIsAParseErrorWithTheLine) {
  ExternalRigger rigger(scriptRigger("malformed_rignet.py"));
  Result<RigResult> result = rigger.rig(box().view(), {});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::kParse);
  EXPECT_EQ(result.error().location, "2");
  EXPECT_NE(result.error().message.find("joints NAME x y z"), std::string::npos);
  EXPECT_EQ(scratchFolders(), 0);
}

TEST(ExternalRigger, AToolThatNeverExitsIsKilledAtTheTimeLimit) {
  ExternalRiggerConfig config = scriptRigger("hanging_rigger.py");
  config.timeoutSeconds = 0.5;
  ExternalRigger rigger(config);
  Result<RigResult> result = rigger.rig(box().view(), {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("still running: killed"), std::string::npos);
  EXPECT_EQ(scratchFolders(), 0);
}

TEST(ExternalRigger, AFailingToolReportsItsStatusAndStderr) {
  ExternalRigger rigger(scriptRigger("failing_rigger.py"));
  Result<RigResult> result = rigger.rig(box().view(), {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("found 3"), std::string::npos);
  EXPECT_NE(result.error().message.find("CUDA out of memory"), std::string::npos);
}

TEST(ExternalRigger, AMissingProgramIsNamed) {
  ExternalRiggerConfig config;
  config.name = "rignet";
  config.command = {"/nonexistent/rignet/quick_start", "{mesh}"};
  ExternalRigger rigger(config);
  Result<RigResult> result = rigger.rig(box().view(), {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().toString().find("/nonexistent/rignet/quick_start"), std::string::npos);
  EXPECT_NE(result.error().message.find("No such file"), std::string::npos);
}

TEST(ExternalRigger, AToolThatWritesNothingIsAnError) {
  ExternalRiggerConfig config;
  config.name = "silent";
  config.command = {"true"};
  ExternalRigger rigger(config);
  Result<RigResult> result = rigger.rig(box().view(), {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("found no file"), std::string::npos);
}

TEST(RiggerConfig, ReadsRiggersAndRejectsBadEntriesWithTheirPath) {
  const std::string folder = testing::outputDir("rigger_config");
  const std::string good = folder + "/good.json";
  ASSERT_TRUE(writeFileAtomically(good, R"({"rigforge": "config", "version": 1, "riggers": [
    {"name": "rignet", "command": ["conda", "run", "-n", "rignet", "python", "quick_start.py", "{mesh}"],
     "workingDirectory": "/opt/RigNet", "scratchRoot": "/scratch", "timeoutSeconds": 900}]})"));
  Result<std::vector<ExternalRiggerConfig>> riggers = loadRiggerConfig(good);
  ASSERT_TRUE(riggers) << riggers.error().toString();
  ASSERT_EQ(riggers->size(), 1u);
  EXPECT_EQ((*riggers)[0].command.size(), 7u);
  EXPECT_EQ((*riggers)[0].workingDirectory, "/opt/RigNet");
  EXPECT_EQ((*riggers)[0].scratchRoot, "/scratch");
  EXPECT_DOUBLE_EQ((*riggers)[0].timeoutSeconds, 900.0);

  const std::string bad = folder + "/bad.json";
  ASSERT_TRUE(writeFileAtomically(bad, R"({"rigforge": "config", "version": 1, "riggers": [
    {"name": "a", "command": ["x"]}, {"name": "b", "command": [], "format": "rignet"}]})"));
  Result<std::vector<ExternalRiggerConfig>> rejected = loadRiggerConfig(bad);
  ASSERT_FALSE(rejected);
  EXPECT_EQ(rejected.error().location, "/riggers/1/command");
  const std::string typo = folder + "/typo.json";
  ASSERT_TRUE(writeFileAtomically(typo, R"({"rigforge": "config", "version": 1, "riggers": [
    {"name": "a", "command": ["x"], "timeout": 5}]})"));
  Result<std::vector<ExternalRiggerConfig>> unknown = loadRiggerConfig(typo);
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().location, "/riggers/0/timeout");
}

}  // namespace
}  // namespace rigforge
