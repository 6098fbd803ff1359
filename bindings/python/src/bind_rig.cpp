#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "json_values.hpp"
#include "names.hpp"
#include "progress.hpp"
#include "rig_inputs.hpp"
#include "rig_options.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/external_rigger.hpp"
#include "rigforge/rig/humanoid_check.hpp"
#include "rigforge/rig/humanoid_fitter.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/rig_report_json.hpp"
#include "rigforge/rig/rigger_choice.hpp"
#include "rigforge/rig/synthetic_damage.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights.hpp"
#include "rigforge/rig/weights_character.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

constexpr const char* kWeightsNames = "heat, voxel or nearest";

WeightsMethod weightsMethodOf(const std::string& text, const std::string& what) {
  return parseName(text, parseWeightsMethod, what, kWeightsNames);
}

std::string profileNames() {
  std::string names;
  for (const NameProfile& profile : builtinNameProfiles())
    names += (names.empty() ? "" : ", ") + profile.name;
  return names;
}

const NameProfile& profileOf(const std::string& name) {
  const NameProfile* profile = findNameProfile(name);
  if (profile == nullptr) throwUsage("profile: expected one of " + profileNames() + ", found '" + name + "'");
  return *profile;
}

std::optional<UpAxis> upOf(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const std::optional<UpAxis> up = parseUpAxis(text);
  if (!up) throwUsage("up: expected auto, y, z, -z or x, found '" + text + "'");
  return up;
}

// ---------------------------------------------------------------------------------------------------------
// Option classes.

void bindPrepareOptions(py::module_& module) {
  py::class_<WeldOptions> weld(module, "WeldOptions",
                               "How close two vertices must be to be merged by welding.");
  weld.def(py::init<>());
  rangedField(weld, "relative_tolerance", &WeldOptions::relativeTolerance, 0.0f, 1.0f,
              "float: distance limit as a fraction of the bounding-box diagonal (default 1e-5)");

  py::class_<MeshBodyFrameOptions> frame(module, "MeshBodyFrameOptions",
                                         "How the body's up, facing and unit are found on a static mesh.");
  frame.def(py::init<>())
      .def_property(
          "up",
          [](const MeshBodyFrameOptions& o) -> py::object {
            if (!o.up) return py::none();
            return py::str(toString(*o.up));
          },
          [](MeshBodyFrameOptions& o, const std::optional<std::string>& text) {
            o.up = text ? upOf(*text) : std::nullopt;
          },
          "str | None: the mesh axis that is up ('y', 'z', '-z', 'x'; read back as '+Y', …), None or 'auto' "
          "to "
          "detect it")
      .def_readwrite("seed", &MeshBodyFrameOptions::seed, "int: seed of the surface samples (default 1)");
  rangedField(frame, "samples", &MeshBodyFrameOptions::samples, 100, 10000000,
              "int: area-weighted surface samples of the mirror and slab tests (default 6000)");

  py::class_<DecimationOptions> decimation(module, "DecimationOptions",
                                           "How a very large mesh is simplified for analysis.");
  decimation.def(py::init<>());
  rangedField(decimation, "target_triangles", &DecimationOptions::targetTriangles, 100, 100000000,
              "int: triangle count to aim for (default 100000)");
  rangedField(decimation, "max_error", &DecimationOptions::maxError, 0.0f, 1.0f,
              "float: largest deviation allowed, as a fraction of the mesh's extent (default 0.01)");

  py::class_<MeshPrepareOptions> prepare(
      module, "MeshPrepareOptions",
      "How rig() prepares a static mesh: welding, the body components, the body frame and the decimated copy "
      "very large meshes are analysed on.");
  prepare.def(py::init<>())
      .def_readwrite("weld", &MeshPrepareOptions::weld, "WeldOptions (edited in place)")
      .def_readwrite("frame", &MeshPrepareOptions::frame, "MeshBodyFrameOptions (edited in place)")
      .def_readwrite("decimation", &MeshPrepareOptions::decimation, "DecimationOptions (edited in place)");
  rangedField(
      prepare, "main_component_fraction", &MeshPrepareOptions::mainComponentFraction, 0.0f, 1.0f,
      "float: share of the largest component's area that makes a piece part of the body (default 0.05)");
  rangedField(prepare, "decimate_above", &MeshPrepareOptions::decimateAbove, 100, 2000000000,
              "int: welded triangle count above which analysis uses a decimated copy (default 200000)");
}

