#include <gtest/gtest.h>

#include <cstdlib>

#include "studio_run.hpp"
#include "support/blender_inspect.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge::testing {
namespace {

float workflowDistance(const nlohmann::json& a, const nlohmann::json& b) {
  float sum = 0.0f;
  for (int i = 0; i < 3; ++i)
    sum += (a[i].get<float>() - b[i].get<float>()) * (a[i].get<float>() - b[i].get<float>());
  return std::sqrt(sum);
}

// The issue's "done when", as a user does it: rig HUMAN.blend with the CLI (as the demo does), open CMU 01_01
// and the rigged HUMAN.glb in the studio, retarget, fix a chain in the table, drag a foot with IK, undo it,
// drag it again, and export a GLB that the glTF-Validator accepts and Blender imports with its action.
TEST(StudioWorkflow, RetargetFixAChainDragAFootUndoExportForBlender) {
  const std::string folder = outputDir("StudioWorkflow.DoneWhen");
  const std::string human = folder + "/HUMAN.glb";
  const std::string rig = std::string(RIGFORGE_CLI_EXE) + " rig " + modelPath("BLEND/HUMAN.blend") + " -o " +
                          human + " > " + folder + "/rig.txt 2>&1";
  ASSERT_EQ(std::system(rig.c_str()), 0) << rig;
  const std::string out = folder + "/HUMAN_walk_edited.glb";
  const std::string common = R"(
    {"do": "open", "path": ")" +
                             modelPath("BVH/01_01.bvh") + R"("},
    {"do": "open", "path": ")" +
                             human + R"("},
    {"do": "map-drop", "target": "neck"},
    {"do": "map-source", "target": "neck", "source": "neck"},
    {"do": "retarget"},
    {"do": "visibility", "character": 1, "visible": false},
    {"do": "visibility", "character": 2, "visible": false},
    {"do": "seek", "time": 2.0},
    {"do": "select", "character": 3, "joint": "LeftFoot"},
    {"do": "ik-chain", "character": 3, "root": "LeftUpLeg", "effector": "LeftFoot"},
    {"do": "snap", "view": "front"},
    {"do": "frame-all"})";
  // First the foot where the retarget put it, then dragged up and out by 20 cm, then undone.
  const StudioRun before =
      runStudio(folder, {"--script", writeStudioScript(folder, "before.json", "[" + common + "]")}, false);
  ASSERT_EQ(before.exitCode, 0) << before.err;
  const nlohmann::json footBefore = before.state["characters"][2]["ik"][0]["effector"];
  const StudioRun dragged =
      runStudio(folder, {"--script", writeStudioScript(folder, "drag.json", "[" + common + R"(,
    {"do": "ik-drag", "chain": 0, "by": [0.1, 0.2, 0.0]}])")});
  ASSERT_EQ(dragged.exitCode, 0) << dragged.err;
  const nlohmann::json footDragged = dragged.state["characters"][2]["ik"][0]["effector"];
  EXPECT_NEAR(footDragged[0].get<float>() - footBefore[0].get<float>(), 0.1f, 0.005f);
  EXPECT_NEAR(footDragged[1].get<float>() - footBefore[1].get<float>(), 0.2f, 0.005f);
  EXPECT_EQ(dragged.state["history"]["undoLabel"], "IK drag");
  const StudioRun undone =
      runStudio(folder, {"--script", writeStudioScript(folder, "undo.json", "[" + common + R"(,
    {"do": "ik-drag", "chain": 0, "by": [0.1, 0.2, 0.0]},
    {"do": "undo"}])")},
                false);
  ASSERT_EQ(undone.exitCode, 0) << undone.err;
  EXPECT_LT(workflowDistance(undone.state["characters"][2]["ik"][0]["effector"], footBefore), 1e-4f);

  const StudioRun exported =
      runStudio(folder, {"--script", writeStudioScript(folder, "export.json", "[" + common + R"(,
    {"do": "ik-drag", "chain": 0, "by": [0.1, 0.2, 0.0]},
    {"do": "export", "path": ")" + out + R"("}])")},
                false);
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  EXPECT_TRUE(passesGltfValidator(out));
  if (!blenderAvailable()) GTEST_SKIP() << "Blender is not installed";
  const nlohmann::json blender = inspectWithBlender(out);
  ASSERT_FALSE(blender.contains("error")) << blender.dump(2);
  ASSERT_EQ(blender["armatures"].size(), 1u);
  ASSERT_GE(blender["actions"].size(), 1u);
  EXPECT_GT(blender["actions"][0]["fcurves"].get<int>(), 0);
  ASSERT_FALSE(blender["meshes"].empty());
  EXPECT_GT(blender["meshes"][0]["weightedVertices"].get<int>(), 0);
}

}  // namespace
}  // namespace rigforge::testing

