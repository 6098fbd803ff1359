#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rigforge/editor/background_job.hpp"
#include "rigforge/editor/command.hpp"
#include "rigforge/editor/document.hpp"
#include "rigforge/editor/gizmo.hpp"
#include "rigforge/editor/history.hpp"
#include "rigforge/editor/joint_edit.hpp"
#include "rigforge/editor/message_log.hpp"
#include "rigforge/editor/orbit_camera.hpp"
#include "rigforge/editor/playback.hpp"
#include "rigforge/editor/preferences.hpp"
#include "rigforge/editor/retarget_actions.hpp"
#include "rigforge/editor/viewport_scene.hpp"
#include "rigforge/rig/weights_options.hpp"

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

// The viewport's tools and the drag in progress: the gizmo on the selected joint (its mode and axes, the
// handle under the mouse, a drag of it) and IK handles on the effectors of the selected character's chains
// (a drag of one). Plain state the viewport panel reads and the mouse or a script changes.
struct ViewportTools {
  editor::GizmoMode gizmoMode = editor::GizmoMode::kTranslate;
  editor::GizmoSpace gizmoSpace = editor::GizmoSpace::kWorld;
  bool gizmoShown = true;
  editor::GizmoHandle gizmoHover = editor::GizmoHandle::kNone;
  std::optional<editor::GizmoDrag> gizmoDrag;
  std::optional<editor::JointEditStart> gizmoEdit;
  int ikHover = -1;                     // chain whose handle is under the mouse, -1 for none
  int ikDragChain = -1;                 // chain being dragged, -1 for none
  editor::CharacterId ikCharacter = 0;  // whose chain
  Vec3 ikPlanePoint = Vec3::Zero();     // world metres: the drag plane goes through it, facing the camera
  editor::Selection ikChainRoot;        // the root picked for a new chain ("Chain from here"), or empty
  bool dragged = false;                 // a tool drag ran since the press (the release then selects nothing)
};

// What the rig panel will do when asked: which rigger, joint names and weights.
struct RigPanelChoices {
  std::string rigger = "native";  // "native" or a rigger of the preferences' riggers config
  std::string profile = "mixamo";
  WeightsMethod weights = WeightsMethod::kHeat;
};

// The tabs of the right column.
enum class PropertiesTab { kNone, kInspector, kRetarget, kIk, kRig };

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

  // The long call running in the background (a retarget, a rig, a weights pass), at most one; its result is a
  // command, run when it finishes.
  std::unique_ptr<editor::BackgroundJob<std::unique_ptr<editor::Command>>> job;
  bool jobFailed = false;  // the last job ended in an error or was cancelled (scripts stop on it)

  StudioLayout layout;
  PathPrompt openPrompt;
  PathPrompt exportPrompt;
  RigPanelChoices rigChoices;
  PropertiesTab bringTabForward = PropertiesTab::kNone;  // a tab to show at the next frame (menus, scripts)
  PathPrompt loadMapPrompt;
  PathPrompt saveMapPrompt;
  ViewportPointer pointer;
  ViewportTools tools;
  bool toolPressed = false;  // the left button went down on a tool handle (an IK handle or the gizmo)
  int viewportWidth = 1;     // pixels of the viewport's picture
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