void bindWeightsOptions(py::module_& module) {
  py::class_<NearestOptions> nearest(
      module, "NearestOptions",
      "The nearest-bone baseline: weight ∝ (d_min / d)^falloff_power over the bones.");
  nearest.def(py::init<>())
      .def_readwrite("rigid", &NearestOptions::rigid, "bool: one influence per vertex, its nearest bone")
      .def_readwrite("visibility", &NearestOptions::visibility,
                     "bool: prefer bones seen from the vertex (segment inside the mesh)");
  positiveField(nearest, "falloff_power", &NearestOptions::falloffPower, 0.0f, 1000.0f,
                "float > 0: larger gives sharper transitions (default 8)");

  py::class_<LaplacianOptions> laplacian(module, "LaplacianOptions",
                                         "The robust cotangent Laplacian bone heat solves on.");
  laplacian.def(py::init<>());
  positiveField(laplacian, "max_cotangent", &LaplacianOptions::maxCotangent, 0.0, 1e12,
                "float: upper clamp of each angle's cotangent (default 1000)");
  rangedField(laplacian, "edge_regularization", &LaplacianOptions::edgeRegularization, 0.0, 1e6,
              "float: weight added to every edge (default 1e-4)");
  rangedField(laplacian, "min_area_fraction", &LaplacianOptions::minAreaFraction, 0.0, 1.0,
              "float: floor of a vertex area as a fraction of the mean vertex area (default 1e-3)");

  py::class_<HeatOptions> heat(module, "HeatOptions", "Bone heat (Baran & Popović 2007): −Δw + H w = H p.");
  heat.def(py::init<>())
      .def_readwrite("laplacian", &HeatOptions::laplacian, "LaplacianOptions (edited in place)");
  positiveField(heat, "heat_constant", &HeatOptions::heatConstant, 0.0, 1e9,
                "float: c, the heat of a vertex's bone (default 4; Baran & Popović: 1)");
  rangedField(heat, "tie_tolerance", &HeatOptions::tieTolerance, 0.0f, 1.0f,
              "float: relative distance within which bones share a vertex's heat source (default 0.01)");
  rangedField(
      heat, "normal_alignment", &HeatOptions::normalAlignment, 0.0f, 10.0f,
      "float: exponent of |cos| of the angle between the vertex normal and the direction to a bone in "
      "its apparent distance (default 1; 0: plain distance, Baran & Popović)");
  rangedField(heat, "min_distance_fraction", &HeatOptions::minDistanceFraction, 0.0f, 1.0f,
              "float: floor of the bone distance as a fraction of the bounding-box diagonal (default 1e-3)");

  py::class_<VoxelOptions> voxel(
      module, "VoxelOptions",
      "Geodesic voxel binding (Dionne & de Lasa 2013): weight = (1 / ((1 − alpha) d + "
      "alpha d²))^exponent, d in voxels.");
  voxel.def(py::init<>());
  rangedField(voxel, "resolution", &VoxelOptions::resolution, 8, 1024,
              "int: voxels along the longest side of the bounding box (default 128)");
  rangedField(voxel, "closing_radius", &VoxelOptions::closingRadius, 0, 64,
              "int: voxels of dilation before the outside flood fill, closing holes (default 2)");
  rangedField(voxel, "alpha", &VoxelOptions::alpha, 0.0f, 1.0f,
              "float: blend between d and d² (default 0.5)");
  positiveField(voxel, "exponent", &VoxelOptions::exponent, 0.0f, 64.0f,
                "float: power of the falloff (default 2)");

  py::class_<WeightsOptions> weights(
      module, "WeightsOptions",
      "Everything a skin-weights computation can be asked: the method, the deforming joints, the "
      "post-processing and each method's own options. Give it as `weights=` to rig() or `options=` to "
      "compute_weights() / compute_skin_weights().");
  weights.def(py::init<>())
      .def(py::init([](const std::string& method, int influences) {
             WeightsOptions o;
             o.method = weightsMethodOf(method, "method");
             if (influences != 4 && influences != 8)
               throwUsage("influences: expected 4 or 8, found " + std::to_string(influences));
             o.influences = influences;
             return o;
           }),
           py::arg("method"), py::arg("influences") = 4,
           "WeightsOptions with the method ('heat', 'voxel', "
           "'nearest') and influences per vertex (4 or 8).")
      .def_property(
          "method", [](const WeightsOptions& o) { return std::string(toString(o.method)); },
          [](WeightsOptions& o, const std::string& text) { o.method = weightsMethodOf(text, "method"); },
          "str: 'heat' (default), 'voxel' or 'nearest'")
      .def_property(
          "heat_fallback", [](const WeightsOptions& o) { return std::string(toString(o.heatFallback)); },
          [](WeightsOptions& o, const std::string& text) {
            const WeightsMethod method = weightsMethodOf(text, "heat_fallback");
            if (method == WeightsMethod::kHeat)
              throwUsage("heat_fallback: expected voxel or nearest, found 'heat'");
            o.heatFallback = method;
          },
          "str: method for a mesh piece bone heat cannot solve, 'nearest' (default) or 'voxel'")
      .def_property(
          "influences", [](const WeightsOptions& o) { return o.influences; },
          [](WeightsOptions& o, int value) {
            if (value != 4 && value != 8)
              throwUsage("influences: expected 4 or 8, found " + std::to_string(value));
            o.influences = value;
          },
          "int: influences per vertex, 4 (default) or 8")
      .def_readwrite(
          "joints", &WeightsOptions::joints,
          "list[int]: deforming skeleton joints, empty for every joint (ignored by compute_weights, "
          "which takes the existing skins' joints)")
      .def_readwrite("nearest", &WeightsOptions::nearest, "NearestOptions (edited in place)")
      .def_readwrite("heat", &WeightsOptions::heat, "HeatOptions (edited in place)")
      .def_readwrite("voxel", &WeightsOptions::voxel, "VoxelOptions (edited in place)")
      .def("__repr__", [](const WeightsOptions& o) {
        return "<rigforge.WeightsOptions " + std::string(toString(o.method)) + ", " +
               std::to_string(o.influences) + " influences, fallback " + toString(o.heatFallback) + ">";
      });
  rangedField(weights, "prune_below", &WeightsOptions::pruneBelow, 0.0f, 0.999f,
              "float: drop influences below this fraction of a vertex's total (default 0.01)");
  rangedField(weights, "smooth_iterations", &WeightsOptions::smoothIterations, 0, 1000,
              "int: neighbour-averaging passes after the method (default 0)");
  positiveField(weights, "smooth_strength", &WeightsOptions::smoothStrength, 0.0f, 1.0f,
                "float in (0, 1]: strength of each pass (default 0.5)");
  rangedField(weights, "leaf_length_fraction", &WeightsOptions::leafLengthFraction, 0.0f, 100.0f,
              "float: a leaf joint's segment length as a fraction of its parent bone (default 0.5)");
}

void bindRigOptions(py::module_& module) {
  py::class_<HumanoidFitOptions> fit(module, "HumanoidFitOptions",
                                     "Choices of the native humanoid skeleton fitter.");
  fit.def(py::init<>())
      .def_readwrite("symmetrize", &HumanoidFitOptions::symmetrize,
                     "bool: average mirrored left/right joints when the body is symmetric (default True)");
  rangedField(fit, "resolution", &HumanoidFitOptions::resolution, 16, 1024,
              "int: voxels along the longest side of the mesh's bounding box (default 128)");
  rangedField(fit, "closing_radius", &HumanoidFitOptions::closingRadius, 0, 64,
              "int: voxels; holes up to about twice this are closed before the fill (default 2)");
  rangedField(fit, "symmetry_tolerance", &HumanoidFitOptions::symmetryTolerance, 0.0f, 1.0f,
              "float: largest mirror mismatch, as a fraction of the height, still called symmetric (default "
              "0.03)");

  py::class_<AutoRigOptions>(module, "AutoRigOptions", "Choices common to every auto-rigger.")
      .def(py::init<>())
      .def_readwrite("weights", &AutoRigOptions::weights,
                     "WeightsOptions: how skin weights are computed when the rigger does not supply them")
      .def_readwrite(
          "force", &AutoRigOptions::force,
          "bool: rig a mesh the humanoid check refuses (confidence below HUMANOID_THRESHOLD), with a "
          "warning");

  py::class_<CharacterRigOptions>(
      module, "RigOptions",
      "Every choice of rig(): mesh preparation, the rigger's options, placement and "
      "joint names. Give it as `options=` for full control.")
      .def(py::init<>())
      .def_readwrite("prepare", &CharacterRigOptions::prepare, "MeshPrepareOptions (edited in place)")
      .def_readwrite("rig", &CharacterRigOptions::rig, "AutoRigOptions (edited in place)")
      .def_readwrite("normalize", &CharacterRigOptions::normalize,
                     "bool: move the output to the origin facing +Z instead of rigging it in place")
      .def_readwrite("joint_names", &CharacterRigOptions::jointNames,
                     "dict[str, str]: the rigger's joint name → the name written; joints not listed keep the "
                     "rigger's name (rig()'s `profile` fills this); a copy: assign a new dict to change it");
}

// ---------------------------------------------------------------------------------------------------------
// Reports.

