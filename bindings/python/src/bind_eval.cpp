#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "json_values.hpp"
#include "names.hpp"
#include "progress.hpp"
#include "rig_inputs.hpp"
#include "rig_options.hpp"
#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/eval/ik_comparison.hpp"
#include "rigforge/eval/rig_evaluation.hpp"
#include "rigforge/eval/rig_evaluation_report.hpp"
#include "rigforge/ik/solver_kind.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// ---------------------------------------------------------------------------------------------------------
// The rig metrics.

const Skeleton& firstSkeleton(const Character& character, int skeleton, const std::string& what) {
  if (skeleton < 0 || skeleton >= static_cast<int>(character.skeletons.size()))
    throwUsage(what + ": expected a skeleton index below " + std::to_string(character.skeletons.size()) +
               ", found " + std::to_string(skeleton));
  return character.skeletons[static_cast<size_t>(skeleton)];
}

void requireValid(const Skeleton& skeleton) { check(skeleton.validate()); }

void bindMetricTypes(py::module_& module) {
  py::class_<HumanoidTopology>(module, "HumanoidTopology",
                               "Whether a skeleton has the 23-joint humanoid topology of RigForge's fitter.")
      .def_readonly("ok", &HumanoidTopology::ok, "bool: every template joint found with the expected parent")
      .def_readonly("expected", &HumanoidTopology::expected, "int: joints of the humanoid template")
      .def_readonly("found", &HumanoidTopology::found, "int: of those, present in the skeleton")
      .def_readonly("missing", &HumanoidTopology::missing, "list[str]: canonical text of missing joints")
      .def_readonly("wrong_parents", &HumanoidTopology::wrongParents, "list[str]");

  py::class_<LimbLabelCheck>(module, "LimbLabelCheck",
                             "Whether the armature analysis labels a rig's limbs as a "
                             "humanoid's.")
      .def_readonly("ok", &LimbLabelCheck::ok, "bool")
      .def_readonly("limbs", &LimbLabelCheck::limbs, "list[str]: e.g. 'arm.L: LeftShoulder … LeftHand (4)'")
      .def_readonly("problems", &LimbLabelCheck::problems, "list[str]: e.g. 'no leg.R limb'");

  py::class_<JointErrorEntry>(module, "JointErrorEntry", "The position error of one paired joint.")
      .def_readonly("name", &JointErrorEntry::name, "str: evaluated joint name")
      .def_readonly("reference_name", &JointErrorEntry::referenceName, "str: reference joint name")
      .def_property_readonly(
          "canonical", [](const JointErrorEntry& e) { return std::string(toString(e.joint)); },
          "str: the canonical joint, e.g. 'upperArm.L'")
      .def_readonly("error", &JointErrorEntry::error, "float: distance, metres");

  py::class_<JointPositionError>(
      module, "JointPositionError",
      "Joint position error of an evaluated rig against a reference, paired by name.")
      .def_readonly("paired", &JointPositionError::paired, "int: joints paired")
      .def_readonly("mean", &JointPositionError::mean, "float: metres")
      .def_readonly("max", &JointPositionError::max, "float: metres")
      .def_readonly("mean_percent", &JointPositionError::meanPercent, "float: % of the height")
      .def_readonly("max_percent", &JointPositionError::maxPercent, "float: % of the height")
      .def_readonly("worst_joint", &JointPositionError::worstJoint, "str: '' when nothing paired")
      .def_readonly("joints", &JointPositionError::joints, "list[JointErrorEntry], in evaluated order")
      .def_readonly("unpaired_evaluated", &JointPositionError::unpairedEvaluated, "list[str]")
      .def_readonly("unpaired_reference", &JointPositionError::unpairedReference, "list[str]");

  py::class_<JointsInside>(module, "JointsInside", "Whether every joint lies inside the mesh (ray votes).")
      .def_readonly("inside", &JointsInside::inside, "int")
      .def_readonly("outside", &JointsInside::outside, "int")
      .def_readonly("outside_names", &JointsInside::outsideNames, "list[str]")
      .def_property_readonly(
          "votes",
          [](const JointsInside& j) {
            return copyOf(j.votes.data(), {static_cast<py::ssize_t>(j.votes.size())});
          },
          "(J,) float64: per joint, the fraction of rays saying inside");

  py::class_<SymmetryPairError>(module, "SymmetryPairError", "The mirror error of one left/right pair.")
      .def_readonly("left", &SymmetryPairError::left, "str")
      .def_readonly("right", &SymmetryPairError::right, "str")
      .def_readonly("error", &SymmetryPairError::error, "float: |left − mirror(right)|, metres");

  py::class_<SymmetryError>(module, "SymmetryError", "Symmetry error of a skeleton's left/right joint pairs.")
      .def_readonly("pairs", &SymmetryError::pairs, "int")
      .def_readonly("mean", &SymmetryError::mean, "float: metres")
      .def_readonly("max", &SymmetryError::max, "float: metres")
      .def_readonly("mean_percent", &SymmetryError::meanPercent, "float: % of the height")
      .def_readonly("max_percent", &SymmetryError::maxPercent, "float: % of the height")
      .def_readonly("per_pair", &SymmetryError::perPair, "list[SymmetryPairError]");

  py::class_<SkinComparisonOptions> skinOptions(module, "SkinComparisonOptions",
                                                "Thresholds of the skin-quality comparison.");
  skinOptions.def(py::init<>());
  positiveField(skinOptions, "torn_stretch", &SkinComparisonOptions::tornStretch, 0.0f, 1e6f,
                "float: an edge longer than this × its rest length is torn (default 2)");
  rangedField(skinOptions, "stuck_fraction", &SkinComparisonOptions::stuckFraction, 0.0f, 1.0f,
              "float: a vertex moving less than this fraction of the reference's motion… (default 0.1)");
  rangedField(skinOptions, "stuck_min_motion", &SkinComparisonOptions::stuckMinMotion, 0.0f, 1e6f,
              "float: …where the reference moves it more than this, metres, is stuck (default 0.05)");
  rangedField(skinOptions, "beyond_percent", &SkinComparisonOptions::beyondPercent, 0.0f, 100.0f,
              "float: a vertex farther than this % of the height in some frame counts as beyond (default 2)");

  py::class_<SkinComparison>(module, "SkinComparison",
                             "Skin quality of an evaluated rig against a reference playing the same motion.")
      .def_readonly("frames", &SkinComparison::frames, "int (0: sizes did not match)")
      .def_readonly("vertices", &SkinComparison::vertices, "int")
      .def_readonly("mean", &SkinComparison::mean, "float: metres over every vertex and frame")
      .def_readonly("p95", &SkinComparison::p95, "float: 95th percentile, metres")
      .def_readonly("max", &SkinComparison::max, "float: metres")
      .def_readonly("mean_percent", &SkinComparison::meanPercent, "float: % of the height")
      .def_readonly("p95_percent", &SkinComparison::p95Percent, "float: % of the height")
      .def_readonly("max_percent", &SkinComparison::maxPercent, "float: % of the height")
      .def_readonly("torn_vertices", &SkinComparison::tornVertices, "int: evaluated rig")
      .def_readonly("reference_torn_vertices", &SkinComparison::referenceTornVertices, "int: reference rig")
      .def_readonly("torn_beyond_reference", &SkinComparison::tornBeyondReference, "int")
      .def_readonly("stuck_vertices", &SkinComparison::stuckVertices, "int")
      .def_readonly("vertices_beyond", &SkinComparison::verticesBeyond,
                    "int: vertices farther than beyond_percent of the height in some frame")
      .def_readonly("vertices_beyond_percent", &SkinComparison::verticesBeyondPercent,
                    "float: % of vertices");
}

