#pragma once

#include <string>
#include <vector>

namespace rigforge::studio {

// How the studio was started: files to open, and for scripted runs (tests, screenshots) a script, where to
// put the final screenshot and the session's state, and a fixed window size.
struct StudioOptions {
  std::vector<std::string> files;
  std::string scriptPath;       // "" for an interactive session
  std::string screenshotPath;   // PNG of the window once the script ended (or after the first frames)
  std::string statePath;        // JSON of the session once the script ended (describeSession)
  std::string preferencesPath;  // "" for the user's config folder; "none" keeps no preferences
  int width = 0;                // window pixels, 0: from the preferences
  int height = 0;
};

// Opens the window and runs the editor until the user quits or the script ends. Returns the process's exit
// code: 0, or 1 after printing why (no display, no OpenGL 3.3, a failed scripted action).
int runStudio(const StudioOptions& options);

}  // namespace rigforge::studio
