#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "studio_run.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge::testing {
namespace {

std::string studioCmuWalk() { return modelPath("BVH/01_01.bvh"); }
std::string studioBcn() { return modelPath("X/BCN_Epileptic.X"); }

// The pixel nearest a window position, and whether any pixel within `radius` of it has a colour for which
// `wanted` holds.
template <typename Predicate>
bool studioAnyPixelNear(const RgbaImage& image, float x, float y, int radius, Predicate wanted) {
  const int cx = static_cast<int>(std::lround(x));
  const int cy = static_cast<int>(std::lround(y));
  for (int py = cy - radius; py <= cy + radius; ++py) {
    for (int px = cx - radius; px <= cx + radius; ++px) {
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
      const std::uint8_t* p = image.at(px, py);
      if (wanted(p[0], p[1], p[2])) return true;
    }
  }
  return false;
}

// The selection ball's orange (1, 0.55, 0.1 lit by the headlight): red well above green, green above blue.
bool studioIsSelectionOrange(int r, int g, int b) { return r > 150 && r > g + 40 && g > b + 30; }

TEST(StudioApp, OpensTwoCharactersSideBySideAsSourceAndTarget) {
  const std::string folder = outputDir("StudioApp.OpensTwo");
  const std::string script = writeStudioScript(folder, "open.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "open", "path": ")" + studioBcn() + R"("}])");
  const StudioRun run = runStudio(folder, {"--script", script});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json& state = run.state;
  ASSERT_EQ(state["characters"].size(), 2u);
  EXPECT_EQ(state["characters"][0]["joints"], 38);
  EXPECT_EQ(state["characters"][1]["meshes"], 3);
  EXPECT_EQ(state["primary"], state["characters"][0]["id"]);
  EXPECT_EQ(state["secondary"], state["characters"][1]["id"]);
  // Side by side: the second stands to the right of the first, not inside it.
  EXPECT_GT(state["characters"][1]["placement"][0].get<float>(), 0.5f);
  EXPECT_EQ(run.screenshot.width, 1600);
  EXPECT_EQ(run.screenshot.height, 900);
}

TEST(StudioApp, SelectedJointIsHighlightedWhereItProjects) {
  const std::string folder = outputDir("StudioApp.SelectedJointHighlight");
  const std::string script = writeStudioScript(folder, "select.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "seek", "time": 2.0},
    {"do": "select", "character": 1, "joint": "LeftHand"},
    {"do": "snap", "view": "front"},
    {"do": "frame-all"}])");
  const StudioRun run = runStudio(folder, {"--script", script});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  ASSERT_EQ(run.state["selection"]["jointName"], "LeftHand");
  const nlohmann::json& pixel = run.state["selection"]["windowPixel"];
  ASSERT_TRUE(pixel.is_array());
  const float x = pixel[0].get<float>();
  const float y = pixel[1].get<float>();
  EXPECT_TRUE(studioAnyPixelNear(run.screenshot, x, y, 2, studioIsSelectionOrange))
      << "no selection colour at " << x << "," << y;
  // The highlight is at the joint, not everywhere: a point 80 pixels to the side has none nearby.
  EXPECT_FALSE(studioAnyPixelNear(run.screenshot, x + 80.0f, y, 3, studioIsSelectionOrange));
}

TEST(StudioApp, ClickingAJointSelectsItAndUndoRestoresTheSelection) {
  const std::string folder = outputDir("StudioApp.ClickSelects");
  const std::string first = writeStudioScript(folder, "where.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "snap", "view": "front"},
    {"do": "frame-all"},
    {"do": "select", "character": 1, "joint": "RightFoot"}])");
  const StudioRun located = runStudio(folder, {"--script", first}, false);
  ASSERT_EQ(located.exitCode, 0) << located.err;
  const float x =
      located.state["selection"]["windowPixel"][0].get<float>() - located.state["viewport"]["x"].get<float>();
  const float y =
      located.state["selection"]["windowPixel"][1].get<float>() - located.state["viewport"]["y"].get<float>();

  const std::string second = writeStudioScript(folder, "click.json",
                                               R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "snap", "view": "front"},
    {"do": "frame-all"},
    {"do": "click", "x": )" + std::to_string(x) + R"(, "y": )" +
                                                   std::to_string(y) + R"(},
    {"do": "wait", "frames": 1}])");
  const StudioRun clicked = runStudio(folder, {"--script", second}, false);
  ASSERT_EQ(clicked.exitCode, 0) << clicked.err;
  EXPECT_EQ(clicked.state["selection"]["jointName"], "RightFoot");

  const std::string third = writeStudioScript(folder, "undo.json",
                                              R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "snap", "view": "front"},
    {"do": "frame-all"},
    {"do": "click", "x": )" + std::to_string(x) + R"(, "y": )" +
                                                  std::to_string(y) + R"(},
    {"do": "undo"}])");
  const StudioRun undone = runStudio(folder, {"--script", third}, false);
  ASSERT_EQ(undone.exitCode, 0) << undone.err;
  // Opening selected the character; the click's selection is undone back to it.
  EXPECT_EQ(undone.state["selection"]["character"], 1);
  EXPECT_EQ(undone.state["selection"]["joint"], -1);
  EXPECT_TRUE(undone.state["history"]["canRedo"].get<bool>());
}

