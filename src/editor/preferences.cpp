#include "rigforge/editor/preferences.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "rigforge/document/json_document.hpp"

namespace rigforge::editor {
namespace {

constexpr const char* kPreferencesKind = "studio-preferences";
constexpr int kPreferencesVersion = 1;

}  // namespace

void Preferences::addRecentFile(const std::string& path) {
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), path), recentFiles.end());
  recentFiles.insert(recentFiles.begin(), path);
  if (recentFiles.size() > kRecentFileLimit) recentFiles.resize(kRecentFileLimit);
  lastFolder = std::filesystem::path(path).parent_path().string();
}

std::string defaultPreferencesPath() {
  const char* configHome = std::getenv("XDG_CONFIG_HOME");
  if (configHome != nullptr && std::filesystem::path(configHome).is_absolute()) {
    return (std::filesystem::path(configHome) / "rigforge" / "studio.json").string();
  }
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') return "";
  return (std::filesystem::path(home) / ".config" / "rigforge" / "studio.json").string();
}

Result<Preferences> loadPreferences(const std::string& path) {
  Preferences preferences;
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return preferences;
  Result<JsonDocument> document = loadJsonDocument(path, kPreferencesKind, kPreferencesVersion);
  if (!document) return document.error();
  JsonFieldReader reader(document->body, "", path);
  const Preferences defaults;
  preferences.windowWidth = reader.get<int>("windowWidth", defaults.windowWidth);
  preferences.windowHeight = reader.get<int>("windowHeight", defaults.windowHeight);
  preferences.cameraFovY = reader.get<float>("cameraFovY", defaults.cameraFovY);
  preferences.orthographic = reader.get<bool>("orthographic", defaults.orthographic);
  preferences.recentFiles = reader.get<std::vector<std::string>>("recentFiles", {});
  preferences.lastFolder = reader.get<std::string>("lastFolder", "");
  preferences.riggersConfig = reader.get<std::string>("riggersConfig", "");
  preferences.playbackSpeed = reader.get<float>("playbackSpeed", defaults.playbackSpeed);
  preferences.loop = reader.get<bool>("loop", defaults.loop);
  if (!reader.status()) return reader.status().error();
  if (preferences.windowWidth < 320 || preferences.windowWidth > 16384)
    preferences.windowWidth = defaults.windowWidth;
  if (preferences.windowHeight < 240 || preferences.windowHeight > 16384) {
    preferences.windowHeight = defaults.windowHeight;
  }
  if (!(preferences.cameraFovY > 0.05f && preferences.cameraFovY < 3.0f))
    preferences.cameraFovY = defaults.cameraFovY;
  if (!(preferences.playbackSpeed > 0.0f && preferences.playbackSpeed <= 16.0f)) {
    preferences.playbackSpeed = defaults.playbackSpeed;
  }
  if (preferences.recentFiles.size() > Preferences::kRecentFileLimit) {
    preferences.recentFiles.resize(Preferences::kRecentFileLimit);
  }
  return preferences;
}

Status savePreferences(const Preferences& preferences, const std::string& path) {
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder, error);
  if (error) {
    return makeError(ErrorCode::kIo, "expected to create the preferences folder: " + error.message(),
                     folder.string());
  }
  JsonDocument document;
  document.kind = kPreferencesKind;
  document.version = kPreferencesVersion;
  document.body = {{"windowWidth", preferences.windowWidth},
                   {"windowHeight", preferences.windowHeight},
                   {"cameraFovY", preferences.cameraFovY},
                   {"orthographic", preferences.orthographic},
                   {"recentFiles", preferences.recentFiles},
                   {"lastFolder", preferences.lastFolder},
                   {"riggersConfig", preferences.riggersConfig},
                   {"playbackSpeed", preferences.playbackSpeed},
                   {"loop", preferences.loop}};
  return saveJsonDocument(document, path);
}

}  // namespace rigforge::editor