void bindRigReports(py::module_& module) {
  module.attr("HUMANOID_THRESHOLD") = kHumanoidThreshold;

  py::class_<HumanoidCue>(module, "HumanoidCue", "One cue of the humanoid check.")
      .def_readonly("name", &HumanoidCue::name,
                    "str: 'limbs', 'head', 'proportions', 'symmetry', 'one body' or 'joints inside'")
      .def_readonly("score", &HumanoidCue::score, "float in [0, 1]: 1 as on a human body")
      .def_readonly("found", &HumanoidCue::found, "str: what was measured, in words")
      .def("__repr__", [](const HumanoidCue& c) {
        std::ostringstream out;
        out << "<rigforge.HumanoidCue " << c.name << " " << c.score << ": " << c.found << ">";
        return out.str();
      });

  py::class_<HumanoidConfidence>(
      module, "HumanoidConfidence",
      "How much a mesh looks like a standing humanoid: extremities sorted into legs, arms and heads, and the "
      "score of each cue. Below HUMANOID_THRESHOLD the native rigger refuses the mesh.")
      .def_readonly("score", &HumanoidConfidence::score,
                    "float in [0, 1]: weighted geometric mean of the cues (limbs and head count twice)")
      .def_readonly("legs", &HumanoidConfidence::legs, "int: leg-like extremities")
      .def_readonly("arms", &HumanoidConfidence::arms, "int: arm-like extremities")
      .def_readonly("heads", &HumanoidConfidence::heads, "int: head-like extremities")
      .def_readonly("cues", &HumanoidConfidence::cues, "list[HumanoidCue]")
      .def_property_readonly(
          "threshold", [](const HumanoidConfidence&) { return kHumanoidThreshold; },
          "float: HUMANOID_THRESHOLD")
      .def("found", &HumanoidConfidence::found, "str: what was found against what a humanoid has.")
      .def("summary", &HumanoidConfidence::summary, "str: the score and every cue on one line.")
      .def("refusal", &HumanoidConfidence::refusal, "str: why such a mesh is refused.")
      .def(
          "to_dict", [](const HumanoidConfidence& h) { return pythonOf(toJson(h)); },
          "dict: the 'humanoid' entry of `rigforge rig --report`.")
      .def("__repr__",
           [](const HumanoidConfidence& h) { return "<rigforge.HumanoidConfidence " + h.summary() + ">"; });

  py::class_<RigPlacement>(module, "RigPlacement", "Where rig() put its output and where the body stood.")
      .def_readonly("normalized", &RigPlacement::normalized, "bool: the output is in RigForge's frame")
      .def_readonly("axes", &RigPlacement::axes,
                    "(3, 3) float32: input axes → converted axes (a signed permutation taking up to +Y)")
      .def_readonly("up_axis", &RigPlacement::upAxis, "str: the input axis nearest the body's up, e.g. '+Y'")
      .def_readonly("metres_per_unit", &RigPlacement::metresPerUnit, "float: input units → metres")
      .def_readonly("to_canonical", &RigPlacement::toCanonical, "Transform: input → RigForge's frame")
      .def_readonly("canonical_to_output", &RigPlacement::canonicalToOutput,
                    "Transform: rigid, RigForge's frame → output (identity when normalized)")
      .def_readonly("standing", &RigPlacement::standing,
                    "(3,) float32, metres in converted space: the floor point below the body's centre")
      .def_readonly("turn_degrees", &RigPlacement::turnDegrees,
                    "float: about +Y, from +Z to the body's facing")
      .def_readonly("tilt_degrees", &RigPlacement::tiltDegrees, "float: between the body's up and +Y")
      .def("to_output", &RigPlacement::toOutput, py::arg("point"),
           "(3,) float32: an input position (3,) in the output's space.")
      .def("directions_to_output", &RigPlacement::directionsToOutput,
           "(3, 3) float32: the rotation input directions get on the way to the output.")
      .def_property_readonly("sentence", &RigPlacement::sentence, "str: the placement in one sentence")
      .def(
          "to_dict", [](const RigPlacement& p) { return pythonOf(toJson(p)); },
          "dict: the 'placement' entry of `rigforge rig --report`.")
      .def("__repr__", [](const RigPlacement& p) { return "<rigforge.RigPlacement: " + p.sentence() + ">"; });

  py::class_<CharacterRig>(
      module, "CharacterRig",
      "What rig() returns: the rigged character and how it came to be (the report `rigforge rig --report` "
      "writes).")
      .def_property_readonly(
          "character",
          [](py::object self) {
            return py::cast(&self.cast<CharacterRig&>().character,
                            py::return_value_policy::reference_internal, self);
          },
          "Character: the input's meshes and materials with the rigger's skeleton and one skin (refers into "
          "this "
          "result)")
      .def_property_readonly(
          "rigger", [](const CharacterRig& r) { return r.report.rigger; },
          "str: the method that produced the rig ('native' or the external rigger's name)")
      .def_property_readonly(
          "humanoid",
          [](const CharacterRig& r) -> py::object {
            if (!r.report.humanoid) return py::none();
            return py::cast(*r.report.humanoid);
          },
          "HumanoidConfidence | None: the humanoid check (native rigger only)")
      .def_readonly("placement", &CharacterRig::placement, "RigPlacement")
      .def_property_readonly(
          "seconds", [](const CharacterRig& r) { return r.report.seconds; },
          "float: wall time of the rigger, seconds")
      .def_readonly("preparation", &CharacterRig::preparation,
                    "list[str]: what welding, cleaning and frame detection did")
      .def_property_readonly(
          "detected", [](const CharacterRig& r) { return r.report.detected; }, "list[str]")
      .def_property_readonly(
          "found_from", [](const CharacterRig& r) { return r.report.jointSources; },
          "list[str]: per skeleton joint (joint_names' order), what the rigger placed it from ('the thigh's "
          "line … at the hip's height; averaged with its mirror image'); [] when the rigger does not say")
      .def_property_readonly(
          "assumptions", [](const CharacterRig& r) { return r.report.assumptions; }, "list[str]")
      .def_property_readonly(
          "warnings", [](const CharacterRig& r) { return r.report.warnings; },
          "list[str] (also issued as rigforge.Warning by rig())")
      .def_property_readonly(
          "tool_stderr", [](const CharacterRig& r) { return r.report.toolStderr; },
          "str: an external tool's error stream, '' for the native rigger")
      .def_property_readonly(
          "joint_names",
          [](const CharacterRig& r) {
            return r.character.skeletons.empty() ? std::vector<std::string>{}
                                                 : r.character.skeletons.front().jointNames;
          },
          "list[str]: the output skeleton's joints")
      .def(
          "to_dict", [](const CharacterRig& r) { return pythonOf(toJson(r)); },
          "dict: the JSON document `rigforge rig --report` writes (rigger, humanoid, placement, seconds, "
          "joints, "
          "preparation, detected, assumptions, warnings, toolStderr).")
      .def("__repr__", [](const CharacterRig& r) {
        std::ostringstream out;
        out << "<rigforge.CharacterRig by " << r.report.rigger << ": "
            << (r.character.skeletons.empty() ? 0 : r.character.skeletons.front().jointCount()) << " joints, "
            << r.report.seconds << " s>";
        return out.str();
      });
}

