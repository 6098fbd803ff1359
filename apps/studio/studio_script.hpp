#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"
#include "studio_session.hpp"

namespace rigforge::studio {

// What the window must do after a scripted action: nothing, or capture the window into a PNG once the
// panels have caught up with the change (two frames later).
struct ScriptEffect {
  std::string screenshotPath;  // "" for none
};

// A list of editor actions read from a versioned JSON document ("studio-script"), run one per frame by the
// window through the same functions the menus and the mouse use, so that tests and demos drive the real app:
//   {"rigforge": "studio-script", "version": 1, "actions": [{"do": "open", "path": "walk.bvh"}, …]}
// The actions are listed in docs/STUDIO.md. The first action that fails stops the script; its error names
// the script file and the action ("/actions/3").
class StudioScript {
 public:
  static Result<StudioScript> load(const std::string& path);

  bool finished() const { return next_ >= actions_.size() || !status_; }
  // The script's outcome so far: the first failed action's error, or success.
  const Status& status() const { return status_; }
  // Runs the next action (or keeps waiting while a "wait" lasts).
  ScriptEffect step(StudioSession& session);

 private:
  Status run(StudioSession& session, const nlohmann::json& action, const std::string& place,
             ScriptEffect& effect);

  std::string path_;
  std::vector<nlohmann::json> actions_;
  size_t next_ = 0;
  int waitFrames_ = 0;
  Status status_;
};

// The session as JSON for tests and bug reports: the characters, the selection (with its joint's pixel in
// the window), the roles, the history, the playback, the camera and the log.
nlohmann::json describeSession(const StudioSession& session);

}  // namespace rigforge::studio
