#include "rigforge/editor/preferences.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/test_paths.hpp"

namespace rigforge::editor {
namespace {

TEST(Preferences, RoundTripThroughAFolderThatDoesNotExistYet) {
  const std::string path = rigforge::testing::outputDir("Preferences.RoundTrip") + "/deep/er/studio.json";
  Preferences preferences;
  preferences.windowWidth = 1280;
  preferences.orthographic = true;
  preferences.addRecentFile("/data/walk.bvh");
  preferences.addRecentFile("/data/hero.glb");
  preferences.riggersConfig = "/etc/riggers.json";
  ASSERT_TRUE(savePreferences(preferences, path));
  Result<Preferences> loaded = loadPreferences(path);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  EXPECT_EQ(loaded->windowWidth, 1280);
  EXPECT_TRUE(loaded->orthographic);
  EXPECT_EQ(loaded->recentFiles, (std::vector<std::string>{"/data/hero.glb", "/data/walk.bvh"}));
  EXPECT_EQ(loaded->lastFolder, "/data");
  EXPECT_EQ(loaded->riggersConfig, "/etc/riggers.json");
}

TEST(Preferences, RecentFilesAreUniqueNewestFirstAndLimited) {
  Preferences preferences;
  for (int i = 0; i < 15; ++i) preferences.addRecentFile("/f" + std::to_string(i));
  preferences.addRecentFile("/f10");
  ASSERT_EQ(preferences.recentFiles.size(), Preferences::kRecentFileLimit);
  EXPECT_EQ(preferences.recentFiles[0], "/f10");
  EXPECT_EQ(preferences.recentFiles[1], "/f14");
  EXPECT_EQ(std::count(preferences.recentFiles.begin(), preferences.recentFiles.end(), "/f10"), 1);
}

TEST(Preferences, AMissingFileGivesTheDefaults) {
  Result<Preferences> loaded = loadPreferences("/nonexistent/rigforge/studio.json");
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->windowWidth, Preferences{}.windowWidth);
}

TEST(Preferences, ABrokenFileIsAnErrorNamingTheKey) {
  const std::string path = rigforge::testing::outputDir("Preferences.Broken") + "/studio.json";
  std::ofstream(path) << R"({"rigforge": "studio-preferences", "version": 1, "windowWidth": "wide"})";
  Result<Preferences> loaded = loadPreferences(path);
  ASSERT_FALSE(loaded);
  EXPECT_NE(loaded.error().toString().find("windowWidth"), std::string::npos) << loaded.error().toString();
}

TEST(Preferences, ValuesOutOfRangeFallBackToTheDefaults) {
  const std::string path = rigforge::testing::outputDir("Preferences.OutOfRange") + "/studio.json";
  std::ofstream(path)
      << R"({"rigforge": "studio-preferences", "version": 1, "windowWidth": 3, "cameraFovY": 9})";
  Result<Preferences> loaded = loadPreferences(path);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  EXPECT_EQ(loaded->windowWidth, Preferences{}.windowWidth);
  EXPECT_FLOAT_EQ(loaded->cameraFovY, Preferences{}.cameraFovY);
}

TEST(Preferences, FollowTheXdgConfigHome) {
  const char* saved = std::getenv("XDG_CONFIG_HOME");
  const std::string previous = saved != nullptr ? saved : "";
  const char* home = std::getenv("HOME");
  const std::string previousHome = home != nullptr ? home : "";
  setenv("XDG_CONFIG_HOME", "/xdg/config", 1);
  EXPECT_EQ(defaultPreferencesPath(), "/xdg/config/rigforge/studio.json");
  setenv("XDG_CONFIG_HOME", "relative/ignored", 1);
  setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(defaultPreferencesPath(), "/home/someone/.config/rigforge/studio.json");
  setenv("HOME", previousHome.c_str(), 1);
  if (saved != nullptr) {
    setenv("XDG_CONFIG_HOME", previous.c_str(), 1);
  } else {
    unsetenv("XDG_CONFIG_HOME");
  }
}

}  // namespace
}  // namespace rigforge::editor