// ---------------------------------------------------------------------------------------------------------
// rig().

void bindExternalRiggers(py::module_& module) {
  py::class_<ExternalRiggerConfig> config(
      module, "ExternalRiggerConfig",
      "How to call an external rigging tool (as in a RigForge config file): the command with the "
      "placeholders "
      "{mesh} (the OBJ RigForge writes), {output} (the rig file the tool writes) and {workdir}.");
  config.def(py::init<>())
      .def(py::init([](std::string name, std::vector<std::string> command, double timeout, std::string format,
                       std::string workingDirectory, std::string scratchRoot) {
             ExternalRiggerConfig c;
             c.name = std::move(name);
             c.command = std::move(command);
             if (!(timeout > 0.0))
               throwUsage("timeout_seconds: expected a number > 0, found " + numberText(timeout));
             c.timeoutSeconds = timeout;
             c.format = std::move(format);
             c.workingDirectory = std::move(workingDirectory);
             c.scratchRoot = std::move(scratchRoot);
             return c;
           }),
           py::arg("name"), py::arg("command"), py::kw_only(), py::arg("timeout_seconds") = 600.0,
           py::arg("format") = "rignet", py::arg("working_directory") = "", py::arg("scratch_root") = "",
           "An external rigger called `name` running `command` (list[str], no shell).")
      .def_readwrite("name", &ExternalRiggerConfig::name, "str: how rig(rigger=…) selects it")
      .def_readwrite("command", &ExternalRiggerConfig::command,
                     "list[str]: the argument vector, with placeholders")
      .def_readwrite("working_directory", &ExternalRiggerConfig::workingDirectory,
                     "str: folder the tool runs in, '' for the scratch folder")
      .def_readwrite("scratch_root", &ExternalRiggerConfig::scratchRoot,
                     "str: where the scratch folder is made, '' for the system temporary folder")
      .def_readwrite("format", &ExternalRiggerConfig::format, "str: rig file format, 'rignet'")
      .def("__repr__", [](const ExternalRiggerConfig& c) {
        std::string command;
        for (const std::string& argument : c.command) command += (command.empty() ? "" : " ") + argument;
        return "<rigforge.ExternalRiggerConfig '" + c.name + "': " + command + ">";
      });
  positiveField(config, "timeout_seconds", &ExternalRiggerConfig::timeoutSeconds, 0.0, 1e9,
                "float > 0: time limit of one run, seconds (default 600)");

  module.def(
      "load_rigger_config", [](const std::string& path) { return unwrap(loadRiggerConfig(path)); },
      py::arg("path"),
      "The external riggers of a RigForge config file (JSON, kind 'config', version 1): "
      "list[ExternalRiggerConfig]. "
      "Errors carry the JSON path.");
  module.def(
      "parse_rigger_config",
      [](const std::string& text, const std::string& name) { return unwrap(parseRiggerConfig(text, name)); },
      py::arg("text"), py::arg("name_for_errors") = "config",
      "The same as load_rigger_config from the document's text.");
}

using RiggerChoice = std::variant<std::string, ExternalRiggerConfig>;
using WeightsChoice = std::variant<std::string, WeightsOptions>;

std::unique_ptr<AutoRigger> riggerOf(const RiggerChoice& rigger, const std::optional<std::string>& config,
                                     const std::optional<HumanoidFitOptions>& fit) {
  if (const auto* external = std::get_if<ExternalRiggerConfig>(&rigger)) {
    if (fit) throwUsage("fit: applies to the native rigger only, found an external rigger");
    return std::make_unique<ExternalRigger>(*external);
  }
  const std::string& name = std::get<std::string>(rigger);
  if (fit && name != "native")
    throwUsage("fit: applies to the native rigger only, found rigger '" + name + "'");
  return unwrap(makeRigger(name, config.value_or(""), fit.value_or(HumanoidFitOptions{})));
}

CharacterRig rigPython(const Character& character, const std::string& profile, const WeightsChoice& weights,
                       int influences, const std::string& up, bool force, bool normalize,
                       const RiggerChoice& rigger, const std::optional<std::string>& config,
                       const std::optional<CharacterRigOptions>& given,
                       const std::optional<HumanoidFitOptions>& fit, py::object progressCallable) {
  CharacterRigOptions options = given.value_or(CharacterRigOptions{});
  if (const auto* full = std::get_if<WeightsOptions>(&weights)) {
    options.rig.weights = *full;
  } else {
    const std::string& method = std::get<std::string>(weights);
    const WeightsMethod parsed = weightsMethodOf(method, "weights");
    if (!given || method != "heat") options.rig.weights.method = parsed;
  }
  if (influences != 4 && influences != 8)
    throwUsage("influences: expected 4 or 8, found " + std::to_string(influences));
  if (influences != 4) options.rig.weights.influences = influences;
  if (up != "auto") options.prepare.frame.up = upOf(up);
  if (force) options.rig.force = true;
  if (normalize) options.normalize = true;
  const NameProfile& wanted = profileOf(profile);
  const NameProfile& mixamo = profileOf("mixamo");
  if (&wanted != &mixamo) options.jointNames = profileRenaming(mixamo, wanted);
  std::unique_ptr<AutoRigger> method = riggerOf(rigger, config, fit);

  PythonProgress progress(std::move(progressCallable));
  options.progress = progress.callback();
  Result<CharacterRig> rigged = withoutGil([&] { return rigCharacter(character, *method, options); });
  progress.rethrowIfRaised();
  CharacterRig out = unwrap(std::move(rigged));
  warnEach(out.report.warnings);
  return out;
}

void bindRigFunction(py::module_& module) {
  module.def(
      "rig", &rigPython, py::arg("character"), py::kw_only(), py::arg("profile") = "mixamo",
      py::arg("weights") = "heat", py::arg("influences") = 4, py::arg("up") = "auto",
      py::arg("force") = false, py::arg("normalize") = false, py::arg("rigger") = "native",
      py::arg("config") = py::none(), py::arg("options") = py::none(), py::arg("fit") = py::none(),
      py::arg("progress") = py::none(),
      "Rigs the static meshes of a character, like `rigforge rig`: gathers them into one mesh, prepares it "
      "(weld, components, up/facing/unit detection), fits a skeleton and computes skin weights, and returns "
      "a CharacterRig whose .character is a NEW Character (the input is not changed) with the input's meshes "
      "and materials, the skeleton and one skin, in the input's place unless normalize.\n"
      "profile: joint names, a built-in name profile ('mixamo' (default), 'vrm', 'unity', 'unreal', …).\n"
      "weights: 'heat' (default), 'voxel', 'nearest', or a WeightsOptions for full control.\n"
      "influences: per vertex, 4 or 8.\n"
      "up: the mesh's up axis, 'auto' (detect), 'y', 'z', '-z' or 'x'.\n"
      "force: rig a mesh the humanoid check refuses (InvalidDataError otherwise), with a warning.\n"
      "normalize: move the output to the origin facing +Z.\n"
      "rigger: 'native', the name of an external rigger listed in `config` (a RigForge config file), or an "
      "ExternalRiggerConfig.\n"
      "options: a RigOptions as the starting point; the keyword arguments above that are left at their "
      "defaults keep its values, the others replace them.\n"
      "fit: HumanoidFitOptions of the native fitter.\n"
      "progress: callable(fraction: float, stage: str) -> bool | None; False cancels (CancelledError).\n"
      "The report's warnings are issued as rigforge.Warning.");
}

