#pragma once

#include <memory>
#include <optional>
#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/editor/orbit_camera.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "studio_session.hpp"

namespace rigforge::studio {

// The time range the sequencer spans: the union of the shown clips of the visible characters (0, 0 with
// none), and the highest frame rate among them.
struct TimelineRange {
  float start = 0.0f;  // seconds
  float end = 0.0f;    // seconds
  float fps = 30.0f;   // frames per second for stepping
  bool empty() const { return !(end > start); }
};
TimelineRange timelineRange(const StudioSession& session);

// Queues a command for the end of the frame (see StudioSession::pending).
void submit(StudioSession& session, std::unique_ptr<editor::Command> command);
// Runs the queued commands; a command that fails logs its error, and the next ones still run.
void runPending(StudioSession& session);

// The verbs the menus, the keyboard, the mouse and scripted actions share: each logs what it did or why it
// could not, and returns that as a status.
Status openFile(StudioSession& session, const std::string& path);
// Exports the selected character (the primary when nothing is selected).
Status exportSelected(StudioSession& session, const std::string& path);
Status undo(StudioSession& session);
Status redo(StudioSession& session);
// What a ray through the viewport meets first: a joint's pick sphere (bones are drawn over the meshes), else
// a mesh triangle, which names the joint moving the surface there most (or the character), else nothing.
editor::Selection pickAt(StudioSession& session, const editor::Ray& ray);
// Selects what is under viewport pixel (x, y): a joint, or nothing (an empty selection).
Status selectAt(StudioSession& session, float x, float y);
// Selects a joint by name (or the character itself with an empty name).
Status selectJoint(StudioSession& session, editor::CharacterId id, const std::string& jointName);
// Aims the camera at the selection (the selected joint, else the selected character, else everything).
void frameSelection(StudioSession& session);
void frameAll(StudioSession& session);
void snapView(StudioSession& session, editor::SnapView view, bool opposite);
// Adds an IK chain from joint `root` to joint `effector` of a character: `solver`, or two-bone for a chain of
// three joints and FABRIK otherwise. Clears the pending chain root.
Status addIkChain(StudioSession& session, editor::CharacterId id, const std::string& root,
                  const std::string& effector, std::optional<SolverKind> solver);
// Re-poses the viewport's scene at the playback time (after any change of document or time).
void updateViewport(StudioSession& session);

}  // namespace rigforge::studio