void bindMetricFunctions(py::module_& module) {
  module.def(
      "joint_position_error",
      [](const Skeleton& evaluated, const py::object& evaluatedPositions, const Skeleton& reference,
         const py::object& referencePositions, float height) {
        requireValid(evaluated);
        requireValid(reference);
        const std::vector<Vec3> a =
            pointsFrom(evaluatedPositions, "evaluated_positions", evaluated.jointCount());
        const std::vector<Vec3> b =
            pointsFrom(referencePositions, "reference_positions", reference.jointCount());
        if (!(height > 0.0f) || !std::isfinite(height))
          throwUsage("height: expected metres > 0, found " + numberText(height));
        return jointPositionError(evaluated, a, reference, b, height);
      },
      py::arg("evaluated"), py::arg("evaluated_positions"), py::arg("reference"),
      py::arg("reference_positions"), py::arg("height"),
      "Joint position error of an evaluated skeleton against a reference, joints paired by canonical name "
      "(any "
      "built-in profile): positions (J, 3) model space, metres, one per joint of each skeleton; height "
      "(metres) "
      "scales the percentages. Returns a JointPositionError.");
  module.def(
      "chamfer_joint_distance",
      [](const py::object& a, const py::object& b) {
        return chamferJointDistance(pointsFrom(a, "a"), pointsFrom(b, "b"));
      },
      py::arg("a"), py::arg("b"),
      "RigNet's CD-J2J between two joint sets (N, 3) and (M, 3): the symmetric mean nearest-joint distance, "
      "metres (0 when either is empty).");
  module.def(
      "inside_vote_fraction",
      [](const Vec3& point, const py::object& positionsArray, const py::object& indicesArray,
         int directions) {
        if (directions < 1 || directions > 32)
          throwUsage("directions: expected 1 to 32, found " + std::to_string(directions));
        if (!point.allFinite()) throwUsage("point: expected finite coordinates");
        const std::vector<Vec3> positions = pointsFrom(positionsArray, "positions");
        const std::vector<std::uint32_t> indices = indicesFrom(indicesArray, positions.size(), "indices");
        InsideTestOptions options;
        options.directions = directions;
        return insideVoteFraction(point, positions, indices, options);
      },
      py::arg("point"), py::arg("positions"), py::arg("indices"), py::kw_only(), py::arg("directions") = 9,
      "The fraction in [0, 1] of rays from point (3,) that cross the triangle mesh (positions (V, 3), "
      "indices "
      "(T, 3)) an odd number of times.");
  module.def(
      "joints_inside_mesh",
      [](const std::vector<std::string>& names, const py::object& jointsArray,
         const py::object& positionsArray, const py::object& indicesArray, int directions) {
        if (directions < 1 || directions > 32)
          throwUsage("directions: expected 1 to 32, found " + std::to_string(directions));
        const std::vector<Vec3> joints = pointsFrom(jointsArray, "joints", static_cast<long>(names.size()));
        const std::vector<Vec3> positions = pointsFrom(positionsArray, "positions");
        const std::vector<std::uint32_t> indices = indicesFrom(indicesArray, positions.size(), "indices");
        InsideTestOptions options;
        options.directions = directions;
        return withoutGil([&] { return jointsInsideMesh(names, joints, positions, indices, options); });
      },
      py::arg("names"), py::arg("joints"), py::arg("positions"), py::arg("indices"), py::kw_only(),
      py::arg("directions") = 9,
      "The inside test for every joint: names list[str] and joints (J, 3), against the mesh positions (V, 3) "
      "and "
      "indices (T, 3), same space. Returns a JointsInside.");
  module.def(
      "symmetry_error",
      [](const Skeleton& skeleton, const py::object& positionsArray, float height, const Vec3& normal,
         float offset) {
        requireValid(skeleton);
        const std::vector<Vec3> positions = pointsFrom(positionsArray, "positions", skeleton.jointCount());
        if (!(height > 0.0f) || !std::isfinite(height))
          throwUsage("height: expected metres > 0, found " + numberText(height));
        if (!normal.allFinite() || normal.norm() < 1e-6f)
          throwUsage("normal: expected a non-zero finite vector");
        if (!std::isfinite(offset)) throwUsage("offset: expected a finite number");
        return symmetryError(skeleton, positions, height, MirrorPlane{normal.normalized(), offset});
      },
      py::arg("skeleton"), py::arg("positions"), py::arg("height"), py::kw_only(),
      py::arg("normal") = Vec3(Vec3::UnitX()), py::arg("offset") = 0.0f,
      "Symmetry error of joint positions (J, 3) across the plane normal · p = offset (default x = 0): every "
      "left/right canonical pair's distance to its partner's mirror image. Returns a SymmetryError.");
  module.def(
      "fit_mirror_plane_x",
      [](const Skeleton& skeleton, const py::object& positionsArray) {
        requireValid(skeleton);
        const MirrorPlane plane =
            fitMirrorPlaneX(skeleton, pointsFrom(positionsArray, "positions", skeleton.jointCount()));
        return std::pair<Vec3, float>(plane.normal, plane.offset);
      },
      py::arg("skeleton"), py::arg("positions"),
      "The plane x = c that best fits the left/right pairs' midpoints: (normal (3,), offset c metres).");
  module.def(
      "check_humanoid_topology",
      [](const Skeleton& skeleton) {
        requireValid(skeleton);
        return checkHumanoidTopology(skeleton);
      },
      py::arg("skeleton"), "Whether the skeleton has the fitter's 23-joint topology: a HumanoidTopology.");
  module.def(
      "check_limb_labels",
      [](const Character& character, int skeleton) {
        firstSkeleton(character, skeleton, "skeleton");
        ArmatureAnalysis analysis = unwrap(analyzeArmature(character, skeleton));
        return checkLimbLabels(analysis);
      },
      py::arg("character"), py::arg("skeleton") = 0,
      "Whether the armature analysis of the character's skeleton labels spine, neck, both arms and both "
      "legs, "
      "each sided joint on its side: a LimbLabelCheck.");
  module.def(
      "canonical_joints_of",
      [](const Skeleton& skeleton) {
        std::vector<std::optional<std::string>> out;
        for (const std::optional<CanonicalJoint>& joint : canonicalJointsOf(skeleton))
          out.push_back(joint ? std::optional<std::string>(toString(*joint)) : std::nullopt);
        return out;
      },
      py::arg("skeleton"),
      "The canonical joint ('upperArm.L', …) of every joint of the skeleton from its best-matching name "
      "profile, "
      "None for names no profile knows: list[str | None].");
  module.def(
      "compare_skinned_motion",
      [](const py::object& restArray, const py::object& indicesArray, const py::object& evaluatedArray,
         const py::object& referenceArray, float height,
         const std::optional<SkinComparisonOptions>& options) {
        const std::vector<Vec3> rest = pointsFrom(restArray, "rest");
        const std::vector<std::uint32_t> indices = indicesFrom(indicesArray, rest.size(), "indices");
        const auto frames = [&](const py::object& object, const char* what) {
          py::array array = py::array::ensure(object);
          if (!array || array.ndim() != 3 || array.shape(1) != static_cast<py::ssize_t>(rest.size()) ||
              array.shape(2) != 3)
            throwUsage(std::string(what) + ": expected an array of shape (F, " + std::to_string(rest.size()) +
                       ", 3)" + (array ? ", found " + shapeText(array) : std::string()));
          return pointsFrom(array.attr("reshape")(-1, 3), what);
        };
        const std::vector<Vec3> evaluated = frames(evaluatedArray, "evaluated");
        const std::vector<Vec3> reference = frames(referenceArray, "reference");
        if (evaluated.size() != reference.size())
          throwUsage("reference: expected as many frames as evaluated");
        if (!(height > 0.0f) || !std::isfinite(height))
          throwUsage("height: expected metres > 0, found " + numberText(height));
        return withoutGil([&] {
          return compareSkinnedMotion(rest, indices, evaluated, reference, height,
                                      options.value_or(SkinComparisonOptions{}));
        });
      },
      py::arg("rest"), py::arg("indices"), py::arg("evaluated"), py::arg("reference"), py::arg("height"),
      py::kw_only(), py::arg("options") = py::none(),
      "Compares two skinned animations of one mesh: rest (V, 3) and indices (T, 3) give the edges; evaluated "
      "and "
      "reference (F, V, 3) skinned positions in the rest's space, metres; height scales the percentages. "
      "Returns "
      "a SkinComparison (distances, torn and stuck vertices).");
}

