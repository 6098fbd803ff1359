#pragma once

#include <string>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge::editor {

// What the editor remembers between sessions: the window, the camera's projection, the files and folders
// last used, the external riggers' config and the playback settings. Stored as a versioned JSON document
// ("studio-preferences") in the user's config folder.
struct Preferences {
  int windowWidth = 1600;   // pixels
  int windowHeight = 900;   // pixels
  float cameraFovY = 0.8f;  // radians, vertical field of view of the viewport's perspective camera
  bool orthographic = false;
  std::vector<std::string> recentFiles;  // newest first, at most kRecentFileLimit
  std::string lastFolder;                // folder of the last file opened or saved
  std::string riggersConfig;             // path of the external riggers' config, "" for none
  float playbackSpeed = 1.0f;            // clip seconds per second of wall clock
  bool loop = true;

  static constexpr size_t kRecentFileLimit = 10;

  // Puts `path` first in the recent files (once) and remembers its folder.
  void addRecentFile(const std::string& path);
};

// $XDG_CONFIG_HOME/rigforge/studio.json, or ~/.config/rigforge/studio.json when XDG_CONFIG_HOME is unset or
// relative (the XDG base directory rule); "" when neither it nor HOME is set.
std::string defaultPreferencesPath();

// Reads preferences; a missing file gives the defaults (the first start), a broken one an error naming the
// file and the JSON path. Values out of range (a window of 0 pixels) are replaced by the defaults.
Result<Preferences> loadPreferences(const std::string& path);
// Writes them atomically, creating the folder when needed.
Status savePreferences(const Preferences& preferences, const std::string& path);

}  // namespace rigforge::editor
