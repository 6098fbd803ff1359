#pragma once

#include "rigforge/render/offscreen_target.hpp"
#include "rigforge/render/renderer.hpp"
#include "studio_session.hpp"

namespace rigforge::studio {

// Where each panel of the fixed layout goes this frame, in window pixels (x right, y down).
struct PanelRect {
  float x = 0.0f;
  float y = 0.0f;
  float width = 0.0f;
  float height = 0.0f;
};
struct StudioFrameLayout {
  PanelRect outliner;
  PanelRect viewport;
  PanelRect inspector;
  PanelRect sequencer;
  PanelRect log;
};

// Splits the window below the menu bar by `layout`'s sizes (each clamped so every panel keeps some room).
StudioFrameLayout arrangePanels(const StudioLayout& layout, float windowWidth, float windowHeight,
                                float menuBarHeight);
// Lets the mouse drag the borders between the panels (changes session.layout).
void dragPanelBorders(StudioSession& session, const StudioFrameLayout& frame);

// The GPU side of the viewport: the renderer and the picture it draws into (remade when the size changes).
struct ViewportTarget {
  Renderer* renderer = nullptr;
  std::unique_ptr<OffscreenTarget> target;
};

// One function per panel: each draws `session` with Dear ImGui and turns input into commands and actions.
void drawMenuBar(StudioSession& session);
void drawOutliner(StudioSession& session, const PanelRect& rect);
void drawViewport(StudioSession& session, ViewportTarget& gpu, const PanelRect& rect);
// The right column: the inspector, the retarget, IK and rig panels as tabs.
void drawInspector(StudioSession& session, const PanelRect& rect);
void drawRetargetTab(StudioSession& session);
void drawIkTab(StudioSession& session);
void drawRigTab(StudioSession& session);
void drawSequencer(StudioSession& session, const PanelRect& rect);
void drawLog(StudioSession& session, const PanelRect& rect);
// The modal prompts: open a file, export, and the question on quit with unsaved changes.
void drawDialogs(StudioSession& session);
// Keyboard shortcuts that work everywhere but in a text field (undo, redo, open, play, keypad views).
void handleShortcuts(StudioSession& session);

}  // namespace rigforge::studio