// ---------------------------------------------------------------------------------------------------------
// The rig evaluation.

// Thrown from the evaluation's progress callback to stop the run between two cases.
struct EvaluationStopped {};

void bindRigEvaluation(py::module_& module) {
  py::class_<RigEvaluationOptions> optionsClass(module, "RigEvaluationOptions",
                                                "What a rig evaluation runs (`rigforge eval-rig`): synthetic "
                                                "humanoids from a seed, the real meshes, the "
                                                "motion the skins play.");
  optionsClass.def(py::init<>())
      .def_readwrite("seed", &RigEvaluationOptions::seed,
                     "int: first seed of random_humanoid_params (default 1)")
      .def_readwrite("real", &RigEvaluationOptions::real, "bool: also HUMAN.blend and BCN_Epileptic.X")
      .def_readwrite("models_dir", &RigEvaluationOptions::modelsDir, "str: Debian's assimp-testmodels folder")
      .def_readwrite("motion", &RigEvaluationOptions::motion,
                     "str: clip file the skins play, '' for models_dir/BVH/01_01.bvh")
      .def_readwrite("keep_dir", &RigEvaluationOptions::keepDir,
                     "str: folder to write every rigged character into as <case>.glb, '' for none")
      .def_property(
          "weights", [](const RigEvaluationOptions& o) { return std::string(toString(o.weights)); },
          [](RigEvaluationOptions& o, const std::string& text) {
            o.weights = parseName(text, parseWeightsMethod, "weights", "heat, voxel or nearest");
          },
          "str: skin weights of the evaluated rigs, 'heat' (default), 'voxel' or 'nearest'");
  rangedField(optionsClass, "count", &RigEvaluationOptions::count, 0, 100000,
              "int: synthetic humanoids, seeds seed … seed + count − 1 (default 100)");
  rangedField(optionsClass, "voxel_size", &RigEvaluationOptions::voxelSize, 0.004f, 0.05f,
              "float: marching-cubes spacing of the humanoids, metres (default 0.01)");
  optionsClass.def_property(
      "fingers", [](const RigEvaluationOptions& o) { return std::string(toString(o.fingers)); },
      [](RigEvaluationOptions& o, const std::string& text) {
        o.fingers = parseName(text, parseSyntheticFingers, "fingers", "none, spread, together or fused");
      },
      "str: the synthetic humanoids' hands, 'none' (paddles, default), 'spread', 'together' or 'fused' "
      "(separate fingers need voxel_size ≤ 0.005); the finger joints' error is measured apart");
  optionsClass.def_readwrite("separate_parts", &RigEvaluationOptions::separateParts,
                             "bool: humanoids built of separate overlapping pieces");
  rangedField(optionsClass, "skin_frames", &RigEvaluationOptions::skinFrames, 1, 1000,
              "int: frames of the clip each skin check compares (default 24)");

  py::class_<RigCaseResult>(module, "RigCaseResult",
                            "Everything measured on one rigged mesh. Percentages are of the rig's height.")
      .def_readonly("name", &RigCaseResult::name, "str: 'seed 17', 'HUMAN.blend', …")
      .def_readonly("kind", &RigCaseResult::kind, "str: 'synthetic' or 'real'")
      .def_readonly("setup", &RigCaseResult::setup,
                    "str: proportions and pose, or the file and its reference")
      .def_readonly("valid", &RigCaseResult::valid, "bool: a valid humanoid rig with finite joints came out")
      .def_readonly("error", &RigCaseResult::error, "str: why not, when not valid")
      .def_readonly("height", &RigCaseResult::height, "float: metres, of the rigged mesh")
      .def_readonly("vertices", &RigCaseResult::vertices, "int")
      .def_readonly("triangles", &RigCaseResult::triangles, "int")
      .def_readonly("topology", &RigCaseResult::topology, "HumanoidTopology")
      .def_readonly("labels", &RigCaseResult::labels, "LimbLabelCheck")
      .def_readonly("has_reference_joints", &RigCaseResult::hasReferenceJoints,
                    "bool: joints and chamfer apply")
      .def_readonly("joints", &RigCaseResult::joints,
                    "JointPositionError against the reference joints (the fingers' apart)")
      .def_readonly("has_finger_truth", &RigCaseResult::hasFingerTruth,
                    "bool: the reference has finger joints (a synthetic humanoid with fingers)")
      .def_readonly("finger_joints_fitted", &RigCaseResult::fingerJointsFitted,
                    "int: finger joints in the rig")
      .def_readonly("fingers", &RigCaseResult::fingers,
                    "JointPositionError of the fingers' three joints each (paired 0 when the rig has none)")
      .def_readonly("chamfer", &RigCaseResult::chamfer, "float: CD-J2J against the reference joints, metres")
      .def_readonly("chamfer_percent", &RigCaseResult::chamferPercent, "float: % of the height")
      .def_readonly("inside", &RigCaseResult::inside, "JointsInside")
      .def_readonly("symmetry", &RigCaseResult::symmetry, "SymmetryError across x = 0")
      .def_readonly("has_skin", &RigCaseResult::hasSkin, "bool: skin applies")
      .def_readonly("skin_reference", &RigCaseResult::skinReference, "str: what the skins were compared with")
      .def_readonly("skin", &RigCaseResult::skin, "SkinComparison")
      .def_readonly("notes", &RigCaseResult::notes, "list[str]")
      .def_readonly("kept", &RigCaseResult::kept, "str: path of the written rigged character, '' when none")
      .def_readonly("seconds", &RigCaseResult::seconds, "float: rig + measurements, wall time")
      .def(
          "to_dict", [](const RigCaseResult& c) { return pythonOf(toJson(c)); },
          "dict: the case as in `rigforge eval-rig --json` (per-joint errors in metres and %).")
      .def("__repr__", [](const RigCaseResult& c) {
        std::ostringstream out;
        out << "<rigforge.RigCaseResult " << c.name << ": " << (c.valid ? "valid" : "invalid: " + c.error);
        if (c.valid && c.hasReferenceJoints)
          out << ", joint error mean " << c.joints.meanPercent << " % max " << c.joints.maxPercent << " %";
        out << ">";
        return out.str();
      });

  py::class_<RigEvaluationSummary>(
      module, "RigEvaluationSummary",
      "The aggregate of the synthetic cases against the rigging targets: 100 % valid, "
      "mean joint error ≤ 2 % and max ≤ 5 % of the height.")
      .def_readonly("cases", &RigEvaluationSummary::cases, "int: synthetic cases")
      .def_readonly("valid", &RigEvaluationSummary::valid, "int: of those with a valid rig")
      .def_readonly("mean_error_percent", &RigEvaluationSummary::meanErrorPercent, "float")
      .def_readonly("max_error_percent", &RigEvaluationSummary::maxErrorPercent, "float")
      .def_readonly("mean_of_case_max_percent", &RigEvaluationSummary::meanOfCaseMaxPercent, "float")
      .def_readonly("worst_case", &RigEvaluationSummary::worstCase, "str")
      .def_readonly("cases_over_max", &RigEvaluationSummary::casesOverMax, "int")
      .def_readonly("chamfer_percent", &RigEvaluationSummary::chamferPercent, "float: mean CD-J2J")
      .def_readonly("joints_outside", &RigEvaluationSummary::jointsOutside, "int: over all synthetic rigs")
      .def_readonly("symmetry_mean_percent", &RigEvaluationSummary::symmetryMeanPercent, "float")
      .def_readonly("skin_mean_percent", &RigEvaluationSummary::skinMeanPercent, "float")
      .def_readonly("skin_p95_percent", &RigEvaluationSummary::skinP95Percent, "float")
      .def_readonly("skin_max_percent", &RigEvaluationSummary::skinMaxPercent, "float")
      .def_readonly("torn_vertices", &RigEvaluationSummary::tornVertices, "int")
      .def_readonly("reference_torn_vertices", &RigEvaluationSummary::referenceTornVertices, "int")
      .def_readonly("torn_beyond_reference", &RigEvaluationSummary::tornBeyondReference, "int")
      .def_readonly("stuck_vertices", &RigEvaluationSummary::stuckVertices, "int")
      .def_readonly("finger_cases", &RigEvaluationSummary::fingerCases,
                    "int: valid cases whose reference has fingers")
      .def_readonly("finger_cases_fitted", &RigEvaluationSummary::fingerCasesFitted,
                    "int: of those, rigs with both hands' fingers")
      .def_readonly("finger_mean_percent", &RigEvaluationSummary::fingerMeanPercent,
                    "float: over every paired finger joint")
      .def_readonly("finger_max_percent", &RigEvaluationSummary::fingerMaxPercent, "float")
      .def_readonly("valid_target_met", &RigEvaluationSummary::validTargetMet, "bool")
      .def_readonly("mean_target_met", &RigEvaluationSummary::meanTargetMet, "bool")
      .def_readonly("max_target_met", &RigEvaluationSummary::maxTargetMet, "bool")
      .def(
          "target_lines", [](const RigEvaluationSummary& s) { return rigTargetLines(s); },
          "list[str]: one line per target, e.g. 'valid rigs 100/100 (target 100 %): met'.");

  py::class_<RigEvaluation>(module, "RigEvaluation", "A whole rig-evaluation run.")
      .def_readonly("options", &RigEvaluation::options, "RigEvaluationOptions")
      .def_readonly("synthetic", &RigEvaluation::synthetic, "list[RigCaseResult]")
      .def_readonly("real", &RigEvaluation::real, "list[RigCaseResult]")
      .def_readonly("summary", &RigEvaluation::summary, "RigEvaluationSummary")
      .def_readonly("seconds", &RigEvaluation::seconds, "float: wall time")
      .def(
          "to_dict", [](const RigEvaluation& e) { return pythonOf(toJson(e)); },
          "dict: the document `rigforge eval-rig --json` writes.")
      .def(
          "to_markdown", [](const RigEvaluation& e) { return rigEvaluationToMarkdown(e); },
          "str: the Markdown report `rigforge eval-rig` prints.");

  const auto optionsOf = [](const std::optional<RigEvaluationOptions>& given) {
    return given.value_or(RigEvaluationOptions{});
  };
  module.def(
      "evaluate_synthetic_humanoid",
      [optionsOf](std::uint32_t seed, const std::optional<RigEvaluationOptions>& given) {
        const RigEvaluationOptions options = optionsOf(given);
        return withoutGil([&] { return evaluateSyntheticHumanoid(seed, options); });
      },
      py::arg("seed"), py::kw_only(), py::arg("options") = py::none(),
      "Rigs synthetic humanoid `seed` natively and measures it against its ground truth (joints, Chamfer, "
      "inside, "
      "symmetry, topology, labels, skin while playing options.motion). A failed rig is a RigCaseResult with "
      "valid False, not an error.");
  module.def(
      "evaluate_static_mesh",
      [optionsOf](const std::string& path, const std::optional<RigEvaluationOptions>& given) {
        const RigEvaluationOptions options = optionsOf(given);
        return withoutGil([&] { return evaluateStaticMesh(path, options); });
      },
      py::arg("path"), py::kw_only(), py::arg("options") = py::none(),
      "Rigs a static mesh file (HUMAN.blend) natively: topology, labels, inside, symmetry, and the skin "
      "against "
      "the same skeleton with nearest-bone weights. Returns a RigCaseResult.");
  module.def(
      "evaluate_against_own_rig",
      [optionsOf](const std::string& path, const std::optional<RigEvaluationOptions>& given) {
        const RigEvaluationOptions options = optionsOf(given);
        return withoutGil([&] { return evaluateAgainstOwnRig(path, options); });
      },
      py::arg("path"), py::kw_only(), py::arg("options") = py::none(),
      "Strips a rigged file's skin (BCN_Epileptic.X), rigs the mesh natively and compares with the file's "
      "own "
      "skeleton and skin. Returns a RigCaseResult.");
  module.def(
      "run_rig_evaluation",
      [](const std::optional<RigEvaluationOptions>& given, const std::optional<int>& count,
         const std::optional<std::uint32_t>& seed, py::object progressCallable) {
        RigEvaluationOptions options = given.value_or(RigEvaluationOptions{});
        if (count) {
          if (*count < 0 || *count > 100000)
            throwUsage("count: expected 0 to 100000, found " + std::to_string(*count));
          options.count = *count;
        }
        if (seed) options.seed = *seed;
        PythonProgress progress(std::move(progressCallable));
        const ProgressCallback callback = progress.callback();
        if (callback) {
          options.progress = [callback](int done, int total, const std::string& next) {
            const float fraction = total > 0 ? static_cast<float>(done) / static_cast<float>(total) : 0.0f;
            if (!callback(fraction, next)) throw EvaluationStopped{};
          };
        }
        Result<RigEvaluation> evaluation = makeError(ErrorCode::kCancelled, "rig evaluation: cancelled");
        bool stopped = false;
        withoutGil([&] {
          try {
            evaluation = runRigEvaluation(options);
          } catch (const EvaluationStopped&) {
            stopped = true;
          }
          return 0;
        });
        progress.rethrowIfRaised();
        if (stopped) throw ErrorException{cancelledError("rig evaluation")};
        RigEvaluation out = unwrap(std::move(evaluation));
        if (callback && !callback(1.0f, "finished")) {
          progress.rethrowIfRaised();
          throw ErrorException{cancelledError("rig evaluation")};
        }
        out.options.progress = nullptr;
        return out;
      },
      py::arg("options") = py::none(), py::kw_only(), py::arg("count") = py::none(),
      py::arg("seed") = py::none(), py::arg("progress") = py::none(),
      "The whole rig evaluation, like `rigforge eval-rig`: options.count synthetic humanoids (count and seed "
      "override the options' when given), then the real meshes when options.real, and the summary. Returns a "
      "RigEvaluation. progress: callable(fraction, stage) -> bool | None, called before each case with the "
      "case's "
      "name; False cancels (CancelledError).");
  module.def("summarize_rig_cases", &summarizeRigCases, py::arg("cases"),
             "The RigEvaluationSummary of a list of synthetic RigCaseResult.");
}

