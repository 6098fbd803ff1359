#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "json_values.hpp"
#include "names.hpp"
#include "progress.hpp"
#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "rigforge/retarget/retarget_side.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// What `retarget` returns: the retargeted character with the retargeter and its record, and the metrics
// computed from them.
struct RetargetOutcome {
  CharacterRetarget retarget;
  RetargetMetrics metrics;
};

constexpr const char* kSolverNames =
    "two-bone, fabrik, ccd, jacobian-transpose, pseudo-inverse, dls, sdls, hybrid, …";

ReferencePoseChoice referencePoseOf(const std::string& text, const std::string& what) {
  return parseName(text, parseReferencePoseChoice, what, "'auto', 'rest', 'first' or a frame number");
}

// A frames × count × 3 view of Vec3 records (frame-major), read-only, kept alive by `owner`.
py::array framesView(const std::vector<Vec3>& values, int frames, py::handle owner) {
  const py::ssize_t count = frames == 0 ? 0 : static_cast<py::ssize_t>(values.size()) / frames;
  py::array view(py::dtype::of<float>(), {static_cast<py::ssize_t>(frames), count, py::ssize_t{3}},
                 {static_cast<py::ssize_t>(count * sizeof(Vec3)), static_cast<py::ssize_t>(sizeof(Vec3)),
                  static_cast<py::ssize_t>(sizeof(float))},
                 values.empty() ? nullptr : values.front().data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

// A frames × joints × N view of one part of Transform records: `offset` bytes into each Transform.
py::array transformPartView(const std::vector<Transform>& values, int frames, std::size_t offset, int columns,
                            py::handle owner) {
  // Poses not kept (options.bake.recordPoses off) are an empty (0, 0, columns) array.
  if (values.empty()) frames = 0;
  const py::ssize_t joints = frames == 0 ? 0 : static_cast<py::ssize_t>(values.size()) / frames;
  const char* base = values.empty() ? nullptr : reinterpret_cast<const char*>(values.data()) + offset;
  py::array view(py::dtype::of<float>(), {static_cast<py::ssize_t>(frames), joints, py::ssize_t{columns}},
                 {static_cast<py::ssize_t>(joints * sizeof(Transform)),
                  static_cast<py::ssize_t>(sizeof(Transform)), static_cast<py::ssize_t>(sizeof(float))},
                 reinterpret_cast<const float*>(base), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

py::array perFrameView(const std::vector<float>& values, int frames, py::handle owner) {
  const std::size_t count = frames == 0 ? 0 : values.size() / static_cast<std::size_t>(frames);
  return viewOf(values.data(), static_cast<std::size_t>(frames), count, count * sizeof(float), owner, false);
}

void bindOptions(py::module_& module) {
  py::class_<RootMotionOptions>(module, "RootMotionOptions",
                                "Step 3: the target's root (pelvis) translation.")
      .def(py::init<>())
      .def_readwrite("in_place", &RootMotionOptions::inPlace,
                     "keep the pelvis over its rest footprint (horizontal translation removed)")
      .def_readwrite(
          "root_scale", &RootMotionOptions::rootScale,
          "translation scale = lerp(1, hip-height ratio, root_scale): 0 copies the source's metres");

  py::class_<IkCleanupOptions>(module, "IkCleanupOptions",
                               "Step 5: IK cleanup per matched arm, leg and spine chain.")
      .def(py::init<>())
      .def_readwrite("enabled", &IkCleanupOptions::enabled, "run the IK cleanup")
      .def_property(
          "solver",
          [](const IkCleanupOptions& o) -> std::optional<std::string> {
            if (!o.solver) return std::nullopt;
            return std::string(toString(*o.solver));
          },
          [](IkCleanupOptions& o, const std::optional<std::string>& name) {
            if (!name) {
              o.solver.reset();
              return;
            }
            o.solver = parseName(*name, parseSolverKind, "ik.solver",
                                 std::string("a solver name (") + kSolverNames + ")");
          },
          "one solver for every chain by name, or None: two-bone for arms and legs with a two-bone core, "
          "other_solver for the rest")
      .def_property(
          "other_solver", [](const IkCleanupOptions& o) { return std::string(toString(o.otherSolver)); },
          [](IkCleanupOptions& o, const std::string& name) {
            o.otherSolver = parseName(name, parseSolverKind, "ik.other_solver",
                                      std::string("a solver name (") + kSolverNames + ")");
          },
          "solver of the spine and of chains without a two-bone core")
      .def_readwrite("settings", &IkCleanupOptions::settings, "SolverSettings passed to every solver")
      .def_readwrite("parameters", &IkCleanupOptions::parameters,
                     "SolveParameters: stopping rules of every solve")
      .def_readwrite("warm_start", &IkCleanupOptions::warmStart,
                     "start each frame from the imitated pose plus the previous frame's IK correction")
      .def_readwrite("spine", &IkCleanupOptions::spine, "also solve the spine chain (effector: the chest)")
      .def_readwrite("keep_effector_orientation", &IkCleanupOptions::keepEffectorOrientation,
                     "give the effector (hand, ankle) back the world orientation imitation gave it");

  py::class_<ContactOptions>(
      module, "ContactOptions",
      "Step 6: foot contacts, detected on the source's ankles, pinned on the target's. "
      "Heights are × body height, speeds body heights per second, times seconds.")
      .def(py::init<>())
      .def_readwrite("enabled", &ContactOptions::enabled,
                     "pin the target's feet (contacts are reported either way)")
      .def_readwrite("height_on", &ContactOptions::heightOn,
                     "contact starts below this height above the foot's floor, × body height")
      .def_readwrite("height_off", &ContactOptions::heightOff, "and ends above this one (hysteresis)")
      .def_readwrite("speed_on", &ContactOptions::speedOn,
                     "contact starts below this ankle speed, body heights per second")
      .def_readwrite("speed_off", &ContactOptions::speedOff, "and ends above this one")
      .def_readwrite("min_duration", &ContactOptions::minDuration, "seconds: shorter contacts are dropped")
      .def_readwrite("blend_time", &ContactOptions::blendTime, "seconds of blending into and out of each pin")
      .def_readwrite("clamp_to_floor", &ContactOptions::clampToFloor,
                     "no hand or foot below the target's floor")
      .def_readwrite("lower_to_reach", &ContactOptions::lowerToReach,
                     "lower the pelvis where a planted foot's pin is beyond the leg's reach")
      .def_readwrite("map_floor", &ContactOptions::mapFloor,
                     "put the source's floor on the target's (its soles at rest) for a skinned target");

  py::class_<SmoothingOptions>(module, "SmoothingOptions",
                               "Step 7: temporal filtering of the IK corrections.")
      .def(py::init<>())
      .def_readwrite("enabled", &SmoothingOptions::enabled, "smooth the IK corrections")
      .def_readwrite("sigma", &SmoothingOptions::sigma, "Gaussian width in frames (window ±3 sigma)");

  py::class_<BakeOptions>(module, "BakeOptions", "Step 8: the baked clip.")
      .def(py::init<>())
      .def_readwrite("fps", &BakeOptions::fps,
                     "> 0: resample at this rate; 0: keys at the source's frame times")
      .def_readwrite("clip_name", &BakeOptions::clipName, "empty: the source clip's name")
      .def_readwrite("keep_target_clips", &BakeOptions::keepTargetClips, "keep the target's own clips too")
      .def_readwrite("record_poses", &BakeOptions::recordPoses,
                     "also keep every frame's local poses in the record (imitated_local_*, final_local_*)");

  py::class_<RetargetOptions>(
      module, "RetargetOptions",
      "Every choice of the retargeting pipeline, one attribute per step (defaults suited "
      "to humanoids; the same as `rigforge retarget`'s).")
      .def(py::init<>())
      .def_readwrite("align_body_frames", &RetargetOptions::alignBodyFrames,
                     "step 1: rotate the source's body frame (up, facing) onto the target's")
      .def_readwrite("rest_alignment", &RetargetOptions::restAlignment,
                     "step 1: per-joint rotation from target to source rest bone directions")
      .def_property(
          "indexing", [](const RetargetOptions& o) { return std::string(toString(o.indexing)); },
          [](RetargetOptions& o, const std::string& name) {
            o.indexing =
                parseName(name, parseJointIndexing, "indexing", "'index', 'arc-length' or 'nearest'");
          },
          "step 2: how a target joint picks its source joints: 'index', 'arc-length' or 'nearest'")
      .def_readwrite("key_joint_anchors", &RetargetOptions::keyJointAnchors,
                     "step 2: map hip/knee/ankle and shoulder/elbow/wrist onto each other")
      .def_readwrite("root", &RetargetOptions::root, "RootMotionOptions (step 3)")
      .def_readwrite("limb_scale", &RetargetOptions::limbScale,
                     "step 4: effector scale lerp(1, target/source chain length, limb_scale)")
      .def_property(
          "limb_scale_by_label",
          [](const RetargetOptions& o) {
            py::dict out;
            for (const auto& entry : o.limbScaleByLabel) out[py::str(toString(entry.first))] = entry.second;
            return out;
          },
          [](RetargetOptions& o, const py::dict& scales) {
            std::vector<std::pair<LimbLabel, float>> parsed;
            for (const auto& [key, value] : scales) {
              parsed.emplace_back(parseName(key.cast<std::string>(), parseLimbLabel, "limb_scale_by_label",
                                            "a limb label ('arm.L', 'leg.R', 'spine', …)"),
                                  value.cast<float>());
            }
            o.limbScaleByLabel = std::move(parsed);
          },
          "step 4 per chain: {'arm.L': 0.5, …}, over limb_scale for chains with those labels")
      .def_readwrite("ik", &RetargetOptions::ik, "IkCleanupOptions (step 5)")
      .def_readwrite("contacts", &RetargetOptions::contacts, "ContactOptions (step 6)")
      .def_readwrite("smoothing", &RetargetOptions::smoothing, "SmoothingOptions (step 7)")
      .def_readwrite("bake", &RetargetOptions::bake, "BakeOptions (step 8)");
}

void bindRecord(py::module_& module) {
  py::class_<FootContactTrack>(module, "ContactTrack",
                               "The contacts of one foot (or hand) over the clip: per-frame arrays (copies).")
      .def_property_readonly(
          "contact",
          [](const FootContactTrack& t) {
            py::array_t<bool> out(static_cast<py::ssize_t>(t.contact.size()));
            for (size_t i = 0; i < t.contact.size(); ++i) out.mutable_at(i) = t.contact[i] != 0;
            return out;
          },
          "(F,) bool: planted")
      .def_property_readonly(
          "weight",
          [](const FootContactTrack& t) {
            return copyOf(t.weight.data(), {static_cast<py::ssize_t>(t.weight.size())});
          },
          "(F,) float32 pin weight in [0, 1]")
      .def_property_readonly(
          "anchor_frame",
          [](const FootContactTrack& t) {
            return copyOf(t.anchorFrame.data(), {static_cast<py::ssize_t>(t.anchorFrame.size())});
          },
          "(F,) int32 touch-down frame of the pin, -1 for none")
      .def_property_readonly("contact_frames", &FootContactTrack::contactFrames, "frames planted");

  py::class_<RetargetRecord>(
      module, "RetargetRecord",
      "Everything one retarget run measured besides the clip, per frame: read-only numpy "
      "views (no copy) of frames × joints, chains or feet, target model space, metres.")
      .def_readonly("frames", &RetargetRecord::frames, "frames (F)")
      .def_readonly("joints", &RetargetRecord::joints, "target joints")
      .def_readonly("chains", &RetargetRecord::chains, "IK chains")
      .def_property_readonly(
          "times",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return viewOf(r.times.data(), r.times.size(), 0, sizeof(float), self, false);
          },
          "(F,) seconds")
      .def_property_readonly(
          "rotation_divergence_mean",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return viewOf(r.rotationDivergenceMean.data(), r.rotationDivergenceMean.size(), 0, sizeof(float),
                          self, false);
          },
          "(F,) radians: mean angle between the imitated and the baked model rotations of matched joints")
      .def_property_readonly(
          "rotation_divergence_max",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return viewOf(r.rotationDivergenceMax.data(), r.rotationDivergenceMax.size(), 0, sizeof(float),
                          self, false);
          },
          "(F,) radians: the largest of those angles")
      .def_property_readonly(
          "imitated_translations",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return transformPartView(r.imitatedLocal, r.frames, offsetof(Transform, translation), 3, self);
          },
          "(F, J, 3) local translations after joint-angle imitation (steps 1–3); empty unless "
          "bake.record_poses")
      .def_property_readonly(
          "imitated_rotations",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return transformPartView(r.imitatedLocal, r.frames, offsetof(Transform, rotation), 4, self);
          },
          "(F, J, 4) local rotations x, y, z, w after imitation; empty unless bake.record_poses")
      .def_property_readonly(
          "final_translations",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return transformPartView(r.finalLocal, r.frames, offsetof(Transform, translation), 3, self);
          },
          "(F, J, 3) local translations baked; empty unless bake.record_poses")
      .def_property_readonly(
          "final_rotations",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return transformPartView(r.finalLocal, r.frames, offsetof(Transform, rotation), 4, self);
          },
          "(F, J, 4) local rotations x, y, z, w baked; empty unless bake.record_poses")
      .def_property_readonly(
          "final_positions",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return framesView(r.finalPositions, r.frames, self);
          },
          "(F, J, 3) model positions of the baked poses; empty unless bake.record_poses")
      .def_property_readonly(
          "ankles",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return framesView(r.ankles, r.frames, self);
          },
          "(F, feet, 3) model positions of the baked ankles")
      .def_readonly("bone_length_change_max", &RetargetRecord::boneLengthChangeMax,
                    "largest bone length change of the baked poses against the rest pose, metres (~0)")
      .def_readonly("joint_acceleration_mean", &RetargetRecord::jointAccelerationMean,
                    "jitter of the baked joints: mean second difference, metres per second²")
      .def_property_readonly(
          "free_targets",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return framesView(r.freeTargets, r.frames, self);
          },
          "(F, C, 3) rescaled effector targets before pinning")
      .def_property_readonly(
          "goals",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return framesView(r.goals, r.frames, self);
          },
          "(F, C, 3) the targets the IK solved for (pinned, clamped)")
      .def_property_readonly(
          "effectors",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return framesView(r.effectors, r.frames, self);
          },
          "(F, C, 3) effector positions of the baked poses")
      .def_property_readonly(
          "effector_errors",
          [](const RetargetRecord& r) {
            const py::ssize_t chains =
                r.frames == 0 ? 0 : static_cast<py::ssize_t>(r.goals.size()) / r.frames;
            py::array_t<float> out({static_cast<py::ssize_t>(r.frames), chains});
            float* target = out.mutable_data();
            for (size_t i = 0; i < r.goals.size(); ++i) target[i] = (r.effectors[i] - r.goals[i]).norm();
            return out;
          },
          "(F, C) |effector − goal|, metres (a new array)")
      .def_property_readonly(
          "source_ankles",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return framesView(r.sourceAnkles, r.frames, self);
          },
          "(F, feet, 3) source ankle positions mapped into target space")
      .def_readonly("feet", &RetargetRecord::feet, "list[ContactTrack], one per foot, detected on the source")
      .def_readonly("hands", &RetargetRecord::hands, "list[ContactTrack], one per hand")
      .def_readonly("body", &RetargetRecord::body,
                    "ContactTrack of the body resting on the floor (sitting, lying, kneeling)")
      .def_property_readonly(
          "swivels",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return perFrameView(r.swivels, r.frames, self);
          },
          "(F, C) radians each arm or leg turned about its root-to-effector line to stay above the floor")
      .def_property_readonly(
          "sole_heights",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return perFrameView(r.soleHeights, r.frames, self);
          },
          "(F, feet) lowest body-hull point of each baked foot, along up, metres")
      .def_property_readonly(
          "lowest_points",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return viewOf(r.lowestPoints.data(), r.lowestPoints.size(), 0, sizeof(float), self, false);
          },
          "(F,) lowest body-hull point of the whole baked body, along up")
      .def_property_readonly(
          "lifts",
          [](py::object self) {
            const RetargetRecord& r = self.cast<RetargetRecord&>();
            return viewOf(r.lifts.data(), r.lifts.size(), 0, sizeof(float), self, false);
          },
          "(F,) metres the body was raised off the floor (negative: lowered onto it while it rests there)")
      .def_readonly("up", &RetargetRecord::up, "(3,) target model up")
      .def_readonly("floor_height", &RetargetRecord::floorHeight,
                    "target floor along up (its soles at rest), metres")
      .def_readonly("target_height", &RetargetRecord::targetHeight, "target body height, metres")
      .def_readonly("seconds", &RetargetRecord::seconds, "wall time of the retarget (not loading)");
}

