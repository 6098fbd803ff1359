#include "studio_script.hpp"

#include <cmath>
#include <memory>

#include "rigforge/document/json_document.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/ik_edit.hpp"
#include "rigforge/editor/joint_edit.hpp"
#include "rigforge/editor/pose_keys.hpp"
#include "rigforge/editor/retarget_commands.hpp"
#include "studio_actions.hpp"
#include "studio_jobs.hpp"
#include "studio_retarget.hpp"
#include "studio_viewport_tools.hpp"

namespace rigforge::studio {
namespace {

constexpr int kScriptVersion = 1;
constexpr float kScriptDegrees = 0.0174532925f;

Result<editor::SnapView> scriptSnapView(const std::string& name, const std::string& file,
                                        const std::string& place) {
  if (name == "front") return editor::SnapView::kFront;
  if (name == "right") return editor::SnapView::kRight;
  if (name == "top") return editor::SnapView::kTop;
  return makeError(ErrorCode::kUsage, "expected \"front\", \"right\" or \"top\", found \"" + name + "\"",
                   file, place + "/view");
}

Status scriptRunCommand(StudioSession& session, std::unique_ptr<editor::Command> command) {
  return session.history.execute(session.document, std::move(command));
}

nlohmann::json scriptVector(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

Vec2 scriptPixel(const StudioSession& session, const Vec3& world) {
  const Vec3 pixel = session.camera.project(world, session.viewportWidth, session.viewportHeight);
  return Vec2(pixel.x(), pixel.y());
}

// A left-button drag through the viewport's tools, as the mouse does it; an error when the press is on no
// handle.
Status scriptDrag(StudioSession& session, const Vec2& from, const Vec2& to, int steps) {
  updateViewport(session);
  if (!pressTool(session, from)) {
    return makeError(ErrorCode::kUsage, "expected an IK handle or a gizmo handle at pixel " +
                                            std::to_string(from.x()) + "," + std::to_string(from.y()) +
                                            ", found none");
  }
  for (int step = 1; step <= steps; ++step) {
    dragTool(session, from + (to - from) * (static_cast<float>(step) / static_cast<float>(steps)));
  }
  releaseTool(session);
  return {};
}

// A limb of the pairing's source or target named by its label ("leg.L") or "ROOT>EFFECTOR".
Result<ChainEnds> scriptLimb(const editor::RetargetPairing& pairing, bool source, const std::string& name,
                             const std::string& file, const std::string& place) {
  const std::vector<editor::PairingLimb>& limbs = source ? pairing.sourceLimbs : pairing.targetLimbs;
  for (const editor::PairingLimb& limb : limbs) {
    if (name == toString(limb.label) || name == limb.ends.root + ">" + limb.ends.effector) return limb.ends;
  }
  std::string known;
  for (const editor::PairingLimb& limb : limbs)
    known += (known.empty() ? "" : ", ") + std::string(toString(limb.label));
  return makeError(ErrorCode::kUsage,
                   "expected a " + std::string(source ? "source" : "target") + " limb (" + known +
                       "), found \"" + name + "\"",
                   file, place);
}

nlohmann::json scriptRetargetState(const StudioSession& session) {
  const editor::RetargetSetup& setup = session.document.retarget;
  nlohmann::json state = {{"mapOrigin", setup.map ? setup.mapOrigin : "automatic"},
                          {"limbScale", setup.limbScale},
                          {"rootScale", setup.rootScale},
                          {"contacts", setup.contacts},
                          {"ik", setup.ik},
                          {"solver", setup.solver ? toString(*setup.solver) : "default"},
                          {"pairingError", session.pairingError}};
  if (session.pairing) {
    nlohmann::json pairs = nlohmann::json::array();
    for (const ChainPair& pair : editor::effectiveChainMap(session.document, *session.pairing).pairs) {
      pairs.push_back({{"label", toString(pair.label)},
                       {"source", pair.sourceRoot + ">" + pair.sourceEffector},
                       {"target", pair.targetRoot + ">" + pair.targetEffector},
                       {"score", pair.score}});
    }
    state["pairs"] = pairs;
  }
  nlohmann::json results = nlohmann::json::array();
  for (const editor::DocumentCharacter& each : session.document.characters) {
    if (!each.retargeted) continue;
    results.push_back({{"id", each.id},
                       {"run", each.retargeted->run},
                       {"label", each.retargeted->label},
                       {"source", each.retargeted->source},
                       {"target", each.retargeted->target},
                       {"metrics", toJson(each.retargeted->metrics)}});
  }
  state["results"] = results;
  return state;
}

}  // namespace

Result<StudioScript> StudioScript::load(const std::string& path) {
  Result<JsonDocument> document = loadJsonDocument(path, "studio-script", kScriptVersion);
  if (!document) return document.error();
  const nlohmann::json& actions = document->body.value("actions", nlohmann::json());
  if (!actions.is_array()) {
    return makeError(ErrorCode::kParse, "expected an array of actions", path, "/actions");
  }
  StudioScript script;
  script.path_ = path;
  for (size_t a = 0; a < actions.size(); ++a) {
    if (!actions[a].is_object() || !actions[a].contains("do") || !actions[a]["do"].is_string()) {
      return makeError(ErrorCode::kParse, "expected an object with a \"do\" string", path,
                       "/actions/" + std::to_string(a));
    }
    script.actions_.push_back(actions[a]);
  }
  return script;
}

ScriptEffect StudioScript::step(StudioSession& session) {
  ScriptEffect effect;
  if (finished()) return effect;
  // A job (retarget, rig, weights) ends before the next action; the script stops if it failed.
  const bool cancelNext = next_ < actions_.size() && actions_[next_].value("do", "") == "cancel-job";
  if (jobRunning(session) && !cancelNext) return effect;
  if (session.jobFailed) {
    session.jobFailed = false;
    status_ =
        makeError(ErrorCode::kInvalidData,
                  "expected the background job of the action before to succeed, it failed (see the log)",
                  path_, "/actions/" + std::to_string(next_ - 1));
    return effect;
  }
  if (waitFrames_ > 0) {
    --waitFrames_;
    return effect;
  }
  const std::string place = "/actions/" + std::to_string(next_);
  status_ = run(session, actions_[next_], place, effect);
  if (!status_) {
    Error error = status_.error();
    if (error.file.empty() || error.file == path_) {
      error.file = path_;
      if (error.location.empty()) error.location = place;
    } else {
      error.message = path_ + ":" + place + ": " + error.message;
    }
    status_ = error;
    session.log.error(error.toString());
  }
  ++next_;
  return effect;
}

Status StudioScript::run(StudioSession& session, const nlohmann::json& action, const std::string& place,
                         ScriptEffect& effect) {
  JsonFieldReader reader(action, place, path_);
  const std::string verb = reader.require<std::string>("do");
  const auto character = [&]() -> editor::CharacterId {
    return reader.require<editor::CharacterId>("character");
  };
  Status status;
  if (verb == "open") {
    const std::string file = reader.require<std::string>("path");
    if (!reader.status()) return reader.status();
    status = openFile(session, file);
  } else if (verb == "select") {
    const editor::CharacterId id = character();
    const std::string joint = reader.get<std::string>("joint", "");
    if (!reader.status()) return reader.status();
    status = selectJoint(session, id, joint);
  } else if (verb == "select-none") {
    status = scriptRunCommand(session, std::make_unique<editor::Select>(editor::Selection{}));
  } else if (verb == "click") {
    const float x = reader.require<float>("x");
    const float y = reader.require<float>("y");
    if (!reader.status()) return reader.status();
    updateViewport(session);
    status = selectAt(session, x, y);
  } else if (verb == "undo") {
    status = undo(session);
  } else if (verb == "redo") {
    status = redo(session);
  } else if (verb == "snap") {
    Result<editor::SnapView> view = scriptSnapView(reader.require<std::string>("view"), path_, place);
    const bool opposite = reader.get<bool>("opposite", false);
    if (!reader.status()) return reader.status();
    if (!view) return view.error();
    snapView(session, *view, opposite);
  } else if (verb == "orthographic") {
    session.camera.orthographic = reader.get<bool>("on", true);
  } else if (verb == "orbit") {
    session.camera.orbit(reader.get<float>("yaw", 0.0f) * kScriptDegrees,
                         reader.get<float>("pitch", 0.0f) * kScriptDegrees);
  } else if (verb == "zoom") {
    session.camera.zoom(reader.require<float>("steps"));
  } else if (verb == "frame") {
    updateViewport(session);
    frameSelection(session);
  } else if (verb == "frame-all") {
    updateViewport(session);
    frameAll(session);
  } else if (verb == "show-clip") {
    const editor::CharacterId id = character();
    const int clip = reader.require<int>("clip");
    if (!reader.status()) return reader.status();
    status = scriptRunCommand(session, std::make_unique<editor::ShowClip>(id, clip));
  } else if (verb == "set-role") {
    const editor::CharacterId id = character();
    const std::string role = reader.require<std::string>("role");
    if (!reader.status()) return reader.status();
    if (role != "source" && role != "target") {
      return makeError(ErrorCode::kUsage, "expected \"source\" or \"target\", found \"" + role + "\"", path_,
                       place + "/role");
    }
    status = scriptRunCommand(
        session, std::make_unique<editor::SetRole>(id, role == "source" ? editor::CharacterRole::kPrimary
                                                                        : editor::CharacterRole::kSecondary));
  } else if (verb == "visibility") {
    const editor::CharacterId id = character();
    const bool visible = reader.require<bool>("visible");
    if (!reader.status()) return reader.status();
    status = scriptRunCommand(session, std::make_unique<editor::SetVisibility>(id, visible));
  } else if (verb == "close") {
    const editor::CharacterId id = character();
    if (!reader.status()) return reader.status();
    status = scriptRunCommand(session, std::make_unique<editor::RemoveCharacter>(id));
  } else if (verb == "seek" || verb == "play" || verb == "pause" || verb == "step") {
    const TimelineRange range = timelineRange(session);
    if (verb == "seek") session.playback.seek(reader.require<float>("time"), range.start, range.end);
    if (verb == "play") session.playback.playing = true;
    if (verb == "pause") session.playback.playing = false;
    if (verb == "step")
      session.playback.step(reader.require<int>("frames"), range.fps, range.start, range.end);
  } else if (verb == "play-for") {
    // Plays `seconds` of wall clock at once (a script runs frames as fast as it can).
    const TimelineRange range = timelineRange(session);
    const float seconds = reader.require<float>("seconds");
    if (!reader.status()) return reader.status();
    session.playback.playing = true;
    session.playback.advance(seconds, range.start, range.end);
  } else if (verb == "set-joint-location") {
    const editor::CharacterId id = character();
    const std::string joint = reader.require<std::string>("joint");
    const std::vector<float> location = reader.require<std::vector<float>>("location");
    if (!reader.status()) return reader.status();
    const editor::DocumentCharacter* each = session.document.find(id);
    const int index = each == nullptr || each->character.skeletons.empty()
                          ? -1
                          : each->character.skeletons[0].findJoint(joint);
    if (index < 0 || location.size() != 3) {
      return makeError(ErrorCode::kUsage, "expected an open character's joint and three numbers", path_,
                       place);
    }
    Transform rest = each->character.skeletons[0].restPose[index];
    rest.translation = Vec3(location[0], location[1], location[2]);
    status = scriptRunCommand(session, std::make_unique<editor::SetJointRest>(id, index, rest));
  } else if (verb == "tab") {
    const std::string name = reader.require<std::string>("name");
    if (!reader.status()) return reader.status();
    const PropertiesTab tab = name == "inspector"  ? PropertiesTab::kInspector
                              : name == "retarget" ? PropertiesTab::kRetarget
                              : name == "ik"       ? PropertiesTab::kIk
                              : name == "rig"      ? PropertiesTab::kRig
                                                   : PropertiesTab::kNone;
    if (tab == PropertiesTab::kNone) {
      return makeError(ErrorCode::kUsage,
                       "expected \"inspector\", \"retarget\", \"ik\" or \"rig\", found \"" + name + "\"",
                       path_, place + "/name");
    }
    session.bringTabForward = tab;
  } else if (verb == "retarget") {
    status = retargetNow(session);
  } else if (verb == "retarget-options") {
    editor::RetargetSetup setup = session.document.retarget;
    setup.limbScale = reader.get<float>("limbScale", setup.limbScale);
    setup.rootScale = reader.get<float>("rootScale", setup.rootScale);
    setup.contacts = reader.get<bool>("contacts", setup.contacts);
    setup.inPlace = reader.get<bool>("inPlace", setup.inPlace);
    setup.ik = reader.get<bool>("ik", setup.ik);
    setup.smoothing = reader.get<bool>("smoothing", setup.smoothing);
    const std::string solver = reader.get<std::string>("solver", "");
    const nlohmann::json chainScales = reader.get<nlohmann::json>("chainLimbScale", nlohmann::json::object());
    if (!reader.status()) return reader.status();
    if (!chainScales.is_object()) {
      return makeError(ErrorCode::kUsage, "expected an object of limb labels and scales", path_,
                       place + "/chainLimbScale");
    }
    for (const auto& [name, value] : chainScales.items()) {
      const std::optional<LimbLabel> label = parseLimbLabel(name);
      if (!label || !value.is_number()) {
        return makeError(ErrorCode::kUsage,
                         "expected a limb label (arm.L, leg.R, …) and a number, found \"" + name + "\"",
                         path_, place + "/chainLimbScale/" + name);
      }
      std::erase_if(setup.chainLimbScales, [&](const auto& entry) { return entry.first == *label; });
      setup.chainLimbScales.emplace_back(*label, value.get<float>());
    }
    if (solver == "default") {
      setup.solver.reset();
    } else if (!solver.empty()) {
      setup.solver = parseSolverKind(solver);
      if (!setup.solver) {
        return makeError(ErrorCode::kUsage,
                         "expected an IK solver name or \"default\", found \"" + solver + "\"", path_,
                         place + "/solver");
      }
    }
    status = scriptRunCommand(session, std::make_unique<editor::SetRetargetSetup>(setup, "Retarget options"));
  } else if (verb == "map-source" || verb == "map-drop") {
    if (Status ready = ensurePairing(session); !ready) return ready;
    Result<ChainEnds> target =
        scriptLimb(*session.pairing, false, reader.require<std::string>("target"), path_, place + "/target");
    if (!reader.status()) return reader.status();
    if (!target) return target.error();
    if (verb == "map-drop") {
      status = dropChainPair(session, *target);
    } else {
      Result<ChainEnds> source =
          scriptLimb(*session.pairing, true, reader.require<std::string>("source"), path_, place + "/source");
      if (!reader.status()) return reader.status();
      if (!source) return source.error();
      status = setChainSource(session, *target, *source);
    }
  } else if (verb == "map-auto") {
    status = useAutomaticChainMap(session);
  } else if (verb == "map-load" || verb == "map-save") {
    const std::string file = reader.require<std::string>("path");
    if (!reader.status()) return reader.status();
    status = verb == "map-load" ? loadChainMapFile(session, file) : saveChainMapFile(session, file);
  } else if (verb == "ik-chain") {
    const editor::CharacterId id = character();
    const std::string root = reader.require<std::string>("root");
    const std::string effector = reader.require<std::string>("effector");
    const std::string solver = reader.get<std::string>("solver", "");
    if (!reader.status()) return reader.status();
    std::optional<SolverKind> kind;
    if (!solver.empty() && !(kind = parseSolverKind(solver))) {
      return makeError(ErrorCode::kUsage, "expected an IK solver name, found \"" + solver + "\"", path_,
                       place + "/solver");
    }
    status = addIkChain(session, id, root, effector, kind);
  } else if (verb == "ik-drag") {
    // Drags the handle of chain `chain` of the selected character by `by` (world metres, in the view plane)
    // in `steps` mouse moves, as the mouse would.
    const int chain = reader.require<int>("chain");
    const std::vector<float> by = reader.require<std::vector<float>>("by");
    const int steps = reader.get<int>("steps", 10);
    if (!reader.status()) return reader.status();
    const editor::DocumentCharacter* selected = session.document.find(session.document.selection.character);
    if (selected == nullptr || chain < 0 || chain >= static_cast<int>(selected->ik.chains.size()) ||
        by.size() != 3 || steps < 1) {
      return makeError(ErrorCode::kUsage,
                       "expected a chain of the selected character, by [x, y, z] and steps ≥ 1", path_,
                       place);
    }
    const Vec3 effector = editor::shownJointWorld(
                              *selected, selected->ik.chains[static_cast<size_t>(chain)].chain.joints.back(),
                              session.playback.time)
                              .translation;
    status = scriptDrag(session, scriptPixel(session, effector),
                        scriptPixel(session, effector + Vec3(by[0], by[1], by[2])), steps);
  } else if (verb == "ik-limit") {
    // A limit on a joint of chain `chain` of the selected character: a cone (`angle`), a hinge (`min`, `max`
    // about the joint's rest X) or a twist (`min`, `max`), angles in degrees.
    const int chain = reader.require<int>("chain");
    const std::string joint = reader.require<std::string>("joint");
    const std::string kind = reader.require<std::string>("kind");
    const float angle = reader.get<float>("angle", 45.0f);
    const float low = reader.get<float>("min", -90.0f);
    const float high = reader.get<float>("max", 90.0f);
    if (!reader.status()) return reader.status();
    const editor::DocumentCharacter* selected = session.document.find(session.document.selection.character);
    if (selected == nullptr || chain < 0 || chain >= static_cast<int>(selected->ik.chains.size())) {
      return makeError(ErrorCode::kUsage, "expected a chain of the selected character", path_,
                       place + "/chain");
    }
    if (kind != "cone" && kind != "hinge" && kind != "twist") {
      return makeError(ErrorCode::kUsage, "expected cone, hinge or twist, found \"" + kind + "\"", path_,
                       place + "/kind");
    }
    IkChain edited = selected->ik.chains[static_cast<size_t>(chain)].chain;
    JointConstraint limit;
    limit.joint = selected->character.skeletons[0].findJoint(joint);
    limit.kind = kind == "cone"    ? ConstraintKind::kBallSocket
                 : kind == "hinge" ? ConstraintKind::kHinge
                                   : ConstraintKind::kTwist;
    if (kind == "hinge") limit.axis = Vec3::UnitX();
    limit.coneAngle = angle * kScriptDegrees;
    limit.minAngle = low * kScriptDegrees;
    limit.maxAngle = high * kScriptDegrees;
    edited.constraints.push_back(limit);
    status = scriptRunCommand(
        session, std::make_unique<editor::SetIkChain>(selected->id, chain, edited, "Joint limit"));
  } else if (verb == "gizmo") {
    const std::string mode = reader.get<std::string>("mode", "translate");
    const std::string space = reader.get<std::string>("space", "world");
    if (!reader.status()) return reader.status();
    if (mode != "translate" && mode != "rotate" && mode != "scale") {
      return makeError(ErrorCode::kUsage, "expected translate, rotate or scale, found \"" + mode + "\"",
                       path_, place + "/mode");
    }
    session.tools.gizmoShown = true;
    session.tools.gizmoMode = mode == "translate" ? editor::GizmoMode::kTranslate
                              : mode == "rotate"  ? editor::GizmoMode::kRotate
                                                  : editor::GizmoMode::kScale;
    session.tools.gizmoSpace = space == "local" ? editor::GizmoSpace::kLocal : editor::GizmoSpace::kWorld;
  } else if (verb == "drag") {
    // A left-button drag in the viewport from `from` to `to` (viewport pixels) in `steps` moves.
    const std::vector<float> from = reader.require<std::vector<float>>("from");
    const std::vector<float> to = reader.require<std::vector<float>>("to");
    const int steps = reader.get<int>("steps", 10);
    if (!reader.status()) return reader.status();
    if (from.size() != 2 || to.size() != 2 || steps < 1) {
      return makeError(ErrorCode::kUsage, "expected from [x, y], to [x, y] and steps ≥ 1", path_, place);
    }
    status = scriptDrag(session, Vec2(from[0], from[1]), Vec2(to[0], to[1]), steps);
  } else if (verb == "set-key" || verb == "delete-key") {
    const editor::Selection& selection = session.document.selection;
    const editor::DocumentCharacter* selected = session.document.find(selection.character);
    if (selected == nullptr || selection.joint < 0) {
      return makeError(ErrorCode::kUsage, "expected a selected joint", path_, place);
    }
    if (verb == "set-key") {
      const Pose pose = editor::shownPose(*selected, session.playback.time);
      status = scriptRunCommand(session,
                                std::make_unique<editor::SetPoseKeys>(
                                    selected->id, session.playback.time,
                                    std::vector<editor::JointKey>{
                                        {selection.joint, pose.local[static_cast<size_t>(selection.joint)]}},
                                    "Set key"));
    } else {
      status =
          scriptRunCommand(session, std::make_unique<editor::DeleteKeys>(selected->id, session.playback.time,
                                                                         std::vector<int>{selection.joint}));
    }
  } else if (verb == "show-weights") {
    session.highlights.weightsOfSelection = reader.get<bool>("on", true);
  } else if (verb == "rig" || verb == "recompute-weights") {
    const editor::CharacterId id = character();
    const std::string method = reader.get<std::string>("weights", "heat");
    const std::string profile = reader.get<std::string>("profile", "mixamo");
    const std::string rigger = reader.get<std::string>("rigger", "native");
    if (!reader.status()) return reader.status();
    const std::optional<WeightsMethod> weights = parseWeightsMethod(method);
    if (!weights) {
      return makeError(ErrorCode::kUsage, "expected heat, voxel or nearest, found \"" + method + "\"", path_,
                       place + "/weights");
    }
    status = verb == "rig" ? startRig(session, id, rigger, profile, *weights)
                           : startWeights(session, id, *weights);
  } else if (verb == "cancel-job") {
    if (session.job) session.job->cancel();
  } else if (verb == "export") {
    const std::string file = reader.require<std::string>("path");
    if (!reader.status()) return reader.status();
    status = exportSelected(session, file);
  } else if (verb == "screenshot") {
    effect.screenshotPath = reader.require<std::string>("path");
  } else if (verb == "wait") {
    waitFrames_ = reader.get<int>("frames", 1);
  } else if (verb == "quit") {
    session.quitAsked = true;
  } else {
    return makeError(ErrorCode::kUsage, "expected a known action, found \"" + verb + "\"", path_,
                     place + "/do");
  }
  if (!reader.status()) return reader.status();
  return status;
}

nlohmann::json describeSession(const StudioSession& session) {
  nlohmann::json characters = nlohmann::json::array();
  for (const editor::DocumentCharacter& each : session.document.characters) {
    int joints = 0;
    for (const Skeleton& skeleton : each.character.skeletons) joints += skeleton.jointCount();
    nlohmann::json chains = nlohmann::json::array();
    for (const ArmatureChain& entry : each.ik.chains) {
      const int effector = entry.chain.joints.back();
      chains.push_back(
          {{"name", entry.chain.name},
           {"solver", toString(entry.chain.solver)},
           {"limits", entry.chain.constraints.size()},
           {"effector",
            scriptVector(editor::shownJointWorld(each, effector, session.playback.time).translation)}});
    }
    characters.push_back({{"id", each.id},
                          {"ik", chains},
                          {"name", each.character.name},
                          {"path", each.path},
                          {"visible", each.visible},
                          {"clip", each.clip},
                          {"joints", joints},
                          {"meshes", each.character.meshes.size()},
                          {"clips", each.character.clips.size()},
                          {"placement", scriptVector(each.placement)}});
  }
  const editor::Selection& selection = session.document.selection;
  nlohmann::json selected = {{"character", selection.character}, {"joint", selection.joint}};
  const editor::DocumentCharacter* owner = session.document.find(selection.character);
  if (owner != nullptr && selection.joint >= 0 && !owner->character.skeletons.empty()) {
    selected["jointName"] = owner->character.skeletons[0].jointNames[selection.joint];
    selected["rest"] = scriptVector(owner->character.skeletons[0].restPose[selection.joint].translation);
    if (const editor::PosedCharacter* posed = session.viewport.find(selection.character);
        posed != nullptr && selection.joint < static_cast<int>(posed->joints.size())) {
      const Vec3 world = posed->joints[selection.joint];
      const Vec3 pixel = session.camera.project(world, session.viewportWidth, session.viewportHeight);
      selected["world"] = scriptVector(world);
      selected["windowPixel"] = {session.viewportOrigin[0] + pixel.x(),
                                 session.viewportOrigin[1] + pixel.y()};
    }
  }
  nlohmann::json log = nlohmann::json::array();
  for (const editor::LogMessage& message : session.log.messages()) {
    log.push_back({{"level", editor::toString(message.level)}, {"text", message.text}});
  }
  return {{"characters", characters},
          {"selection", selected},
          {"primary", session.document.primary},
          {"secondary", session.document.secondary},
          {"history",
           {{"undo", session.history.undoCount()},
            {"canRedo", session.history.canRedo()},
            {"modified", session.history.modified()},
            {"undoLabel", session.history.undoLabel()}}},
          {"playback", {{"time", session.playback.time}, {"playing", session.playback.playing}}},
          {"quitAsked", session.quitAsked},
          {"retarget", scriptRetargetState(session)},
          {"camera",
           {{"yaw", session.camera.yaw},
            {"pitch", session.camera.pitch},
            {"distance", session.camera.distance},
            {"target", scriptVector(session.camera.target)},
            {"orthographic", session.camera.orthographic}}},
          {"viewport",
           {{"x", session.viewportOrigin[0]},
            {"y", session.viewportOrigin[1]},
            {"width", session.viewportWidth},
            {"height", session.viewportHeight}}},
          {"log", log}};
}

}  // namespace rigforge::studio
