#include "studio_actions.hpp"

#include <algorithm>
#include <memory>

#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/file_actions.hpp"
#include "rigforge/editor/ik_edit.hpp"

namespace rigforge::studio {

TimelineRange timelineRange(const StudioSession& session) {
  TimelineRange range;
  bool any = false;
  float fps = 0.0f;
  for (const editor::DocumentCharacter& each : session.document.characters) {
    if (!each.visible || each.clip < 0) continue;
    const AnimationClip& clip = each.character.clips[each.clip];
    range.start = any ? std::min(range.start, clip.startTime()) : clip.startTime();
    range.end = any ? std::max(range.end, clip.endTime()) : clip.endTime();
    fps = std::max(fps, clip.estimatedFps());
    any = true;
  }
  if (fps > 0.0f) range.fps = fps;
  return range;
}

void submit(StudioSession& session, std::unique_ptr<editor::Command> command) {
  session.pending.push_back(std::move(command));
}

void runPending(StudioSession& session) {
  std::vector<std::unique_ptr<editor::Command>> commands = std::move(session.pending);
  session.pending.clear();
  for (std::unique_ptr<editor::Command>& command : commands) {
    if (Status status = session.history.execute(session.document, std::move(command)); !status) {
      session.log.error(status.error().toString());
    }
  }
}

Status openFile(StudioSession& session, const std::string& path) {
  const bool wasSaved = !session.history.modified();
  Result<editor::CharacterId> opened =
      editor::openCharacterFile(session.document, session.history, session.log, path);
  if (!opened) return opened.error();
  // Opening a file is not an edit to save: quitting right after asks nothing.
  if (wasSaved) session.history.markSaved();
  session.preferences.addRecentFile(path);
  session.framePending = true;
  return {};
}

Status exportSelected(StudioSession& session, const std::string& path) {
  const editor::CharacterId id =
      session.document.selection.empty() ? session.document.primary : session.document.selection.character;
  Status status = editor::exportCharacterFile(session.document, id, session.log, path);
  if (status) {
    session.history.markSaved();
    session.preferences.addRecentFile(path);
  }
  return status;
}

Status undo(StudioSession& session) {
  const std::string label = session.history.undoLabel();
  if (!session.history.undo(session.document)) {
    return makeError(ErrorCode::kUsage, "expected an edit to undo, found none");
  }
  session.log.info("undid " + label);
  return {};
}

Status redo(StudioSession& session) {
  const std::string label = session.history.redoLabel();
  if (!session.history.redo(session.document)) {
    return makeError(ErrorCode::kUsage, "expected an undone edit to redo, found none");
  }
  session.log.info("redid " + label);
  return {};
}

editor::Selection pickAt(StudioSession& session, const editor::Ray& ray) {
  const editor::JointPick joint = session.viewport.pickJoint(ray);
  if (joint.hit()) return editor::Selection{joint.character, joint.joint};
  const editor::MeshPick mesh = session.viewport.pickMesh(ray);
  if (mesh.hit()) return editor::Selection{mesh.character, mesh.joint};
  return {};
}

Status selectAt(StudioSession& session, float x, float y) {
  const editor::Ray ray = session.camera.rayThrough(x, y, session.viewportWidth, session.viewportHeight);
  const editor::Selection selection = pickAt(session, ray);
  if (selection == session.document.selection) return {};
  return session.history.execute(session.document, std::make_unique<editor::Select>(selection));
}

Status selectJoint(StudioSession& session, editor::CharacterId id, const std::string& jointName) {
  const editor::DocumentCharacter* character = session.document.find(id);
  if (character == nullptr) {
    return makeError(ErrorCode::kUsage,
                     "expected an open character with id " + std::to_string(id) + ", found none");
  }
  editor::Selection selection{id, -1};
  if (!jointName.empty()) {
    selection.joint =
        character->character.skeletons.empty() ? -1 : character->character.skeletons[0].findJoint(jointName);
    if (selection.joint < 0) {
      return makeError(ErrorCode::kUsage, "expected a joint called '" + jointName + "' in " +
                                              character->character.name + ", found none");
    }
  }
  return session.history.execute(session.document, std::make_unique<editor::Select>(selection));
}

void frameAll(StudioSession& session) {
  const Eigen::AlignedBox3f box = session.viewport.bounds();
  if (box.isEmpty()) return;
  session.camera.frame(
      box, static_cast<float>(session.viewportWidth) / static_cast<float>(session.viewportHeight));
}

void frameSelection(StudioSession& session) {
  const editor::Selection& selection = session.document.selection;
  const editor::PosedCharacter* posed = session.viewport.find(selection.character);
  if (posed == nullptr) {
    frameAll(session);
    return;
  }
  const float aspect = static_cast<float>(session.viewportWidth) / static_cast<float>(session.viewportHeight);
  if (selection.joint >= 0 && selection.joint < static_cast<int>(posed->joints.size())) {
    const Vec3 joint = posed->joints[selection.joint];
    const float reach = 0.15f * std::max(posed->bounds.sizes().maxCoeff(), 0.1f);
    session.camera.frame(Eigen::AlignedBox3f(joint - Vec3::Constant(reach), joint + Vec3::Constant(reach)),
                         aspect);
  } else if (!posed->bounds.isEmpty()) {
    session.camera.frame(posed->bounds, aspect);
  }
}

void snapView(StudioSession& session, editor::SnapView view, bool opposite) {
  session.camera.snap(view, opposite);
}

Status addIkChain(StudioSession& session, editor::CharacterId id, const std::string& root,
                  const std::string& effector, std::optional<SolverKind> solver) {
  session.tools.ikChainRoot = {};
  const editor::DocumentCharacter* character = session.document.find(id);
  if (character == nullptr) {
    return makeError(ErrorCode::kUsage,
                     "expected an open character with id " + std::to_string(id) + ", found none");
  }
  Result<IkChain> chain = editor::makeEditorChain(*character, root, effector, SolverKind::kFabrik);
  if (!chain) {
    session.log.error(chain.error().toString());
    return chain.error();
  }
  chain->solver = solver ? *solver : chain->joints.size() == 3 ? SolverKind::kTwoBone : SolverKind::kFabrik;
  Status status =
      session.history.execute(session.document, std::make_unique<editor::AddIkChain>(id, std::move(*chain)));
  if (!status) session.log.error(status.error().toString());
  return status;
}

void updateViewport(StudioSession& session) {
  if (Status status = session.viewport.update(session.document, session.playback.time, session.highlights);
      !status) {
    session.log.error(status.error().toString());
  }
  if (session.framePending && !session.viewport.bounds().isEmpty()) {
    frameAll(session);
    session.framePending = false;
  }
}

}  // namespace rigforge::studio