void bindResults(py::module_& module) {
  py::class_<RetargetMetrics>(
      module, "RetargetMetrics",
      "The quality figures of one retarget run (metres unless the name says cm; radians).")
      .def_readonly("frames", &RetargetMetrics::frames, "frames retargeted")
      .def_readonly("contact_frames", &RetargetMetrics::contactFrames, "frames with any foot planted")
      .def_readonly("seconds_per_frame", &RetargetMetrics::secondsPerFrame, "wall time of the run / frames")
      .def_readonly("effector_error_mean", &RetargetMetrics::effectorErrorMean,
                    "|effector − goal| over every IK chain and frame, mean, metres")
      .def_readonly("effector_error_max", &RetargetMetrics::effectorErrorMax, "the same, largest")
      .def_readonly("foot_error_max", &RetargetMetrics::footErrorMax, "the same for the feet only")
      .def_readonly("rotation_divergence_mean", &RetargetMetrics::rotationDivergenceMean,
                    "angle between baked and imitated model rotations of matched joints, mean, radians")
      .def_readonly("rotation_divergence_max", &RetargetMetrics::rotationDivergenceMax, "the same, largest")
      .def_readonly("foot_sliding_before_cm", &RetargetMetrics::footSlidingBeforeCm,
                    "ankle sliding in contact frames of the free targets, cm per contact frame")
      .def_readonly("foot_sliding_after_cm", &RetargetMetrics::footSlidingAfterCm,
                    "the same for the baked ankles")
      .def_readonly("source_foot_sliding_cm", &RetargetMetrics::sourceFootSlidingCm,
                    "the same for the source, scaled into the target")
      .def_readonly("floor_penetration_max", &RetargetMetrics::floorPenetrationMax,
                    "the body's lowest point below the target's floor, largest, metres")
      .def_readonly("floor_penetration_mean", &RetargetMetrics::floorPenetrationMean, "the same, mean")
      .def_readonly("planted_foot_gap_median", &RetargetMetrics::plantedFootGapMedian,
                    "|lowest point of a planted foot − floor| over contact frames, median, metres")
      .def_readonly("planted_foot_gap_max", &RetargetMetrics::plantedFootGapMax, "the same, largest")
      .def_readonly("hand_contact_frames", &RetargetMetrics::handContactFrames,
                    "frames with a hand held on the floor")
      .def_readonly("lift_max", &RetargetMetrics::liftMax,
                    "most the body was raised to stay above the floor, metres")
      .def_readonly("body_rest_frames", &RetargetMetrics::bodyRestFrames,
                    "frames with the body resting on the floor (sitting, lying, kneeling)")
      .def_readonly("limb_swivel_frames", &RetargetMetrics::limbSwivelFrames,
                    "frames with an arm or a leg turned to stay above the floor")
      .def_readonly("limb_swivel_max", &RetargetMetrics::limbSwivelMax, "the largest such turn, radians")
      .def_readonly("bone_length_change_max", &RetargetMetrics::boneLengthChangeMax,
                    "largest bone length change, metres (~0)")
      .def_readonly("jitter", &RetargetMetrics::jitter, "mean joint acceleration, metres per second²")
      .def(
          "as_dict", [](const RetargetMetrics& m) { return pythonOf(toJson(m)); },
          "The metrics as a dict with the names `rigforge retarget --json` prints.");

  py::class_<ReferencePoseInfo>(module, "ReferencePoseInfo",
                                "Which pose a side's tables were built from, and why.")
      .def_readonly("frame", &ReferencePoseInfo::frame, "clip frame, -1 for the rest pose")
      .def_readonly("time", &ReferencePoseInfo::time, "seconds into the clip")
      .def_readonly("turn", &ReferencePoseInfo::turn, "degrees the frame was turned about up")
      .def_readonly("reason", &ReferencePoseInfo::reason, "one sentence");

  py::class_<RetargetChain>(module, "RetargetChain", "One chain the IK cleanup drove.")
      .def_readonly("pair", &RetargetChain::pair, "index into chain_map.pairs")
      .def_property_readonly(
          "label", [](const RetargetChain& c) { return std::string(toString(c.label)); },
          "limb label ('arm.L', 'leg.R', 'spine', …)")
      .def_readonly("target_joints", &RetargetChain::targetJoints, "target joints, IK root → effector")
      .def_readonly("source_length", &RetargetChain::sourceLength, "metres")
      .def_readonly("target_length", &RetargetChain::targetLength, "metres")
      .def_property_readonly(
          "solver", [](const RetargetChain& c) { return std::string(toString(c.solver)); },
          "the solver that drove it, by name");

  py::class_<RetargetOutcome>(
      module, "RetargetResult",
      "A retarget: the target character with the new clip, the run's per-frame record, "
      "its metrics, the chain map used and the reference poses.")
      .def_property_readonly(
          "character",
          [](py::object self) {
            return py::cast(&self.cast<RetargetOutcome&>().retarget.character,
                            py::return_value_policy::reference_internal, self);
          },
          "the target with the retargeted clip (refers into the result; .copy() it to keep it alone)")
      .def_property_readonly(
          "clip",
          [](py::object self) {
            return py::cast(&self.cast<RetargetOutcome&>().retarget.character.clips.front(),
                            py::return_value_policy::reference_internal, self);
          },
          "the retargeted AnimationClip")
      .def_property_readonly(
          "record",
          [](py::object self) {
            return py::cast(&self.cast<RetargetOutcome&>().retarget.record,
                            py::return_value_policy::reference_internal, self);
          },
          "RetargetRecord: the run's per-frame arrays")
      .def_readonly("metrics", &RetargetOutcome::metrics, "RetargetMetrics of the run")
      .def_property_readonly(
          "chain_map", [](const RetargetOutcome& o) { return o.retarget.retargeter.chainMap(); },
          "the ChainMap the run used (a copy)")
      .def_property_readonly(
          "chains", [](const RetargetOutcome& o) { return o.retarget.retargeter.chains(); },
          "list[RetargetChain]: the IK chains, in the record's chain order")
      .def_property_readonly(
          "source_reference",
          [](const RetargetOutcome& o) { return o.retarget.retargeter.sourceReference(); },
          "ReferencePoseInfo of the source")
      .def_property_readonly(
          "target_reference",
          [](const RetargetOutcome& o) { return o.retarget.retargeter.targetReference(); },
          "ReferencePoseInfo of the target")
      .def_property_readonly(
          "root_scale", [](const RetargetOutcome& o) { return o.retarget.retargeter.rootScale(); },
          "factor on root translations");
}