TEST(StudioApp, ClickingEmptySpaceClearsTheSelection) {
  const std::string folder = outputDir("StudioApp.ClickEmpty");
  const std::string script = writeStudioScript(folder, "click.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "select", "character": 1, "joint": "Head"},
    {"do": "click", "x": 5, "y": 5}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.state["selection"]["character"], 0);
}

TEST(StudioApp, AFileThatFailsToLoadIsLoggedAndChangesNothing) {
  const std::string folder = outputDir("StudioApp.BadFile");
  const std::string broken = folder + "/broken.bvh";
  std::ofstream(broken) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
  const std::string script = writeStudioScript(folder, "bad.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "open", "path": ")" + broken + R"("}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("broken.bvh"), std::string::npos) << run.err;
  ASSERT_EQ(run.state["characters"].size(), 1u);
  EXPECT_TRUE(studioLogHas(run.state, "error", "broken.bvh")) << run.state["log"].dump(2);
}

TEST(StudioApp, AnUnknownScriptActionIsAnErrorNamingIt) {
  const std::string folder = outputDir("StudioApp.UnknownAction");
  const std::string script = writeStudioScript(folder, "unknown.json", R"([{"do": "fly"}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("/actions/0/do"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("fly"), std::string::npos) << run.err;
}

TEST(StudioApp, CameraSnapsLikeBlenderKeypad) {
  const std::string folder = outputDir("StudioApp.CameraSnaps");
  const std::string script = writeStudioScript(folder, "snap.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "snap", "view": "top"},
    {"do": "orthographic", "on": true}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NEAR(run.state["camera"]["pitch"].get<float>(), 1.5707963f, 1e-4f);
  EXPECT_TRUE(run.state["camera"]["orthographic"].get<bool>());
}

TEST(StudioApp, PlaybackAdvancesTheSharedTime) {
  const std::string folder = outputDir("StudioApp.Playback");
  const std::string script = writeStudioScript(folder, "play.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "seek", "time": 1.0},
    {"do": "play-for", "seconds": 0.5},
    {"do": "pause"},
    {"do": "step", "frames": 12}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // 1.0 s + 0.5 s played + 12 frames at 120 fps = 1.6 s.
  EXPECT_NEAR(run.state["playback"]["time"].get<float>(), 1.6f, 2e-3f);
  EXPECT_FALSE(run.state["playback"]["playing"].get<bool>());
}

TEST(StudioApp, ExportWritesAValidGlbWithTheClipAndMarksTheDocumentSaved) {
  const std::string folder = outputDir("StudioApp.Export");
  const std::string out = folder + "/walk.glb";
  const std::string script = writeStudioScript(folder, "export.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "export", "path": ")" + out + R"("}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_FALSE(run.state["history"]["modified"].get<bool>());
  EXPECT_TRUE(passesGltfValidator(out));
  Result<Character> reloaded = loadCharacter(out);
  ASSERT_TRUE(reloaded) << reloaded.error().toString();
  ASSERT_EQ(reloaded->clips.size(), 1u);
  EXPECT_NEAR(reloaded->clips[0].duration(), 22.925f, 0.01f);
}

TEST(StudioApp, PreferencesRememberRecentFilesAndWindowBetweenSessions) {
  const std::string folder = outputDir("StudioApp.Preferences");
  const std::string preferences = folder + "/config/rigforge/studio.json";
  const std::string script = writeStudioScript(folder, "open.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "orthographic", "on": true}])");
  const StudioRun run = runStudio(folder, {"--script", script, "--preferences", preferences}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::ifstream file(preferences);
  ASSERT_TRUE(file) << preferences;
  const nlohmann::json saved = nlohmann::json::parse(file);
  EXPECT_EQ(saved["rigforge"], "studio-preferences");
  ASSERT_FALSE(saved["recentFiles"].empty());
  EXPECT_EQ(saved["recentFiles"][0], studioCmuWalk());
  EXPECT_TRUE(saved["orthographic"].get<bool>());
  EXPECT_EQ(saved["windowWidth"], 1600);

  // The next session starts orthographic, as the last one ended.
  const std::string empty = writeStudioScript(folder, "empty.json", "[]");
  const StudioRun next = runStudio(folder, {"--script", empty, "--preferences", preferences}, false);
  ASSERT_EQ(next.exitCode, 0) << next.err;
  EXPECT_TRUE(next.state["camera"]["orthographic"].get<bool>());
}

TEST(StudioApp, QuitWithUnsavedChangesAsksFirst) {
  const std::string folder = outputDir("StudioApp.QuitAsks");
  const std::string script = writeStudioScript(folder, "quit.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "set-joint-location", "character": 1, "joint": "LeftFoot", "location": [0.2, -0.4, 0.0]},
    {"do": "quit"},
    {"do": "wait", "frames": 3}])");
  const StudioRun run = runStudio(folder, {"--script", script});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // The question is up: the window did not close before the script ended, and the edits are still there.
  EXPECT_EQ(run.state["characters"].size(), 1u);
  EXPECT_TRUE(run.state["quitAsked"].get<bool>());
  EXPECT_TRUE(run.state["history"]["modified"].get<bool>());
}

TEST(StudioApp, QuitWithNothingChangedLeavesAtOnce) {
  const std::string folder = outputDir("StudioApp.QuitAtOnce");
  // Opening a file is no edit: the script's quit ends the session before its long wait is over.
  const std::string script = writeStudioScript(folder, "quit.json", R"([
    {"do": "open", "path": ")" + studioCmuWalk() + R"("},
    {"do": "quit"},
    {"do": "wait", "frames": 100000}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_FALSE(run.state["history"]["modified"].get<bool>());
}

}  // namespace
}  // namespace rigforge::testing

namespace rigforge::testing {
namespace {

TEST(StudioRetarget, RetargetsFixesAChainComparesAndExports) {
  const std::string folder = outputDir("StudioRetarget.Compare");
  const std::string map = folder + "/map.json";
  const std::string out = folder + "/bcn_walk.glb";
  const std::string script = writeStudioScript(folder, "retarget.json", R"([
    {"do": "open", "path": ")" + modelPath("BVH/01_01.bvh") + R"("},
    {"do": "open", "path": ")" + modelPath("X/BCN_Epileptic.X") + R"("},
    {"do": "tab", "name": "retarget"},
    {"do": "retarget"},
    {"do": "map-drop", "target": "arm.L"},
    {"do": "retarget-options", "solver": "fabrik", "chainLimbScale": {"arm.R": 0.0}},
    {"do": "retarget"},
    {"do": "map-save", "path": ")" + map + R"("},
    {"do": "select", "character": 4},
    {"do": "export", "path": ")" + out + R"("},
    {"do": "visibility", "character": 2, "visible": false},
    {"do": "seek", "time": 4.0},
    {"do": "frame-all"}])");
  const StudioRun run = runStudio(folder, {"--script", script});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json& retarget = run.state["retarget"];
  ASSERT_EQ(retarget["results"].size(), 2u);
  EXPECT_EQ(retarget["results"][0]["label"], "auto map, two-bone+fabrik, contacts");
  EXPECT_EQ(retarget["results"][1]["label"], "edited map, fabrik, contacts, arm.R scale 0.00");
  EXPECT_EQ(retarget["results"][1]["metrics"]["frames"], 2752);
  for (const nlohmann::json& pair : retarget["pairs"]) EXPECT_NE(pair["label"], "arm.L");
  EXPECT_GE(retarget["pairs"].size(), 6u);  // spine, neck, arm.R, legs, and BCN's fingers

  Result<ChainMapFile> saved = loadChainMap(map);
  ASSERT_TRUE(saved) << saved.error().toString();
  EXPECT_EQ(saved->map.pairs.size(), retarget["pairs"].size());
  EXPECT_EQ(saved->map.find(LimbLabel::kArmL), nullptr);
  EXPECT_TRUE(passesGltfValidator(out));
  Result<Character> exported = loadCharacter(out);
  ASSERT_TRUE(exported) << exported.error().toString();
  ASSERT_EQ(exported->clips.size(), 1u);
  EXPECT_FALSE(exported->meshes.empty());
}

TEST(StudioRetarget, UndoTakesBackTheResultAndTheMapEdit) {
  const std::string folder = outputDir("StudioRetarget.Undo");
  const std::string script = writeStudioScript(folder, "undo.json", R"([
    {"do": "open", "path": ")" + modelPath("BVH/01_01.bvh") + R"("},
    {"do": "open", "path": ")" + modelPath("X/BCN_Epileptic.X") + R"("},
    {"do": "map-source", "target": "leg.L", "source": "leg.R"},
    {"do": "retarget"},
    {"do": "undo"},
    {"do": "undo"}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.state["retarget"]["results"].empty());
  EXPECT_EQ(run.state["retarget"]["mapOrigin"], "automatic");
  EXPECT_EQ(run.state["characters"].size(), 2u);
}

TEST(StudioRetarget, ANonHumanTargetSaysWhyInsteadOfRetargeting) {
  const std::string folder = outputDir("StudioRetarget.NonHuman");
  const std::string script = writeStudioScript(folder, "box.json", R"([
    {"do": "open", "path": ")" + modelPath("BVH/01_01.bvh") + R"("},
    {"do": "open", "path": ")" + modelPath("OBJ/box.obj") + R"("},
    {"do": "retarget"}])");
  const StudioRun run = runStudio(folder, {"--script", script}, false);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.state["retarget"]["pairingError"].get<std::string>().find("rig it first"), std::string::npos)
      << run.state["retarget"]["pairingError"];
  EXPECT_TRUE(run.state["retarget"]["results"].empty());
}

}  // namespace
}  // namespace rigforge::testing
