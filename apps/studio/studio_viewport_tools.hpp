#pragma once

#include <imgui.h>

#include "studio_session.hpp"

namespace rigforge::studio {

// The viewport's direct manipulation, shared by the mouse and scripted actions: pixels are the viewport's
// (from its top-left corner). A press first tries an IK handle, then the gizmo; a drag then runs until the
// release, each move one command that folds into the press's undo step.

// Starts a drag at `pixel` when it is on an IK handle or a gizmo handle; false when it is on neither.
bool pressTool(StudioSession& session, const Vec2& pixel);
// Moves the drag in progress to `pixel` (nothing without one).
void dragTool(StudioSession& session, const Vec2& pixel);
// Ends the drag in progress.
void releaseTool(StudioSession& session);
// Updates which handle is under the mouse (for the highlight).
void hoverTools(StudioSession& session, const Vec2& pixel);
// Draws the gizmo on the selected joint and the IK handles over the viewport's picture at `origin`.
void drawViewportTools(const StudioSession& session, ImDrawList& draw, const ImVec2& origin);

}  // namespace rigforge::studio