int clipIndexOf(const Character& source, const py::object& clip) {
  if (source.clips.empty())
    throw ErrorException{
        makeError(ErrorCode::kUsage, "expected a source with a clip, found none", source.source.file)};
  if (py::isinstance<py::str>(clip)) {
    const std::string name = clip.cast<std::string>();
    const int index = source.findClip(name);
    if (index < 0) {
      std::string available;
      for (const AnimationClip& each : source.clips) available += (available.empty() ? "" : ", ") + each.name;
      throwUsage("clip: expected one of [" + available + "], found '" + name + "'");
    }
    return index;
  }
  if (!py::isinstance<py::int_>(clip)) throwUsage("clip: expected an index or a name");
  const int index = clip.cast<int>();
  if (index < 0 || index >= static_cast<int>(source.clips.size()))
    throwUsage("clip: expected an index below " + std::to_string(source.clips.size()) + ", found " +
               std::to_string(index));
  return index;
}

RetargetOutcome retarget(const Character& source, const Character& target, const py::object& clip,
                         const std::optional<RetargetOptions>& options,
                         const std::optional<ChainMap>& chainMap, const std::string& sourcePose,
                         const std::string& targetPose, int targetSkeleton,
                         const py::object& progressCallable) {
  CharacterRetargetOptions characterOptions;
  if (options) characterOptions.retarget = *options;
  characterOptions.sourcePose = referencePoseOf(sourcePose, "source_pose");
  characterOptions.map = chainMap;
  const ReferencePoseChoice targetChoice = referencePoseOf(targetPose, "target_pose");
  const int clipIndex = clipIndexOf(source, clip);
  if (targetSkeleton < -1 || targetSkeleton >= static_cast<int>(target.skeletons.size()))
    throwUsage("target_skeleton: expected -1 or an index below " + std::to_string(target.skeletons.size()));
  PythonProgress progress(progressCallable);
  characterOptions.progress = progress.callback();
  Result<RetargetOutcome> outcome = withoutGil([&]() -> Result<RetargetOutcome> {
    const int skeleton = targetSkeleton >= 0 ? targetSkeleton : mainSkeletonIndex(target);
    Result<RetargetSide> side =
        prepareRetargetSide(target, skeleton, target.firstClipOn(skeleton), targetChoice, "target");
    if (!side) return side.error();
    Result<CharacterRetarget> retargeted =
        retargetCharacter(source, clipIndex, target, *side, characterOptions);
    if (!retargeted) return retargeted.error();
    RetargetMetrics metrics = computeRetargetMetrics(retargeted->retargeter, retargeted->record);
    return RetargetOutcome{std::move(*retargeted), metrics};
  });
  progress.rethrowIfRaised();
  return unwrap(std::move(outcome));
}

}  // namespace

void bindRetarget(py::module_& module) {
  bindOptions(module);
  bindRecord(module);
  bindResults(module);
  module.def(
      "retarget", &retarget, py::arg("source"), py::arg("target"), py::arg("clip") = 0, py::kw_only(),
      py::arg("options") = py::none(), py::arg("chain_map") = py::none(), py::arg("source_pose") = "auto",
      py::arg("target_pose") = "auto", py::arg("target_skeleton") = -1, py::arg("progress") = py::none(),
      "Puts clip (an index or a name) of source on target, as `rigforge retarget` does: the same "
      "pipeline, options (RetargetOptions) and reference poses ('auto', 'rest', 'first' or a frame "
      "number). chain_map: a ChainMap (from match() or load_chain_map()) instead of matching the "
      "skeletons. target_skeleton -1: the one the target's skins and clips use. progress: a callable "
      "(fraction, stage) -> bool | None; False cancels (CancelledError). Runs without the GIL. Returns a "
      "RetargetResult.");
}

}  // namespace rigforge::python