// ---------------------------------------------------------------------------------------------------------
// Weights.

// A character's weights report with the names of its skeletons (by index), for the `rigforge weights
// --report` document.
struct CharacterWeightsResult {
  CharacterWeightsReport report;
  std::vector<std::string> skeletonNames;  // the re-weighted character's skeleton names, by index

  nlohmann::json json() const { return toJson(report, skeletonNames); }
};

void bindWeightsReports(py::module_& module) {
  py::class_<ComponentWeightsReport>(module, "ComponentWeightsReport",
                                     "What happened to one connected component of the mesh.")
      .def_readonly("component", &ComponentWeightsReport::component, "int: index of the component")
      .def_readonly("vertex_count", &ComponentWeightsReport::vertexCount, "int")
      .def_readonly("triangle_count", &ComponentWeightsReport::triangleCount, "int")
      .def_property_readonly(
          "method", [](const ComponentWeightsReport& c) { return std::string(toString(c.method)); },
          "str: the method that produced this component's weights")
      .def_readonly("fell_back", &ComponentWeightsReport::fellBack, "bool: method is not the requested one")
      .def_readonly("note", &ComponentWeightsReport::note, "str: why it fell back, or a remark, or ''")
      .def(
          "to_dict", [](const ComponentWeightsReport& c) { return pythonOf(toJson(c)); }, "dict");

  py::class_<WeightsReport>(module, "WeightsReport", "The account a weights computation gives of itself.")
      .def_property_readonly(
          "requested", [](const WeightsReport& r) { return std::string(toString(r.requested)); },
          "str: the method asked for")
      .def_readonly("components", &WeightsReport::components, "list[ComponentWeightsReport]")
      .def_readonly("warnings", &WeightsReport::warnings, "list[str]")
      .def_property_readonly("fallback_count", &WeightsReport::fallbackCount,
                             "int: components that fell back")
      .def("sentences", &WeightsReport::sentences, "list[str]: one per fallback or note, then the warnings.");

  py::class_<SkeletonWeightsReport>(module, "SkeletonWeightsReport", "What was re-weighted for one skeleton.")
      .def_readonly("skeleton", &SkeletonWeightsReport::skeleton, "int: index into Character.skeletons")
      .def_readonly("meshes", &SkeletonWeightsReport::meshes, "int")
      .def_readonly("vertices", &SkeletonWeightsReport::vertices, "int: welded vertices weighted")
      .def_readonly("original_vertices", &SkeletonWeightsReport::originalVertices, "int: before welding")
      .def_readonly("bones", &SkeletonWeightsReport::bones, "int: deforming joints")
      .def_readonly("weights", &SkeletonWeightsReport::weights, "WeightsReport");

  py::class_<CharacterWeightsResult>(module, "CharacterWeightsReport",
                                     "What compute_weights() did, per skeleton, with the warnings.")
      .def_property_readonly(
          "skeletons", [](const CharacterWeightsResult& r) { return r.report.skeletons; },
          "list[SkeletonWeightsReport]")
      .def_property_readonly(
          "warnings", [](const CharacterWeightsResult& r) { return r.report.warnings; },
          "list[str]: meshes skipped, bind pose differing from the rest pose")
      .def(
          "to_dict", [](const CharacterWeightsResult& r) { return pythonOf(r.json()); },
          "dict: the JSON document `rigforge weights --report` writes.");
}

WeightsOptions weightsOptionsOf(const std::optional<WeightsOptions>& given, const std::string& method,
                                int influences, const std::string& fallback, int smooth,
                                int voxelResolution) {
  WeightsOptions options = given.value_or(WeightsOptions{});
  const WeightsMethod parsed = weightsMethodOf(method, "method");
  if (!given || method != "heat") options.method = parsed;
  if (influences != 4 && influences != 8)
    throwUsage("influences: expected 4 or 8, found " + std::to_string(influences));
  if (!given || influences != 4) options.influences = influences;
  const WeightsMethod fallbackMethod =
      parseName(fallback, parseWeightsMethod, "fallback", "voxel or nearest");
  if (fallbackMethod == WeightsMethod::kHeat) throwUsage("fallback: expected voxel or nearest, found 'heat'");
  if (!given || fallback != "nearest") options.heatFallback = fallbackMethod;
  if (smooth < 0 || smooth > 1000)
    throwUsage("smooth: expected 0 to 1000 passes, found " + std::to_string(smooth));
  if (!given || smooth != 0) options.smoothIterations = smooth;
  if (voxelResolution < 8 || voxelResolution > 1024)
    throwUsage("voxel_resolution: expected 8 to 1024, found " + std::to_string(voxelResolution));
  if (!given || voxelResolution != 128) options.voxel.resolution = voxelResolution;
  return options;
}

std::tuple<std::unique_ptr<Character>, CharacterWeightsResult> computeWeightsPython(
    const Character& character, const std::string& method, int influences, const std::string& jointSource,
    const std::string& fallback, int smooth, int voxelResolution, const std::optional<WeightsOptions>& given,
    py::object progressCallable) {
  CharacterWeightsOptions options;
  options.weights = weightsOptionsOf(given, method, influences, fallback, smooth, voxelResolution);
  if (jointSource == "rest") {
    options.jointSource = WeightsJointSource::kRest;
  } else if (jointSource == "bind") {
    options.jointSource = WeightsJointSource::kBind;
  } else {
    throwUsage("joint_source: expected rest or bind, found '" + jointSource + "'");
  }
  PythonProgress progress(std::move(progressCallable));
  options.weights.progress = progress.callback();
  // A copy: Python views of the input's weights stay valid.
  auto copy = std::make_unique<Character>(character);
  Result<CharacterWeightsReport> report =
      withoutGil([&] { return recomputeCharacterWeights(*copy, options); });
  progress.rethrowIfRaised();
  CharacterWeightsResult result{unwrap(std::move(report)), {}};
  for (const Skeleton& skeleton : copy->skeletons) result.skeletonNames.push_back(skeleton.name);
  warnEach(result.report.warnings);
  for (const SkeletonWeightsReport& skeleton : result.report.skeletons) warnEach(skeleton.weights.warnings);
  return {std::move(copy), std::move(result)};
}

