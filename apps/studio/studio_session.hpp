#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rigforge/editor/command.hpp"
#include "rigforge/editor/document.hpp"
#include "rigforge/editor/history.hpp"
#include "rigforge/editor/message_log.hpp"
#include "rigforge/editor/orbit_camera.hpp"
#include "rigforge/editor/playback.hpp"
#include "rigforge/editor/preferences.hpp"
#include "rigforge/editor/retarget_actions.hpp"
#include "rigforge/editor/viewport_scene.hpp"

namespace rigforge::studio {

// The sizes of the fixed layout's panels around the viewport, in pixels of the window; the user drags them.
struct StudioLayout {
  float outlinerWidth = 300.0f;    // left column
  float inspectorWidth = 360.0f;   // right column
  float sequencerHeight = 190.0f;  // bottom row (sequencer and log)
};

// A file-name prompt (open, export): the text being typed and whether the popup is up.
struct PathPrompt {
  bool open = false;
  std::string path;
};

// The viewport's pointer state as panels see it: where the mouse is over the viewport's picture and what it
// is doing there. Scripted actions set the same fields the mouse does, so a script drives the same code.
struct ViewportPointer {
  float x = -1.0f;  // pixels from the picture's left edge, -1 when the mouse is outside it
  float y = -1.0f;  // pixels from the picture's top edge
};

// The tabs of the right column.
enum class PropertiesTab { kNone, kInspector, kRetarget };

// Everything one studio window works on: the document and its history, the log, the transport, the camera,
// the viewport's posed scene, the preferences, and what the panels show (sizes, prompts, the quit question).
// One per window, owned by main and handed to every panel by reference: no panel keeps state of its own.
struct StudioSession {
  editor::Document document;
  editor::History history;
  editor::MessageLog log;
  editor::Playback playback;
  editor::OrbitCamera camera;
  editor::ViewportScene viewport;
  editor::ViewportHighlights highlights;
  editor::Preferences preferences;
  std::string preferencesPath;  // "" when preferences are not kept

  // Commands the panels asked for this frame, run in order once every panel is drawn (so no panel changes
  // the document while another one is drawing from it).
  std::vector<std::unique_ptr<editor::Command>> pending;

  // The retarget panel's prepared sides for the current source and target (made again when they change).
  std::optional<editor::RetargetPairing> pairing;
  std::string pairingError;  // why there is no pairing, for the panel

  StudioLayout layout;
  PathPrompt openPrompt;
  PathPrompt exportPrompt;
  PropertiesTab bringTabForward = PropertiesTab::kNone;  // a tab to show at the next frame (menus, scripts)
  PathPrompt loadMapPrompt;
  PathPrompt saveMapPrompt;
  ViewportPointer pointer;
  int viewportWidth = 1;                   // pixels of the viewport's picture
  float viewportOrigin[2] = {0.0f, 0.0f};  // window pixels of the picture's top-left corner
  int viewportHeight = 1;                  // pixels
  bool quitAsked = false;                  // the window's close button was pressed with unsaved changes
  bool quitConfirmed = false;              // leave at the end of this frame
  bool framePending = true;                // frame everything once the first character is posed
  std::vector<std::string> droppedFiles;   // dropped on the window, opened at the next frame
  bool screenshotTaken = false;            // the --screenshot of a session without a script was written
  editor::Selection outlinerRevealed;      // the selection the outliner last opened its tree down to
  bool outlinerRevealPending = false;      // this frame the outliner opens the tree down to the selection
  int draggedBorder = 0;  // the panel border being dragged: 0 none, 1 outliner, 2 inspector, 3 sequencer
};

}  // namespace rigforge::studio