namespace rigforge::testing {
namespace {

TEST(StudioRig, RigsAMeshInTheBackgroundWeightsItAgainAndUndoes) {
  const std::string folder = outputDir("StudioRig.RigAndWeights");
  const std::string script = writeStudioScript(folder, "rig.json", R"([
    {"do": "open", "path": ")" + modelPath("BLEND/HUMAN.blend") + R"("},
    {"do": "tab", "name": "rig"},
    {"do": "rig", "character": 1, "profile": "vrm", "weights": "nearest"},
    {"do": "select", "character": 2, "joint": "leftUpperLeg"},
    {"do": "show-weights", "on": true},
    {"do": "recompute-weights", "character": 2, "weights": "heat"},
    {"do": "frame-all"}])");
  const StudioRun run = runStudio(folder, {"--script", script});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  ASSERT_EQ(run.state["characters"].size(), 2u);
  EXPECT_EQ(run.state["characters"][1]["name"], "HUMAN (rigged)");
  EXPECT_GE(run.state["characters"][1]["joints"].get<int>(), 20);
  EXPECT_EQ(run.state["selection"]["jointName"], "leftUpperLeg");  // VRM's names
  EXPECT_EQ(run.state["history"]["undoLabel"], "heat weights");
  // Placed beside the mesh it was made from.
  EXPECT_GT(run.state["characters"][1]["placement"][0].get<float>(), 0.3f);

  const std::string undo = writeStudioScript(folder, "undo.json", R"([
    {"do": "open", "path": ")" + modelPath("BLEND/HUMAN.blend") + R"("},
    {"do": "rig", "character": 1, "weights": "nearest"},
    {"do": "undo"}])");
  const StudioRun undone = runStudio(folder, {"--script", undo}, false);
  ASSERT_EQ(undone.exitCode, 0) << undone.err;
  EXPECT_EQ(undone.state["characters"].size(), 1u);
}

TEST(StudioRig, ACancelledJobChangesNothing) {
  const std::string folder = outputDir("StudioRig.Cancel");
  const std::string script = writeStudioScript(folder, "cancel.json", R"([
    {"do": "open", "path": ")" + modelPath("BLEND/HUMAN.blend") + R"("},
    {"do": "rig", "character": 1},
    {"do": "cancel-job"}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.state["characters"].size(), 1u);
  EXPECT_TRUE(studioLogHas(run.state, "warning", "cancelled")) << run.state["log"].dump(2);
}

TEST(StudioRig, AMeshThatIsNoHumanIsRefusedWithTheReason) {
  const std::string folder = outputDir("StudioRig.NotHuman");
  const std::string script = writeStudioScript(folder, "spider.json", R"([
    {"do": "open", "path": ")" + modelPath("OBJ/spider.obj") + R"("},
    {"do": "rig", "character": 1}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_EQ(run.state["characters"].size(), 1u);
  EXPECT_TRUE(studioLogHas(run.state, "error", "humanoid")) << run.state["log"].dump(2);
}

}  // namespace
}  // namespace rigforge::testing