std::tuple<py::array_t<int>, py::array_t<float>, WeightsReport> computeSkinWeightsPython(
    const py::object& positionsArray, const py::object& indicesArray, const Skeleton& skeleton,
    const std::string& method, int influences, const std::optional<WeightsOptions>& given,
    const py::object& componentIds, py::object progressCallable) {
  const std::vector<Vec3> positions = pointsFrom(positionsArray, "positions");
  const std::vector<std::uint32_t> indices = indicesFrom(indicesArray, positions.size(), "indices");
  std::vector<int> components;
  if (!componentIds.is_none()) {
    auto ids = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(componentIds);
    if (!ids || ids.ndim() != 1 || static_cast<size_t>(ids.shape(0)) != positions.size())
      throwUsage("component_ids: expected an integer array of shape (" + std::to_string(positions.size()) +
                 ",)");
    components.assign(ids.data(), ids.data() + ids.shape(0));
  }
  if (Status valid = skeleton.validate(); !valid) check(valid);
  WeightsOptions options = weightsOptionsOf(given, method, influences, "nearest", 0, 128);
  for (int joint : options.joints) {
    if (joint < 0 || joint >= skeleton.jointCount())
      throwUsage("WeightsOptions.joints: expected joint indices below " +
                 std::to_string(skeleton.jointCount()) + ", found " + std::to_string(joint));
  }
  PythonProgress progress(std::move(progressCallable));
  options.progress = progress.callback();
  const WeightsMesh mesh{positions, indices, components};
  Result<SkinWeights> weights = withoutGil([&] { return computeSkinWeights(mesh, skeleton, options); });
  progress.rethrowIfRaised();
  SkinWeights out = unwrap(std::move(weights));
  const py::ssize_t rows = out.influences.vertexCount();
  const py::ssize_t per = out.influences.perVertex;
  py::array_t<int> joints({rows, per});
  std::copy(out.influences.joints.begin(), out.influences.joints.end(), joints.mutable_data());
  py::array_t<float> values = copyOf(out.influences.weights.data(), {rows, per});
  warnEach(out.report.warnings);
  return {joints, values, std::move(out.report)};
}

void bindWeightsFunctions(py::module_& module) {
  module.def(
      "compute_weights", &computeWeightsPython, py::arg("character"), py::kw_only(),
      py::arg("method") = "heat", py::arg("influences") = 4, py::arg("joint_source") = "rest",
      py::arg("fallback") = "nearest", py::arg("smooth") = 0, py::arg("voxel_resolution") = 128,
      py::arg("options") = py::none(), py::arg("progress") = py::none(),
      "Recomputes the skin of every mesh placed on a skeleton, like `rigforge weights`, on a copy: returns "
      "(new Character, CharacterWeightsReport); the input and Python views of its weights are unchanged.\n"
      "method: 'heat' (default), 'voxel' or 'nearest'. influences: 4 or 8 per vertex.\n"
      "joint_source: 'rest' (the skeleton's rest pose) or 'bind' (the old skin's bind pose).\n"
      "fallback: 'nearest' or 'voxel', for a mesh piece bone heat cannot solve.\n"
      "smooth: neighbour-averaging passes. voxel_resolution: voxels along the longest side (voxel).\n"
      "options: a WeightsOptions as the starting point; keyword arguments left at their defaults keep its "
      "values. progress: callable(fraction, stage) -> bool | None; False cancels (CancelledError).\n"
      "The report's warnings are issued as rigforge.Warning.");
  module.def(
      "compute_skin_weights", &computeSkinWeightsPython, py::arg("positions"), py::arg("indices"),
      py::arg("skeleton"), py::kw_only(), py::arg("method") = "heat", py::arg("influences") = 4,
      py::arg("options") = py::none(), py::arg("component_ids") = py::none(),
      py::arg("progress") = py::none(),
      "Skin weights of a bare triangle mesh for a skeleton at its rest pose (which must sit inside it).\n"
      "positions: (V, 3) model space, metres; indices: (T, 3) integers; component_ids: (V,) or None.\n"
      "Returns (joints (V, K) int32 skeleton joint indices, weights (V, K) float32 sorted and normalized, "
      "WeightsReport), K = influences. options: a WeightsOptions (its `joints` choose the deforming "
      "joints).");
}

// ---------------------------------------------------------------------------------------------------------
// The fitter and the humanoid check on bare meshes.

std::vector<std::string> humanoidJointNames() {
  std::vector<std::string> names;
  for (int j = 0; j < kHumanoidJointCount; ++j)
    names.emplace_back(humanoidJointName(static_cast<HumanoidJoint>(j)));
  return names;
}