// ---------------------------------------------------------------------------------------------------------
// The IK comparison.

IkTargetSet targetSetOf(const std::string& text) {
  for (IkTargetSet set : {IkTargetSet::kReachable, IkTargetSet::kUnreachable, IkTargetSet::kTracking})
    if (text == toString(set)) return set;
  throwUsage("target_set: expected reachable, unreachable or tracking, found '" + text + "'");
}

void bindIkComparison(py::module_& module) {
  py::class_<IkMeasureOptions> measure(module, "IkMeasureOptions", "What one IK measurement runs.");
  measure.def(py::init<>());
  positiveField(measure, "tolerance_fraction", &IkMeasureOptions::toleranceFraction, 0.0, 1.0,
                "float: success tolerance as a fraction of the chain's reach (default 1e-3)");
  rangedField(measure, "max_iterations", &IkMeasureOptions::maxIterations, 1, 100000,
              "int: iteration budget of our solvers (default 50)");
  rangedField(measure, "repetitions", &IkMeasureOptions::repetitions, 1, 1000,
              "int: timing repetitions over the whole case list (default 5)");

  py::class_<IkComparisonOptions> comparison(module, "IkComparisonOptions",
                                             "The whole IK comparison (`rigforge bench-ik`).");
  comparison.def(py::init<>())
      .def_static("quick", &IkComparisonOptions::quick,
                  "The small configuration of `rigforge bench-ik --quick`.")
      .def_property(
          "chain_lengths", [](const IkComparisonOptions& o) { return o.chainLengths; },
          [](IkComparisonOptions& o, const std::vector<int>& lengths) {
            for (int joints : lengths)
              if (joints < 2 || joints > 1000)
                throwUsage("chain_lengths: expected joints in [2, 1000], found " + std::to_string(joints));
            o.chainLengths = lengths;
          },
          "list[int]: joints per benchmark chain (each ≥ 2; default [2, 3, 5, 10, 30])")
      .def_readwrite("measure", &IkComparisonOptions::measure, "IkMeasureOptions (edited in place)")
      .def_readwrite("include_kdl", &IkComparisonOptions::includeKdl, "bool: also orocos KDL's LMA and NR_JL")
      .def_readwrite("seed", &IkComparisonOptions::seed, "int");
  rangedField(comparison, "cases_per_set", &IkComparisonOptions::casesPerSet, 1, 1000000,
              "int: targets per set (tracking: frames), default 200");

  py::class_<IkSolverStats>(module, "IkSolverStats", "How one solver did on one target set.")
      .def_readonly("solver", &IkSolverStats::solver, "str: solver kind, 'kdl-lma' or 'kdl-nr-jl'")
      .def_property_readonly(
          "target_set", [](const IkSolverStats& s) { return std::string(toString(s.set)); },
          "str: 'reachable', 'unreachable' or 'tracking'")
      .def_readonly("joints", &IkSolverStats::joints, "int")
      .def_readonly("solves", &IkSolverStats::solves, "int")
      .def_readonly("success_rate", &IkSolverStats::successRate, "float in [0, 1]")
      .def_readonly("mean_iterations", &IkSolverStats::meanIterations, "float")
      .def_readonly("p95_iterations", &IkSolverStats::p95Iterations, "float")
      .def_readonly("microseconds_per_solve", &IkSolverStats::microsecondsPerSolve,
                    "float: fastest repetition")
      .def_readonly("mean_error", &IkSolverStats::meanError, "float: metres")
      .def_readonly("median_error", &IkSolverStats::medianError, "float: metres")
      .def_readonly("p95_error", &IkSolverStats::p95Error, "float: metres")
      .def_readonly("max_error", &IkSolverStats::maxError, "float: metres")
      .def_readonly("ratio_to_kdl_lma", &IkSolverStats::ratioToKdlLma,
                    "float: KDL LMA µs ÷ this solver's (0: not run)")
      .def("__repr__", [](const IkSolverStats& s) {
        std::ostringstream out;
        out << "<rigforge.IkSolverStats " << s.solver << " " << toString(s.set) << " " << s.joints
            << " joints: success " << s.successRate << ", " << s.microsecondsPerSolve << " µs>";
        return out.str();
      });

  py::class_<IkComparison>(module, "IkComparison", "Every solver on every set and chain length.")
      .def_readonly("options", &IkComparison::options, "IkComparisonOptions")
      .def_readonly("rows", &IkComparison::rows, "list[IkSolverStats]: by set, chain length, solver")
      .def_readonly("skipped", &IkComparison::skipped, "list[str]: solvers that cannot take a chain")
      .def("to_table", &ikComparisonToTable, "str: a fixed-width table, one row per (set, joints, solver).")
      .def(
          "to_dict",
          [](const IkComparison& c) { return pythonOf(nlohmann::json::parse(ikComparisonToJson(c))); },
          "dict: the document `rigforge bench-ik --json` writes.");

  module.def(
      "run_ik_comparison",
      [](const std::optional<IkComparisonOptions>& given) {
        const IkComparisonOptions options = given.value_or(IkComparisonOptions::quick());
        return withoutGil([&] { return runIkComparison(options); });
      },
      py::arg("options") = py::none(),
      "The IK comparison against orocos KDL: every solver on random reachable, unreachable and tracking "
      "targets "
      "over chains of several lengths. options None runs IkComparisonOptions.quick(). Returns an "
      "IkComparison.");
  module.def(
      "measure_ik_solver",
      [](const std::string& solver, int joints, const std::string& set, int cases, unsigned seed,
         const std::optional<IkMeasureOptions>& given) {
        if (joints < 2 || joints > 1000)
          throwUsage("joints: expected 2 to 1000, found " + std::to_string(joints));
        if (cases < 1 || cases > 1000000)
          throwUsage("cases: expected 1 to 1000000, found " + std::to_string(cases));
        const IkTargetSet targetSet = targetSetOf(set);
        const IkMeasureOptions options = given.value_or(IkMeasureOptions{});
        std::optional<SolverKind> kind;
        std::optional<KdlSolver> kdl;
        if (solver == "kdl-lma") {
          kdl = KdlSolver::kLma;
        } else if (solver == "kdl-nr-jl") {
          kdl = KdlSolver::kNrJl;
        } else {
          kind = parseSolverKind(solver);
          if (!kind) {
            std::string names;
            for (SolverKind k : allSolverKinds()) names += std::string(toString(k)) + ", ";
            throwUsage("solver: expected " + names + "kdl-lma or kdl-nr-jl, found '" + solver + "'");
          }
        }
        Result<IkSolverStats> stats = withoutGil([&] {
          const IkBenchChain chain = makeBenchChain(joints, seed);
          const std::vector<IkBenchCase> benchCases = makeBenchCases(chain, targetSet, cases, seed + 1);
          return kind ? measureSolver(*kind, chain, targetSet, benchCases, options)
                      : measureKdl(*kdl, chain, targetSet, benchCases, options);
        });
        return unwrap(std::move(stats));
      },
      py::arg("solver"), py::kw_only(), py::arg("joints") = 5, py::arg("target_set") = "reachable",
      py::arg("cases") = 200, py::arg("seed") = 2024u, py::arg("options") = py::none(),
      "One solver ('fabrik', 'dls', …, or 'kdl-lma', 'kdl-nr-jl') on one benchmark chain of `joints` ball "
      "joints "
      "and `cases` targets of `target_set` ('reachable', 'unreachable', 'tracking'), chain and targets from "
      "seed. "
      "Returns an IkSolverStats.");
}

}  // namespace

void bindEval(py::module_& module) {
  bindMetricTypes(module);
  bindMetricFunctions(module);
  bindRigEvaluation(module);
  bindIkComparison(module);
}

}  // namespace rigforge::python