void bindFitter(py::module_& module) {
  module.attr("HUMANOID_JOINT_NAMES") = humanoidJointNames();

  py::class_<HumanoidCheckOptions> checkOptions(module, "HumanoidCheckOptions",
                                                "Choices of the humanoid check.");
  checkOptions.def(py::init<>())
      .def_readwrite("seed", &HumanoidCheckOptions::seed, "int: of the surface samples");
  rangedField(checkOptions, "resolution", &HumanoidCheckOptions::resolution, 16, 1024,
              "int: voxels along the longest side of the bounding box (default 128)");
  rangedField(checkOptions, "closing_radius", &HumanoidCheckOptions::closingRadius, 0, 64,
              "int: voxels; holes up to about twice this are closed (default 1)");
  positiveField(checkOptions, "prominence", &HumanoidCheckOptions::prominence, 0.0f, 1.0f,
                "float: an extremity stands out by this fraction of the height (default 0.08)");
  rangedField(checkOptions, "symmetry_samples", &HumanoidCheckOptions::symmetrySamples, 10, 10000000,
              "int: area-weighted surface samples for the mirror test (default 4000)");

  py::class_<HumanoidFit>(module, "HumanoidFit", "A fitted humanoid skeleton (HUMANOID_JOINT_NAMES order).")
      .def_property_readonly(
          "joint_positions", [](const HumanoidFit& f) { return copyOfVectors(f.joints); },
          "(23, 3) float32 model-space joint positions, metres")
      .def_property_readonly(
          "joint_names", [](const HumanoidFit&) { return humanoidJointNames(); }, "list[str]")
      .def_property_readonly(
          "finger_joint_positions", [](const HumanoidFit& f) { return copyOfVectors(f.fingerJoints); },
          "(40, 3) float32 model-space finger joint positions, metres, after the 23 joints in the skeleton's "
          "order (left hand, then right; thumb to pinky; three joints and the tip's end); (0, 3) when a hand "
          "has no five separate fingers (detected says why)")
      .def_readonly("height", &HumanoidFit::height, "float: floor to head top, metres")
      .def_readonly("found_from", &HumanoidFit::foundFrom,
                    "list[str]: per joint (the 23, then the fingers'), what it was placed from and any later "
                    "move")
      .def_readonly("detected", &HumanoidFit::detected, "list[str]")
      .def_readonly("assumptions", &HumanoidFit::assumptions, "list[str]")
      .def_readonly("warnings", &HumanoidFit::warnings, "list[str]")
      .def(
          "skeleton", [](const HumanoidFit& f) { return unwrap(humanoidSkeleton(f.joints, f.fingerJoints)); },
          "Skeleton: the fit's joints (and fingers) with Mixamo names, each joint's +Y towards its main "
          "child.");

  module.def(
      "fit_humanoid",
      [](const py::object& positionsArray, const py::object& indicesArray,
         const std::optional<HumanoidFitOptions>& options) {
        const std::vector<Vec3> positions = pointsFrom(positionsArray, "positions");
        const std::vector<std::uint32_t> indices = indicesFrom(indicesArray, positions.size(), "indices");
        Result<HumanoidFit> fit = withoutGil(
            [&] { return fitHumanoid(positions, indices, options.value_or(HumanoidFitOptions{})); });
        return unwrap(std::move(fit));
      },
      py::arg("positions"), py::arg("indices"), py::kw_only(), py::arg("options") = py::none(),
      "Fits the 23-joint humanoid skeleton (and the fingers of hands with five separate ones) inside a mesh "
      "standing upright in RigForge's frame (metres, +Y "
      "up, "
      "facing +Z, left +X): positions (V, 3), indices (T, 3). Returns a HumanoidFit; errors say what could "
      "not "
      "be found.");
  module.def(
      "assess_humanoid",
      [](const py::object& positionsArray, const py::object& indicesArray, const py::object& jointsArray,
         const std::optional<HumanoidCheckOptions>& options) {
        const std::vector<Vec3> positions = pointsFrom(positionsArray, "positions");
        const std::vector<std::uint32_t> indices = indicesFrom(indicesArray, positions.size(), "indices");
        std::vector<Vec3> joints;
        if (!jointsArray.is_none()) joints = pointsFrom(jointsArray, "joints", kHumanoidJointCount);
        Result<HumanoidConfidence> confidence = withoutGil([&] {
          return assessHumanoid(positions, indices, joints, options.value_or(HumanoidCheckOptions{}));
        });
        return unwrap(std::move(confidence));
      },
      py::arg("positions"), py::arg("indices"), py::arg("joints") = py::none(), py::kw_only(),
      py::arg("options") = py::none(),
      "The humanoid check of a mesh in RigForge's frame: positions (V, 3), indices (T, 3) and optionally a "
      "fitted "
      "skeleton's joints (23, 3), all metres. Returns a HumanoidConfidence.");
}

// ---------------------------------------------------------------------------------------------------------
// Synthetic humanoids.

// A generated humanoid as Python sees it: the Character (mesh + skeleton) and its ground truth.
struct PythonSyntheticHumanoid {
  SyntheticHumanoidParams params;
  Character character;
  std::vector<Vec3> jointPositions;
  std::vector<Vec3> fingerJoints;
  float height = 0.0f;
};

void bindSynthetic(py::module_& module) {
  py::class_<SyntheticHumanoidParams> paramsClass(
      module, "SyntheticHumanoidParams",
      "What a synthetic humanoid looks like. Lengths are fractions of the height unless said otherwise, "
      "angles "
      "degrees. The defaults give an average adult in an A-pose meshed at 1 cm. generate_humanoid checks the "
      "ranges.");
  paramsClass.def(py::init<>())
      .def_static("t_pose", &tPose, "Arms horizontal, every other parameter at its default.")
      .def_static("a_pose", &aPose, "Arms 45° down, every other parameter at its default.")
      .def_readwrite("height", &SyntheticHumanoidParams::height, "float: metres, floor to head top (1.4–2.1)")
      .def_readwrite("leg_ratio", &SyntheticHumanoidParams::legRatio,
                     "float: hip-joint height / height (0.46–0.56)")
      .def_readwrite("arm_ratio", &SyntheticHumanoidParams::armRatio,
                     "float: shoulder-to-wrist length / height (0.28–0.35)")
      .def_readwrite("head_size", &SyntheticHumanoidParams::headSize,
                     "float: chin-to-head-top / height (0.11–0.15)")
      .def_readwrite("shoulder_width", &SyntheticHumanoidParams::shoulderWidth,
                     "float: distance between the upper-arm joints / height (0.18–0.24)")
      .def_readwrite("girth", &SyntheticHumanoidParams::girth, "float: multiplies every radius (0.8–1.4)")
      .def_readwrite("arm_angle", &SyntheticHumanoidParams::armAngle,
                     "float: degrees of the upper arm from the body's side: 0 hanging, 45 A-pose, 90 T-pose")
      .def_readwrite("elbow_bend", &SyntheticHumanoidParams::elbowBend,
                     "float: degrees, forearm bent forward")
      .def_readwrite("leg_spread", &SyntheticHumanoidParams::legSpread,
                     "float: degrees, each leg turned outward")
      .def_readwrite("knee_bend", &SyntheticHumanoidParams::kneeBend, "float: degrees, shin bent backward")
      .def_readwrite("foot_length", &SyntheticHumanoidParams::footLength,
                     "float: heel to toe tip / height (0.165 a human foot, 0.08 a stub)")
      .def_readwrite("voxel_size", &SyntheticHumanoidParams::voxelSize,
                     "float: marching-cubes spacing, metres (0.01 gives about 20k vertices)")
      .def_property(
          "fingers", [](const SyntheticHumanoidParams& p) { return std::string(toString(p.fingers)); },
          [](SyntheticHumanoidParams& p, const std::string& text) {
            const std::optional<SyntheticFingers> fingers = parseSyntheticFingers(text);
            if (!fingers) throwUsage("fingers: expected none, spread, together or fused, found " + text);
            p.fingers = *fingers;
          },
          "str: the hands: 'none' (a paddle), 'spread', 'together' or 'fused' fingers (separate fingers need "
          "voxel_size ≤ 0.005)")
      .def_readwrite("separate_parts", &SyntheticHumanoidParams::separateParts,
                     "bool: build the body of separate overlapping closed pieces (head, chest, pelvis, every "
                     "limb segment, each hand), as game characters often are")
      .def("__repr__", [](const SyntheticHumanoidParams& p) {
        std::ostringstream out;
        out << "SyntheticHumanoidParams(height=" << p.height << ", leg_ratio=" << p.legRatio
            << ", arm_ratio=" << p.armRatio << ", head_size=" << p.headSize
            << ", shoulder_width=" << p.shoulderWidth << ", girth=" << p.girth << ", arm_angle=" << p.armAngle
            << ", elbow_bend=" << p.elbowBend << ", leg_spread=" << p.legSpread
            << ", knee_bend=" << p.kneeBend << ", voxel_size=" << p.voxelSize << ", fingers='"
            << toString(p.fingers) << "')";
        return out.str();
      });

  py::class_<PythonSyntheticHumanoid>(
      module, "SyntheticHumanoid",
      "A generated humanoid with its ground truth, in RigForge's frame (metres, +Y "
      "up, facing +Z, feet on y = 0).")
      .def_property_readonly(
          "character",
          [](py::object self) {
            return py::cast(&self.cast<PythonSyntheticHumanoid&>().character,
                            py::return_value_policy::reference_internal, self);
          },
          "Character: one static watertight primitive and the ground-truth skeleton (rest pose = the "
          "generated "
          "pose), not skinned (refers into this object)")
      .def_readonly("params", &PythonSyntheticHumanoid::params, "SyntheticHumanoidParams it was made from")
      .def_property_readonly(
          "joint_positions", [](const PythonSyntheticHumanoid& h) { return copyOfVectors(h.jointPositions); },
          "(23, 3) float32 ground-truth model-space joint positions, metres (HUMANOID_JOINT_NAMES)")
      .def_property_readonly(
          "joint_names", [](const PythonSyntheticHumanoid&) { return humanoidJointNames(); },
          "list[str]: HUMANOID_JOINT_NAMES")
      .def_property_readonly(
          "finger_joint_positions",
          [](const PythonSyntheticHumanoid& h) { return copyOfVectors(h.fingerJoints); },
          "(40, 3) float32 ground-truth model-space finger joint positions, metres, in the skeleton's order "
          "after the 23 joints (left hand, then right; thumb to pinky; three joints and the tip's end); (0, "
          "3) "
          "for paddle hands")
      .def_readonly("height", &PythonSyntheticHumanoid::height, "float: measured floor-to-top extent, metres")
      .def("__repr__", [](const PythonSyntheticHumanoid& h) {
        std::ostringstream out;
        out << "<rigforge.SyntheticHumanoid " << h.height << " m, "
            << (h.character.meshes.empty() ? 0 : h.character.meshes.front().vertexCount()) << " vertices>";
        return out.str();
      });

  module.def(
      "random_humanoid_params",
      [](std::uint32_t seed, float voxelSize) {
        finiteIn(voxelSize, 0.001f, 0.1f, "voxel_size");
        return randomHumanoidParams(seed, voxelSize);
      },
      py::arg("seed"), py::arg("voxel_size") = 0.01f,
      "Random but plausible SyntheticHumanoidParams drawn from seed alone (the same seed, the same "
      "humanoid).");
  module.def(
      "generate_humanoid",
      [](const std::optional<SyntheticHumanoidParams>& given, const std::optional<std::uint32_t>& seed,
         bool referenceSkin) {
        if (given && seed) throwUsage("generate_humanoid: expected params or seed, found both");
        const SyntheticHumanoidParams params =
            seed ? randomHumanoidParams(*seed) : given.value_or(SyntheticHumanoidParams{});
        Result<PythonSyntheticHumanoid> made = withoutGil([&]() -> Result<PythonSyntheticHumanoid> {
          Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
          if (!humanoid) return humanoid.error();
          PythonSyntheticHumanoid out;
          out.params = params;
          if (referenceSkin) {
            Result<Character> skinned = toCharacterWithReferenceSkin(*humanoid);
            if (!skinned) return skinned.error();
            out.character = std::move(*skinned);
          } else {
            out.character = toCharacter(*humanoid);
          }
          out.jointPositions = std::move(humanoid->jointPositions);
          out.fingerJoints = std::move(humanoid->fingerJoints);
          out.height = humanoid->height;
          return out;
        });
        return unwrap(std::move(made));
      },
      py::arg("params") = py::none(), py::kw_only(), py::arg("seed") = py::none(),
      py::arg("reference_skin") = false,
      "Generates a synthetic humanoid (implicit capsules and ellipsoids meshed by marching cubes) from "
      "params (the "
      "default A-pose adult when None) or from random_humanoid_params(seed). Returns a SyntheticHumanoid; "
      "parameters out of range raise UsageError. reference_skin: its character carries the skin the "
      "generator "
      "designs (each part weighted to its joint, blended at joints), the reference weights are measured "
      "against.");

  py::class_<ScanDamage> damageClass(
      module, "ScanDamage",
      "Scan-like defects to put on a clean mesh, each on when non-zero, all drawn from "
      "one seed: subdivision, noise, holes, fins, flipped faces, loose pieces, duplicates.");
  damageClass.def(py::init<>()).def_readwrite("seed", &ScanDamage::seed, "int");
  rangedField(damageClass, "subdivisions", &ScanDamage::subdivisions, 0, 4,
              "int: passes of 1→4 midpoint subdivision");
  rangedField(damageClass, "noise_sigma", &ScanDamage::noiseSigma, 0.0f, 1.0f,
              "float: Gaussian noise on every vertex, m");
  rangedField(damageClass, "holes", &ScanDamage::holes, 0, 10000, "int: patches of removed faces");
  rangedField(damageClass, "hole_radius", &ScanDamage::holeRadius, 0.0f, 10.0f,
              "float: radius of each patch, metres");
  rangedField(damageClass, "fins", &ScanDamage::fins, 0, 1000000, "int: extra triangles on existing edges");
  rangedField(damageClass, "flip_fraction", &ScanDamage::flipFraction, 0.0f, 1.0f,
              "float: fraction of faces whose winding is reversed");
  rangedField(damageClass, "loose_pieces", &ScanDamage::loosePieces, 0, 10000,
              "int: small blobs floating around");
  rangedField(damageClass, "loose_radius", &ScanDamage::looseRadius, 0.0f, 10.0f,
              "float: blob radius, metres");
  rangedField(damageClass, "duplicate_fraction", &ScanDamage::duplicateFraction, 0.0f, 1.0f,
              "float: fraction of faces given their own copies of their vertices");

  module.def(
      "apply_scan_damage",
      [](const Character& character, const ScanDamage& damage) {
        if (!character.skins.empty())
          throwUsage("character: expected a static (unskinned) character, found skins");
        auto out = std::make_unique<Character>(character);
        std::vector<std::string> applied;
        withoutGil([&] {
          for (Mesh& mesh : out->meshes) {
            for (Primitive& primitive : mesh.primitives) {
              std::vector<std::string> sentences;
              primitive = applyScanDamage(primitive, damage, &sentences);
              applied.insert(applied.end(), sentences.begin(), sentences.end());
            }
          }
          return 0;
        });
        return std::tuple<std::unique_ptr<Character>, std::vector<std::string>>(std::move(out),
                                                                                std::move(applied));
      },
      py::arg("character"), py::arg("damage"),
      "A NEW Character whose every primitive carries the defects of `damage`, and the sentences saying what "
      "was "
      "done: (Character, list[str]). The character must be static (no skins).");
}

}  // namespace

void bindRig(py::module_& module) {
  bindPrepareOptions(module);
  bindWeightsOptions(module);
  bindRigOptions(module);
  bindRigReports(module);
  bindExternalRiggers(module);
  bindRigFunction(module);
  bindWeightsReports(module);
  bindWeightsFunctions(module);
  bindFitter(module);
  bindSynthetic(module);
}

}  // namespace rigforge::python
