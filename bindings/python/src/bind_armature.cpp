// The armature part of the module: analysis (limbs with labels, joint roles, the body frame, the name
// profile), skeleton matching into a ChainMap that people can read and edit, chain-map files and name
// profiles.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "armature_text.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "names.hpp"
#include "progress.hpp"
#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/chain_map.hpp"
#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/armature/limb.hpp"
#include "rigforge/armature/limb_label.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/core/character.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "transforms.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// ---- names ------------------------------------------------------------------------------------------------

std::vector<std::string> labelNames() {
  std::vector<std::string> names;
  for (int l = 0; l <= static_cast<int>(LimbLabel::kOther); ++l)
    names.emplace_back(toString(static_cast<LimbLabel>(l)));
  return names;
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

LimbLabel labelOf(const std::string& text) {
  return parseName(text, parseLimbLabel, "label", "one of " + listed(labelNames()));
}

std::vector<std::string> canonicalNames() {
  std::vector<std::string> names;
  for (int j = 0; j < kCanonicalJointCount; ++j) names.emplace_back(toString(static_cast<CanonicalJoint>(j)));
  return names;
}

CanonicalJoint canonicalOf(const std::string& text) {
  return parseName(text, parseCanonicalJoint, "joint",
                   "a canonical joint (hips, spine0, upperArm.L, … see "
                   "rigforge.canonical_joints())");
}

py::object canonicalText(const std::optional<CanonicalJoint>& joint) {
  if (!joint) return py::none();
  return py::str(toString(*joint));
}

std::vector<py::object> canonicalTexts(const std::vector<std::optional<CanonicalJoint>>& joints) {
  std::vector<py::object> out;
  out.reserve(joints.size());
  for (const std::optional<CanonicalJoint>& joint : joints) out.push_back(canonicalText(joint));
  return out;
}

std::string fixed(double value, int decimals = 3) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

// The built-in profile `profile` points to (they live as long as the library), or None.
py::object builtinProfile(const NameProfile* profile) {
  const std::span<const NameProfile> builtin = builtinNameProfiles();
  for (const NameProfile& each : builtin) {
    if (&each == profile) return py::cast(&each, py::return_value_policy::reference);
  }
  return py::none();
}

const NameProfile& profileOf(py::handle value, const char* what) {
  if (py::isinstance<NameProfile>(value)) return value.cast<const NameProfile&>();
  if (py::isinstance<py::str>(value)) {
    const std::string name = value.cast<std::string>();
    if (const NameProfile* found = findNameProfile(name)) return *found;
    std::vector<std::string> names;
    for (const NameProfile& each : builtinNameProfiles()) names.push_back(each.name);
    throwUsage(std::string(what) + ": expected one of " + listed(names) + ", found '" + name + "'");
  }
  throwUsage(std::string(what) + ": expected a NameProfile or a built-in profile's name, found " +
             reprOf(value));
}

// ---- analysis ---------------------------------------------------------------------------------------------

// The Python ArmatureOptions: ArmatureOptions with its chain-extraction choices flattened.
void bindOptions(py::module_& module) {
  py::class_<ArmatureOptions>(module, "ArmatureOptions",
                              "Choices of the armature analysis (chain extraction, name profiles). Copyable.")
      .def(py::init([](bool useNames, float profileThreshold, bool keepStubs, bool keepHelpers,
                       bool endSitesInChains, bool trimRootHelpers) {
             if (!std::isfinite(profileThreshold) || profileThreshold < 0.0f || profileThreshold > 1.0f)
               throwUsage("profile_threshold: expected a fraction in [0, 1], found " +
                          fixed(profileThreshold));
             ArmatureOptions options;
             options.useNames = useNames;
             options.profileThreshold = profileThreshold;
             options.chains.keepStubs = keepStubs;
             options.chains.keepHelpers = keepHelpers;
             options.chains.endSitesInChains = endSitesInChains;
             options.chains.trimRootHelpers = trimRootHelpers;
             return options;
           }),
           py::kw_only(), py::arg("use_names") = true, py::arg("profile_threshold") = 0.6f,
           py::arg("keep_stubs") = false, py::arg("keep_helpers") = false,
           py::arg("end_sites_in_chains") = false, py::arg("trim_root_helpers") = true,
           "The defaults suit retargeting humanoids.")
      .def_readwrite(
          "use_names", &ArmatureOptions::useNames,
          "bool: False labels and matches from geometry only (the CLI's --geometry-only); the best "
          "profile's name and fraction are still reported")
      .def_property(
          "profile_threshold", [](const ArmatureOptions& o) { return o.profileThreshold; },
          [](ArmatureOptions& o, float value) {
            if (!std::isfinite(value) || value < 0.0f || value > 1.0f)
              throwUsage("profile_threshold: expected a fraction in [0, 1], found " + fixed(value));
            o.profileThreshold = value;
          },
          "float in [0, 1]: fraction of names a profile must know to count as matched")
      .def_property(
          "keep_stubs", [](const ArmatureOptions& o) { return o.chains.keepStubs; },
          [](ArmatureOptions& o, bool v) { o.chains.keepStubs = v; },
          "bool: facial bones and other leaf stubs become limbs of their own")
      .def_property(
          "keep_helpers", [](const ArmatureOptions& o) { return o.chains.keepHelpers; },
          [](ArmatureOptions& o, bool v) { o.chains.keepHelpers = v; },
          "bool: helper and control bones are not set aside (they split limbs)")
      .def_property(
          "end_sites_in_chains", [](const ArmatureOptions& o) { return o.chains.endSitesInChains; },
          [](ArmatureOptions& o, bool v) { o.chains.endSitesInChains = v; },
          "bool: an end site that is a limb's only continuation becomes its effector")
      .def_property(
          "trim_root_helpers", [](const ArmatureOptions& o) { return o.chains.trimRootHelpers; },
          [](ArmatureOptions& o, bool v) { o.chains.trimRootHelpers = v; },
          "bool: skip helper joints above the first real joint of a root chain")
      .def(
          "copy", [](const ArmatureOptions& o) { return o; }, "A copy.")
      .def("__copy__", [](const ArmatureOptions& o) { return o; })
      .def(
          "__deepcopy__", [](const ArmatureOptions& o, py::dict) { return o; }, py::arg("memo"));
}

void bindAnalysis(py::module_& module) {
  py::class_<Limb>(
      module, "Limb",
      "A kinematic chain of one skeleton (the unit matching pairs and retargeting drives): joints from "
      "the chain root to its end effector, each the parent of the next. Limbs form a tree through "
      "parent_limb.")
      .def_readonly("name", &Limb::name, "str: the first joint's name")
      .def_property_readonly(
          "label", [](const Limb& l) { return toString(l.label); },
          "str: 'spine', 'neck', 'arm.L', 'leg.R', 'thumb.L', …, 'tail' or 'other'")
      .def_property_readonly(
          "side", [](const Limb& l) { return toString(sideOf(l.label)); },
          "str: the side of the body the label says")
      .def_readonly("joints", &Limb::joints, "list[int]: skeleton joint indices, root → effector")
      .def_readonly("parent_limb", &Limb::parentLimb,
                    "int: index of the limb holding the root's parent, -1 for a root")
      .def_readonly("tip", &Limb::tip, "int: end-site joint just past the effector, -1 when none")
      .def_property_readonly(
          "root", [](const Limb& l) { return l.joints.empty() ? -1 : l.root(); }, "int: joint index")
      .def_property_readonly(
          "effector", [](const Limb& l) { return l.joints.empty() ? -1 : l.effector(); }, "int: joint index")
      .def("__len__", [](const Limb& l) { return l.joints.size(); })
      .def("__repr__", [](const Limb& l) {
        return "<rigforge.Limb '" + l.name + "' " + toString(l.label) + ": " +
               std::to_string(l.joints.size()) + " joints>";
      });

  py::class_<BodyFrame>(
      module, "BodyFrame",
      "A skeleton's own axes found from its rest geometry (model space): up (the spine), facing "
      "(where the toes point) and left, the pelvis origin and the height. to_body maps model space "
      "to the normalized body space matching compares in (pelvis at 0, left/up/facing → +X/+Y/+Z, "
      "lengths / height).")
      .def_readonly("up", &BodyFrame::up, "(3,) float32 unit vector")
      .def_readonly("facing", &BodyFrame::facing, "(3,) float32 unit vector")
      .def_readonly("left", &BodyFrame::left, "(3,) float32 unit vector, up × facing")
      .def_readonly("origin", &BodyFrame::origin, "(3,) float32, metres: the pelvis")
      .def_readonly("height", &BodyFrame::height, "float, metres: extent of the rest joints along up")
      .def_property_readonly(
          "legs", [](const BodyFrame& f) { return std::pair<int, int>(f.legs[0], f.legs[1]); },
          "(left, right) limb indices of the leg pair, -1 when none")
      .def_property_readonly(
          "arms", [](const BodyFrame& f) { return std::pair<int, int>(f.arms[0], f.arms[1]); },
          "(left, right) limb indices of the arm pair, -1 when none")
      .def_readonly("up_detected", &BodyFrame::upDetected,
                    "bool: up came from the geometry (False: +Y assumed)")
      .def_readonly("facing_detected", &BodyFrame::facingDetected,
                    "bool: facing came from the feet (False: from names, or +Z assumed)")
      .def("to_body", &BodyFrame::toBody, py::arg("point"), "A model-space point (3,) in body space (3,).")
      .def("direction_to_body", &BodyFrame::directionToBody, py::arg("direction"),
           "A model-space direction (3,) in body space (rotation only).")
      .def_property_readonly(
          "to_canonical", [](const BodyFrame& f) { return xyzwOf(f.toCanonical()); },
          "(4,) float32 x, y, z, w: the rotation taking (left, up, facing) to (+X, +Y, +Z)");

  py::class_<ProfileMatch>(module, "ProfileMatch", "How well a skeleton's joint names follow a name profile.")
      .def_property_readonly(
          "profile", [](const ProfileMatch& m) { return builtinProfile(m.profile); },
          "NameProfile: the matched profile, None when none reached the threshold (or names "
          "were not used)")
      .def_readonly("best_name", &ProfileMatch::bestName,
                    "str: the best-scoring profile even below the threshold")
      .def_readonly("fraction", &ProfileMatch::fraction, "float in [0, 1]: matched / considered")
      .def_readonly("matched", &ProfileMatch::matched,
                    "int: considered joints whose name the best profile knows")
      .def_readonly("considered", &ProfileMatch::considered, "int: joints taken into account")
      .def_property_readonly(
          "canonical", [](const ProfileMatch& m) { return canonicalTexts(m.canonical); },
          "list[str | None]: per joint, the canonical joint ('upperArm.L', …) its name stands "
          "for in the best profile")
      .def("__repr__", [](const ProfileMatch& m) {
        return "<rigforge.ProfileMatch " + (m.profile ? m.profile->name : std::string("none")) + " (best " +
               m.bestName + ", " + fixed(m.fraction, 2) + ")>";
      });

  py::class_<ArmatureAnalysis>(module, "ArmatureAnalysis",
                               "Everything the armature layer knows about one skeleton: its labelled limbs, "
                               "the role of every joint, its "
                               "body frame and the name profile it follows (what match() compares and "
                               "retargeting consumes). Read-only; "
                               "the lists and arrays returned are copies. Copyable.")
      .def_readonly("skeleton", &ArmatureAnalysis::skeleton, "int: index into Character.skeletons")
      .def_readonly("skeleton_name", &ArmatureAnalysis::skeletonName, "str")
      .def_readonly("joint_names", &ArmatureAnalysis::jointNames, "list[str]")
      .def_property_readonly(
          "parents", [](const ArmatureAnalysis& a) { return intsOf(a.parents); }, "(J,) int32")
      .def_property_readonly(
          "rest_positions", [](const ArmatureAnalysis& a) { return copyOfVectors(a.restPositions); },
          "(J, 3) float32, metres, model space, rest pose")
      .def_property_readonly(
          "limbs", [](const ArmatureAnalysis& a) { return a.limbs.limbs; },
          "list[Limb], ordered by their first joint")
      .def_property_readonly(
          "labels",
          [](const ArmatureAnalysis& a) {
            std::vector<std::string> labels;
            for (const Limb& limb : a.limbs.limbs) labels.emplace_back(toString(limb.label));
            return labels;
          },
          "list[str]: each limb's label, in limb order")
      .def_property_readonly(
          "joint_roles",
          [](const ArmatureAnalysis& a) {
            std::vector<std::string> roles;
            for (JointRole role : a.limbs.roles) roles.emplace_back(toString(role));
            return roles;
          },
          "list[str]: per joint, what chain extraction decided (chain, helper, end site, stub, root helper)")
      .def_property_readonly(
          "limb_of_joint", [](const ArmatureAnalysis& a) { return intsOf(a.limbs.limbOfJoint); },
          "(J,) int32: per joint, its limb index, -1 when not a chain member")
      .def_readonly("frame", &ArmatureAnalysis::frame, "BodyFrame")
      .def_readonly("profile", &ArmatureAnalysis::profile, "ProfileMatch")
      .def(
          "find_limb",
          [](const ArmatureAnalysis& a, const std::string& label) { return a.limbs.find(labelOf(label)); },
          py::arg("label"), "Index of the first limb labelled label ('arm.L', …), or -1.")
      .def(
          "limb",
          [](const ArmatureAnalysis& a, const std::string& label) -> py::object {
            const int index = a.limbs.find(labelOf(label));
            if (index < 0) return py::none();
            return py::cast(a.limbs.limbs[static_cast<size_t>(index)]);
          },
          py::arg("label"), "The first limb labelled label, or None.")
      .def(
          "canonical_joint_names",
          [](const ArmatureAnalysis& a) { return canonicalTexts(canonicalJointNames(a)); },
          "Per joint, the canonical joint its name stands for (from the matched profile, else any built-in "
          "one), "
          "None for names no profile knows.")
      .def(
          "copy", [](const ArmatureAnalysis& a) { return a; }, "A copy.")
      .def("__copy__", [](const ArmatureAnalysis& a) { return a; })
      .def(
          "__deepcopy__", [](const ArmatureAnalysis& a, py::dict) { return a; }, py::arg("memo"))
      .def("__repr__", [](const ArmatureAnalysis& a) {
        return "<rigforge.ArmatureAnalysis '" + a.skeletonName + "': " + std::to_string(a.jointNames.size()) +
               " joints, " + std::to_string(a.limbs.limbs.size()) + " limbs, names " +
               (a.profile.profile ? a.profile.profile->name : std::string("unknown")) + ">";
      });
}

ArmatureOptions optionsWith(const std::optional<ArmatureOptions>& options,
                            const std::optional<bool>& useNames) {
  ArmatureOptions chosen = options.value_or(ArmatureOptions{});
  if (useNames) chosen.useNames = *useNames;
  return chosen;
}

// The analysis of a Character (its skeleton `skeleton`, or its main one) or a Skeleton, or `value` itself
// when it is an ArmatureAnalysis already.
ArmatureAnalysis analysisOf(py::handle value, const std::optional<int>& skeleton,
                            const ArmatureOptions& options, const char* what) {
  if (py::isinstance<ArmatureAnalysis>(value)) return value.cast<ArmatureAnalysis>();
  if (py::isinstance<Character>(value)) {
    const Character& character = value.cast<const Character&>();
    const int index = skeleton.value_or(mainSkeletonIndex(character));
    if (index < 0)
      throw ErrorException{makeError(ErrorCode::kUnsupported,
                                     std::string(what) + ": expected a character with a "
                                                         "skeleton, found none",
                                     character.source.file)};
    return unwrap(withoutGil([&] { return analyzeArmature(character, index, options); }));
  }
  if (py::isinstance<Skeleton>(value)) {
    if (skeleton && *skeleton != 0)
      throwUsage(std::string(what) + ": a Skeleton is analysed alone (skeleton must be None or 0), found " +
                 std::to_string(*skeleton));
    const Skeleton& bare = value.cast<const Skeleton&>();
    return unwrap(withoutGil([&] { return analyzeSkeleton(bare, JointUsage{}, options); }));
  }
  throwUsage(std::string(what) + ": expected a Character, Skeleton or ArmatureAnalysis, found " +
             reprOf(value));
}

// ---- matching ---------------------------------------------------------------------------------------------

void checkWeight(float value, const char* what) {
  if (!std::isfinite(value) || value < 0.0f)
    throwUsage(std::string(what) + ": expected a weight >= 0, found " + fixed(value));
}

void checkThreshold(float value) {
  if (!std::isfinite(value) || value < 0.0f || value > 1.0f)
    throwUsage("threshold: expected a score in [0, 1], found " + fixed(value));
}

template <typename Struct>
void weightProperty(py::class_<Struct>& cls, const char* name, float Struct::*member, const char* doc) {
  cls.def_property(
      name, [member](const Struct& s) { return s.*member; },
      [member, name](Struct& s, float value) {
        checkWeight(value, name);
        s.*member = value;
      },
      doc);
}

void bindMatching(py::module_& module) {
  py::class_<MatchTerms> terms(
      module, "MatchTerms",
      "The per-term scores of one source/target chain pair, each in [0, 1] (1 = perfect "
      "agreement), compared in unit-height body space. name is -1 when either skeleton has "
      "no matched name profile (the term is then left out of the score).");
  terms.def(py::init<>(), "All terms 0 and name -1 (no name evidence).")
      .def_readwrite("effector", &MatchTerms::effector, "float: Eq. 3.2 α term, end-effector distance")
      .def_readwrite("root", &MatchTerms::root, "float: Eq. 3.2 β term, chain-root distance")
      .def_readwrite("direction", &MatchTerms::direction, "float: Eq. 3.2 γ term, chain direction")
      .def_readwrite("length", &MatchTerms::length, "float: shorter / longer chain length")
      .def_readwrite("connectivity", &MatchTerms::connectivity, "float: the parent chains agree")
      .def_readwrite("symmetry", &MatchTerms::symmetry, "float: same side (1), one centred (½), opposite (0)")
      .def_readwrite("label", &MatchTerms::label, "float: label agreement")
      .def_readwrite("name", &MatchTerms::name, "float: canonical-name overlap, -1 when not available")
      .def("__eq__",
           [](const MatchTerms& a, const MatchTerms& b) {
             return a.effector == b.effector && a.root == b.root && a.direction == b.direction &&
                    a.length == b.length && a.connectivity == b.connectivity && a.symmetry == b.symmetry &&
                    a.label == b.label && a.name == b.name;
           })
      .def(
          "copy", [](const MatchTerms& t) { return t; }, "A copy.")
      .def("__copy__", [](const MatchTerms& t) { return t; })
      .def(
          "__deepcopy__", [](const MatchTerms& t, py::dict) { return t; }, py::arg("memo"))
      .def("__repr__", [](const MatchTerms& t) {
        return "MatchTerms(effector=" + fixed(t.effector) + ", root=" + fixed(t.root) +
               ", direction=" + fixed(t.direction) + ", length=" + fixed(t.length) +
               ", connectivity=" + fixed(t.connectivity) + ", symmetry=" + fixed(t.symmetry) +
               ", label=" + fixed(t.label) + ", name=" + fixed(t.name) + ")";
      });
  terms.attr("__hash__") = py::none();

  py::class_<MatchWeights> weights(
      module, "MatchWeights",
      "Weights of the match terms (see MatchTerms); the thesis's Equation 3.2 alone is "
      "effector = α, root = β, direction = γ and every other weight 0.");
  weights.def(
      py::init([](float effector, float root, float direction, float length, float connectivity,
                  float symmetry, float label, float name) {
        MatchWeights w{effector, root, direction, length, connectivity, symmetry, label, name};
        for (const auto& [what, value] :
             {std::pair{"effector", effector}, std::pair{"root", root}, std::pair{"direction", direction},
              std::pair{"length", length}, std::pair{"connectivity", connectivity},
              std::pair{"symmetry", symmetry}, std::pair{"label", label}, std::pair{"name", name}})
          checkWeight(value, what);
        return w;
      }),
      py::kw_only(), py::arg("effector") = 1.0f, py::arg("root") = 1.0f, py::arg("direction") = 2.0f,
      py::arg("length") = 0.5f, py::arg("connectivity") = 1.0f, py::arg("symmetry") = 2.0f,
      py::arg("label") = 3.0f, py::arg("name") = 1.0f,
      "The defaults the CLI uses, or the weights given (each >= 0).");
  weightProperty(weights, "effector", &MatchWeights::effector, "float >= 0: α (the CLI's --alpha)");
  weightProperty(weights, "root", &MatchWeights::root, "float >= 0: β (--beta)");
  weightProperty(weights, "direction", &MatchWeights::direction, "float >= 0: γ (--gamma)");
  weightProperty(weights, "length", &MatchWeights::length, "float >= 0");
  weightProperty(weights, "connectivity", &MatchWeights::connectivity, "float >= 0");
  weightProperty(weights, "symmetry", &MatchWeights::symmetry, "float >= 0");
  weightProperty(weights, "label", &MatchWeights::label, "float >= 0");
  weightProperty(weights, "name", &MatchWeights::name, "float >= 0");
  weights
      .def(
          "copy", [](const MatchWeights& w) { return w; }, "A copy.")
      .def("__copy__", [](const MatchWeights& w) { return w; })
      .def(
          "__deepcopy__", [](const MatchWeights& w, py::dict) { return w; }, py::arg("memo"));

  py::class_<MatchOptions>(module, "MatchOptions", "Options of skeleton matching. Copyable.")
      .def(py::init([](const std::optional<MatchWeights>& w, float distanceScale, float threshold) {
             MatchOptions options;
             if (w) options.weights = *w;
             if (!std::isfinite(distanceScale) || distanceScale <= 0.0f)
               throwUsage("distance_scale: expected a length > 0 in body heights, found " +
                          fixed(distanceScale));
             checkThreshold(threshold);
             options.distanceScale = distanceScale;
             options.threshold = threshold;
             return options;
           }),
           py::kw_only(), py::arg("weights") = py::none(), py::arg("distance_scale") = 0.25f,
           py::arg("threshold") = 0.55f, "The CLI's defaults, or the values given (checked).")
      .def_readwrite("weights", &MatchOptions::weights, "MatchWeights (refers into the options)")
      .def_property(
          "distance_scale", [](const MatchOptions& o) { return o.distanceScale; },
          [](MatchOptions& o, float value) {
            if (!std::isfinite(value) || value <= 0.0f)
              throwUsage("distance_scale: expected a length > 0 in body heights, found " + fixed(value));
            o.distanceScale = value;
          },
          "float > 0, body heights: distance at which the root and effector terms fall to ½")
      .def_property(
          "threshold", [](const MatchOptions& o) { return o.threshold; },
          [](MatchOptions& o, float value) {
            checkThreshold(value);
            o.threshold = value;
          },
          "float in [0, 1]: pairs scoring below this stay unmatched (the CLI's --threshold)")
      .def(
          "copy", [](const MatchOptions& o) { return o; }, "A copy.")
      .def("__copy__", [](const MatchOptions& o) { return o; })
      .def(
          "__deepcopy__", [](const MatchOptions& o, py::dict) { return o; }, py::arg("memo"));
}

// ---- chain maps -------------------------------------------------------------------------------------------

bool samePair(const ChainPair& a, const ChainPair& b) {
  const MatchTerms& s = a.terms;
  const MatchTerms& t = b.terms;
  return a.label == b.label && a.sourceRoot == b.sourceRoot && a.sourceEffector == b.sourceEffector &&
         a.targetRoot == b.targetRoot && a.targetEffector == b.targetEffector &&
         a.sourceJoints == b.sourceJoints && a.targetJoints == b.targetJoints &&
         a.sourceLimb == b.sourceLimb && a.targetLimb == b.targetLimb && a.score == b.score &&
         s.effector == t.effector && s.root == t.root && s.direction == t.direction && s.length == t.length &&
         s.connectivity == t.connectivity && s.symmetry == t.symmetry && s.label == t.label &&
         s.name == t.name;
}

bool sameEnds(const std::vector<ChainEnds>& a, const std::vector<ChainEnds>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const ChainEnds& x, const ChainEnds& y) {
    return x.root == y.root && x.effector == y.effector;
  });
}

bool sameMap(const ChainMap& a, const ChainMap& b) {
  return a.source == b.source && a.target == b.target && sameEnds(a.unmatchedSource, b.unmatchedSource) &&
         sameEnds(a.unmatchedTarget, b.unmatchedTarget) &&
         std::equal(a.pairs.begin(), a.pairs.end(), b.pairs.begin(), b.pairs.end(), samePair);
}

std::string chainText(const std::string& root, const std::string& effector) {
  return root == effector ? root : root + ".." + effector;
}

// Chain ends given as ChainEnds or (root, effector).
std::vector<ChainEnds> endsListOf(py::handle values, const char* what) {
  if (py::isinstance<py::str>(values) || !py::isinstance<py::iterable>(values))
    throwUsage(std::string(what) + ": expected a list of ChainEnds or (root, effector), found " +
               reprOf(values));
  std::vector<ChainEnds> out;
  for (py::handle value : values) {
    if (py::isinstance<ChainEnds>(value)) {
      out.push_back(value.cast<ChainEnds>());
      continue;
    }
    try {
      const auto [root, effector] = value.cast<std::pair<std::string, std::string>>();
      out.push_back({root, effector});
    } catch (const py::cast_error&) {
      throwUsage(std::string(what) + ": expected ChainEnds or (root, effector) joint names, found " +
                 reprOf(value));
    }
  }
  return out;
}

// The index of the pair `key` names: an int (negative from the end) or a label (its first pair).
size_t pairIndex(const ChainMap& m, py::handle key) {
  if (py::isinstance<py::str>(key)) {
    const LimbLabel label = labelOf(key.cast<std::string>());
    for (size_t i = 0; i < m.pairs.size(); ++i) {
      if (m.pairs[i].label == label) return i;
    }
    throw py::key_error("no pair labelled '" + key.cast<std::string>() + "'");
  }
  long long index = 0;
  try {
    index = key.cast<long long>();
  } catch (const py::cast_error&) {
    throwUsage("key: expected a pair index or a label, found " + reprOf(key));
  }
  const long long count = static_cast<long long>(m.pairs.size());
  if (index < 0) index += count;
  if (index < 0 || index >= count) throw py::index_error("pair index out of range");
  return static_cast<size_t>(index);
}

void bindChainMaps(py::module_& module) {
  py::class_<ChainEnds>(module, "ChainEnds",
                        "A chain named by its two ends (joint names), as in unmatched lists.")
      .def(py::init([](std::string root, std::string effector) {
             return ChainEnds{std::move(root), std::move(effector)};
           }),
           py::arg("root"), py::arg("effector"), "Joint names of the chain's two ends.")
      .def_readwrite("root", &ChainEnds::root, "str: joint name of the chain root")
      .def_readwrite("effector", &ChainEnds::effector, "str: joint name of the end effector")
      .def("__eq__", [](const ChainEnds& a,
                        const ChainEnds& b) { return a.root == b.root && a.effector == b.effector; })
      .def(
          "__iter__", [](const ChainEnds& e) { return py::iter(py::make_tuple(e.root, e.effector)); },
          "root, effector = ends")
      .def("__repr__", [](const ChainEnds& e) { return "ChainEnds('" + e.root + "', '" + e.effector + "')"; })
      .attr("__hash__") = py::none();

  py::class_<ChainPair> pair(module, "ChainPair",
                             "One matched chain pair: which source chain (root and effector joint names) "
                             "drives which target chain, with "
                             "its label, score and score terms. Edit the names to change a pairing; the "
                             "joint lists and limb indices are "
                             "filled by match() and resolve_chain_map() (retarget resolves the map again), "
                             "and changing a name clears "
                             "that side's. Copyable.");
  pair.def(py::init([](const std::string& label, std::string sourceRoot, std::string sourceEffector,
                       std::string targetRoot, std::string targetEffector, float score) {
             ChainPair p;
             p.label = labelOf(label);
             p.sourceRoot = std::move(sourceRoot);
             p.sourceEffector = std::move(sourceEffector);
             p.targetRoot = std::move(targetRoot);
             p.targetEffector = std::move(targetEffector);
             p.score = score;
             return p;
           }),
           py::arg("label"), py::arg("source_root"), py::arg("source_effector"), py::arg("target_root"),
           py::arg("target_effector"), py::kw_only(), py::arg("score") = 0.0f,
           "label: one of rigforge.limb_labels(); the rest are joint names of the two skeletons.")
      .def_property(
          "label", [](const ChainPair& p) { return toString(p.label); },
          [](ChainPair& p, const std::string& label) { p.label = labelOf(label); },
          "str: 'spine', 'neck', 'arm.L', 'leg.R', 'thumb.L', …, 'tail' or 'other'")
      .def_property(
          "source_root", [](const ChainPair& p) { return p.sourceRoot; },
          [](ChainPair& p, std::string name) {
            p.sourceRoot = std::move(name);
            p.sourceJoints.clear();
            p.sourceLimb = -1;
          },
          "str: source joint name of the chain root")
      .def_property(
          "source_effector", [](const ChainPair& p) { return p.sourceEffector; },
          [](ChainPair& p, std::string name) {
            p.sourceEffector = std::move(name);
            p.sourceJoints.clear();
            p.sourceLimb = -1;
          },
          "str: source joint name of the end effector")
      .def_property(
          "target_root", [](const ChainPair& p) { return p.targetRoot; },
          [](ChainPair& p, std::string name) {
            p.targetRoot = std::move(name);
            p.targetJoints.clear();
            p.targetLimb = -1;
          },
          "str: target joint name of the chain root")
      .def_property(
          "target_effector", [](const ChainPair& p) { return p.targetEffector; },
          [](ChainPair& p, std::string name) {
            p.targetEffector = std::move(name);
            p.targetJoints.clear();
            p.targetLimb = -1;
          },
          "str: target joint name of the end effector")
      .def_property_readonly(
          "source",
          [](const ChainPair& p) {
            return ChainEnds{p.sourceRoot, p.sourceEffector};
          },
          "ChainEnds of the source chain (a copy)")
      .def_property_readonly(
          "target",
          [](const ChainPair& p) {
            return ChainEnds{p.targetRoot, p.targetEffector};
          },
          "ChainEnds of the target chain (a copy)")
      .def_readonly("source_joints", &ChainPair::sourceJoints,
                    "list[int]: source skeleton indices, root → effector (empty until resolved)")
      .def_readonly("target_joints", &ChainPair::targetJoints,
                    "list[int]: target skeleton indices, root → effector (empty until resolved)")
      .def_readonly("source_limb", &ChainPair::sourceLimb,
                    "int: index into the source analysis' limbs, -1 if none")
      .def_readonly("target_limb", &ChainPair::targetLimb,
                    "int: index into the target analysis' limbs, -1 if none")
      .def_property(
          "score", [](const ChainPair& p) { return p.score; },
          [](ChainPair& p, float score) {
            if (!std::isfinite(score) || score < 0.0f || score > 1.0f)
              throwUsage("score: expected a score in [0, 1], found " + fixed(score));
            p.score = score;
          },
          "float in [0, 1]: the weighted total")
      .def_readwrite("terms", &ChainPair::terms, "MatchTerms the score is made of (refers into the pair)")
      .def("__eq__", &samePair)
      .def(
          "copy", [](const ChainPair& p) { return p; }, "A copy.")
      .def("__copy__", [](const ChainPair& p) { return p; })
      .def(
          "__deepcopy__", [](const ChainPair& p, py::dict) { return p; }, py::arg("memo"))
      .def("__repr__", [](const ChainPair& p) {
        return "<rigforge.ChainPair " + std::string(toString(p.label)) + ": " +
               chainText(p.sourceRoot, p.sourceEffector) + " -> " +
               chainText(p.targetRoot, p.targetEffector) + ", score " + fixed(p.score, 2) + ">";
      });
  pair.attr("__hash__") = py::none();

  py::class_<ChainMap> map(
      module, "ChainMap",
      "Which chains of a source skeleton drive which chains of a target skeleton, one to one: the result of "
      "match(), the content of a chain-map file (load_chain_map, save_chain_map) and what retarget(..., "
      "chain_map=...) takes. pairs, unmatched_source and unmatched_target are copies: edit a pair and assign "
      "the "
      "list back, or index the map by position or label (the first pair with it):\n"
      "    pair = chain_map['arm.L']; pair.target_root = 'B_Clavicle_Left'; chain_map['arm.L'] = pair\n"
      "Copyable; == compares every field.");
  map.def(py::init([](std::string source, std::string target, const std::vector<ChainPair>& pairs,
                      const py::object& unmatchedSource, const py::object& unmatchedTarget) {
            ChainMap m;
            m.source = std::move(source);
            m.target = std::move(target);
            m.pairs = pairs;
            if (!unmatchedSource.is_none())
              m.unmatchedSource = endsListOf(unmatchedSource, "unmatched_source");
            if (!unmatchedTarget.is_none())
              m.unmatchedTarget = endsListOf(unmatchedTarget, "unmatched_target");
            return m;
          }),
          py::arg("source") = "", py::arg("target") = "", py::arg("pairs") = std::vector<ChainPair>{},
          py::arg("unmatched_source") = py::none(), py::arg("unmatched_target") = py::none(),
          "source, target: skeleton names (informative); pairs: list[ChainPair]; unmatched_*: lists of "
          "ChainEnds "
          "or (root, effector).")
      .def_readwrite("source", &ChainMap::source, "str: source skeleton name (informative)")
      .def_readwrite("target", &ChainMap::target, "str: target skeleton name (informative)")
      .def_readwrite("pairs", &ChainMap::pairs,
                     "list[ChainPair] in target limb order (a copy; assign a list to change)")
      .def_property(
          "unmatched_source", [](const ChainMap& m) { return m.unmatchedSource; },
          [](ChainMap& m, const py::object& values) {
            m.unmatchedSource = endsListOf(values, "unmatched_source");
          },
          "list[ChainEnds]: source limbs left without a partner (a copy)")
      .def_property(
          "unmatched_target", [](const ChainMap& m) { return m.unmatchedTarget; },
          [](ChainMap& m, const py::object& values) {
            m.unmatchedTarget = endsListOf(values, "unmatched_target");
          },
          "list[ChainEnds]: target limbs left without a partner, which keep their rest pose (a copy)")
      .def_property_readonly(
          "labels",
          [](const ChainMap& m) {
            std::vector<std::string> labels;
            for (const ChainPair& p : m.pairs) labels.emplace_back(toString(p.label));
            return labels;
          },
          "list[str]: each pair's label, in pair order")
      .def(
          "find",
          [](const ChainMap& m, const std::string& label) -> py::object {
            const ChainPair* found = m.find(labelOf(label));
            if (found == nullptr) return py::none();
            return py::cast(*found);
          },
          py::arg("label"), "A copy of the pair labelled label ('arm.L', …), or None.")
      .def(
          "__getitem__", [](const ChainMap& m, const py::object& key) { return m.pairs[pairIndex(m, key)]; },
          py::arg("key"),
          "A copy of pair key: an index (negative from the end) or a label (the first pair with it).")
      .def(
          "__setitem__",
          [](ChainMap& m, const py::object& key, const ChainPair& p) { m.pairs[pairIndex(m, key)] = p; },
          py::arg("key"), py::arg("pair"), "Replaces pair key (an index or a label) by pair (a copy).")
      .def(
          "__delitem__",
          [](ChainMap& m, const py::object& key) {
            m.pairs.erase(m.pairs.begin() + static_cast<std::ptrdiff_t>(pairIndex(m, key)));
          },
          py::arg("key"),
          "Removes pair key (an index or a label); its target chain then keeps its rest pose.")
      .def(
          "append", [](ChainMap& m, const ChainPair& p) { m.pairs.push_back(p); }, py::arg("pair"),
          "Adds a pair (a copy) at the end.")
      .def("__len__", [](const ChainMap& m) { return m.pairs.size(); })
      .def(
          "__iter__", [](const ChainMap& m) { return py::iter(py::cast(m.pairs)); },
          "Iterates over copies of the pairs.")
      .def("__eq__", &sameMap)
      .def(
          "copy", [](const ChainMap& m) { return m; }, "A copy.")
      .def("__copy__", [](const ChainMap& m) { return m; })
      .def(
          "__deepcopy__", [](const ChainMap& m, py::dict) { return m; }, py::arg("memo"))
      .def(py::pickle([](const ChainMap& m) { return unwrap(chainMapToText(m)); },
                      [](const std::string& text) { return unwrap(parseChainMap(text, "<pickle>")).map; }))
      .def("__repr__", [](const ChainMap& m) {
        return "<rigforge.ChainMap '" + m.source + "' -> '" + m.target +
               "': " + std::to_string(m.pairs.size()) + " pairs, " +
               std::to_string(m.unmatchedSource.size()) + " source and " +
               std::to_string(m.unmatchedTarget.size()) + " target chains unmatched>";
      });
  map.attr("__hash__") = py::none();

  module.def(
      "chain_map_to_text", [](const ChainMap& m) { return unwrap(chainMapToText(m)); }, py::arg("chain_map"),
      "The 'chain-map' JSON document text, as `rigforge match --json` prints it.");
  module.def(
      "save_chain_map",
      [](const ChainMap& m, const std::string& path) {
        check(withoutGil([&] { return saveChainMap(m, path); }));
      },
      py::arg("chain_map"), py::arg("path"), "Writes the document atomically (as `rigforge match -o PATH`).");
  module.def(
      "parse_chain_map",
      [](const std::string& text, const std::string& name) {
        ChainMapFile file = unwrapText(parseChainMap(text, name));
        warnEachText(file.warnings);
        return file.map;
      },
      py::arg("text"), py::arg("name") = "<string>",
      "A ChainMap from a 'chain-map' document's text (name stands for the file in errors). Joint lists stay "
      "empty until resolve_chain_map. Unknown keys are issued as rigforge.Warning; bad values raise "
      "rigforge.Error with .location the JSON path.");
  module.def(
      "load_chain_map",
      [](const std::string& path) {
        ChainMapFile file = unwrapText(withoutGil([&] { return loadChainMap(path); }));
        warnEachText(file.warnings);
        return file.map;
      },
      py::arg("path"),
      "Reads a chain-map file (written by save_chain_map or `rigforge match -o`, maybe edited). Joint lists "
      "stay "
      "empty until resolve_chain_map (retarget resolves it too). Unknown keys are issued as "
      "rigforge.Warning; "
      "errors carry .file and the JSON path in .location ('/chains/2/target/root').");
  module.def(
      "resolve_chain_map",
      [](const ChainMap& m, const py::object& source, const py::object& target, const std::string& name) {
        const ArmatureOptions options;
        const ArmatureAnalysis sourceAnalysis = analysisOf(source, std::nullopt, options, "source");
        const ArmatureAnalysis targetAnalysis = analysisOf(target, std::nullopt, options, "target");
        ChainMap resolved = m;
        checkText(resolveChainMap(resolved, sourceAnalysis, targetAnalysis, name));
        return resolved;
      },
      py::arg("chain_map"), py::arg("source"), py::arg("target"), py::arg("name") = "",
      "A copy of chain_map checked against the two skeletons (ArmatureAnalysis, or a Character or Skeleton "
      "analysed with the default options) with every pair's joint lists and limb indices filled. Raises "
      "InvalidDataError naming name (as .file) and the pair's JSON path (.location) for a joint that does "
      "not "
      "exist, an effector not below its root, or a joint in two chains.");
}

// ---- name profiles ----------------------------------------------------------------------------------------

void bindProfiles(py::module_& module) {
  py::class_<NameProfile>(
      module, "NameProfile",
      "One humanoid naming convention (mixamo, cmu, biovision, vrm, unity, godot, smpl, unreal): "
      "which joint names mean which canonical joint ('hips', 'upperArm.L', …). Names compare "
      "case-insensitively, ignoring separators, a namespace and the prefixes. Read-only.")
      .def_readonly("name", &NameProfile::name, "str: short id, e.g. 'mixamo'")
      .def_readonly("description", &NameProfile::description, "str")
      .def_readonly("prefixes", &NameProfile::prefixes,
                    "list[str]: optional name prefixes, e.g. 'mixamorig:'")
      .def_property_readonly(
          "joint_names",
          [](const NameProfile& p) {
            py::dict out;
            for (size_t j = 0; j < p.jointNames.size() && j < static_cast<size_t>(kCanonicalJointCount);
                 ++j) {
              if (!p.jointNames[j].empty()) out[toString(static_cast<CanonicalJoint>(j))] = p.jointNames[j];
            }
            return out;
          },
          "dict[str, list[str]]: per canonical joint the convention has, its accepted names (first = "
          "preferred)")
      .def(
          "find",
          [](const NameProfile& p, const std::string& jointName) { return canonicalText(p.find(jointName)); },
          py::arg("joint_name"), "The canonical joint a skeleton joint name stands for, or None.")
      .def(
          "joint_name",
          [](const NameProfile& p, const std::string& joint, bool withPrefix) -> py::object {
            const std::string name = p.jointName(canonicalOf(joint), withPrefix);
            if (name.empty()) return py::none();
            return py::str(name);
          },
          py::arg("joint"), py::kw_only(), py::arg("with_prefix") = false,
          "The preferred name of canonical joint ('upperArm.L') in this convention (with its first prefix "
          "when "
          "with_prefix), or None when the convention lacks it.")
      .def("__repr__", [](const NameProfile& p) { return "<rigforge.NameProfile '" + p.name + "'>"; });

  module.def(
      "name_profiles",
      [] {
        py::list out;
        for (const NameProfile& p : builtinNameProfiles())
          out.append(py::cast(&p, py::return_value_policy::reference));
        return out;
      },
      "The built-in name profiles, in a fixed order (mixamo, cmu, biovision, vrm, unity, godot, smpl, "
      "unreal).");
  module.def(
      "find_name_profile",
      [](const std::string& name) -> py::object {
        const NameProfile* p = findNameProfile(name);
        if (p == nullptr) return py::none();
        return py::cast(p, py::return_value_policy::reference);
      },
      py::arg("name"), "The built-in profile called name, or None.");
  module.def(
      "parse_name_profile",
      [](const std::string& text, const std::string& name) {
        NameProfileFile file = unwrapText(parseNameProfile(text, name));
        warnEachText(file.warnings);
        return file.profile;
      },
      py::arg("text"), py::arg("name") = "<string>",
      "A NameProfile from a 'name-profile' JSON document (name stands for the file in errors).");
  module.def(
      "detect_name_profile",
      [](const Skeleton& skeleton, float threshold) {
        if (!std::isfinite(threshold) || threshold < 0.0f || threshold > 1.0f)
          throwUsage("threshold: expected a fraction in [0, 1], found " + fixed(threshold));
        return detectNameProfile(skeleton, {}, threshold);
      },
      py::arg("skeleton"), py::arg("threshold") = 0.6f,
      "Scores every built-in profile on the skeleton's joint names and returns the best as a ProfileMatch "
      "(its "
      ".profile is None below threshold).");
  module.def(
      "profile_renaming",
      [](const py::object& from, const py::object& to) {
        return profileRenaming(profileOf(from, "from"), profileOf(to, "to"));
      },
      py::arg("from_profile"), py::arg("to_profile"),
      "The renaming from one convention to another (NameProfile or built-in name): every name from_profile "
      "accepts → to_profile's preferred name of the same canonical joint, as a dict.");
  module.def(
      "guess_canonical_joint",
      [](const std::string& name) { return canonicalText(guessCanonicalJoint(name)); }, py::arg("joint_name"),
      "The canonical joint any built-in profile assigns to joint_name, or None.");
  module.def("canonical_joints", &canonicalNames,
             "Every canonical joint's name ('root', 'hips', 'spine0', …, 'pinky3.R'), in a stable order.");
  module.def("limb_labels", &labelNames,
             "Every limb label ('spine', 'neck', 'arm.L', 'arm.R', 'leg.L', …, 'tail', 'other'), in a stable "
             "order.");
}

}  // namespace

void bindArmature(py::module_& module) {
  bindOptions(module);
  bindAnalysis(module);
  bindMatching(module);
  bindChainMaps(module);
  bindProfiles(module);

  module.def(
      "main_skeleton_index", &mainSkeletonIndex, py::arg("character"),
      "The skeleton a character's motion or skin lives on (most clips and skins refer to it), -1 without "
      "skeletons.");
  module.def(
      "analyze",
      [](const py::object& source, const std::optional<int>& skeleton,
         const std::optional<ArmatureOptions>& options, const std::optional<bool>& useNames) {
        if (py::isinstance<ArmatureAnalysis>(source))
          throwUsage(
              "source: expected a Character or Skeleton, found an ArmatureAnalysis (already analysed)");
        return analysisOf(source, skeleton, optionsWith(options, useNames), "source");
      },
      py::arg("source"), py::arg("skeleton") = py::none(), py::kw_only(), py::arg("options") = py::none(),
      py::arg("use_names") = py::none(),
      "Analyses a skeleton: its limbs with labels, the role of every joint, the body frame and the name "
      "profile. "
      "source: a Character (skeleton: index into its skeletons; None = main_skeleton_index, whose skins and "
      "clips "
      "give the joint usage) or a bare Skeleton. options: ArmatureOptions; use_names overrides its use_names "
      "(False = geometry only, the CLI's --geometry-only). Returns an ArmatureAnalysis.");
  module.def(
      "match",
      [](const py::object& source, const py::object& target, const std::optional<MatchOptions>& options,
         const std::optional<float>& threshold, const std::optional<ArmatureOptions>& armatureOptions,
         const std::optional<bool>& useNames) {
        MatchOptions chosen = options.value_or(MatchOptions{});
        if (threshold) {
          checkThreshold(*threshold);
          chosen.threshold = *threshold;
        }
        const ArmatureOptions analysis = optionsWith(armatureOptions, useNames);
        const ArmatureAnalysis sourceAnalysis = analysisOf(source, std::nullopt, analysis, "source");
        const ArmatureAnalysis targetAnalysis = analysisOf(target, std::nullopt, analysis, "target");
        return withoutGil([&] { return matchSkeletons(sourceAnalysis, targetAnalysis, chosen); });
      },
      py::arg("source"), py::arg("target"), py::kw_only(), py::arg("options") = py::none(),
      py::arg("threshold") = py::none(), py::arg("armature_options") = py::none(),
      py::arg("use_names") = py::none(),
      "Matches every limb of source with at most one limb of target (Hungarian method on the pair scores) "
      "and "
      "returns the ChainMap, with joint lists filled. source, target: ArmatureAnalysis, or a Character (its "
      "main "
      "skeleton) or Skeleton analysed with armature_options / use_names. options: MatchOptions; threshold "
      "overrides its threshold. The same inputs give the same map as `rigforge match`.");
  module.def(
      "score_chains",
      [](const ArmatureAnalysis& source, int sourceLimb, const ArmatureAnalysis& target, int targetLimb,
         const std::optional<MatchOptions>& options) {
        for (const auto& [what, analysis, limb] : {std::tuple{"source_limb", &source, sourceLimb},
                                                   std::tuple{"target_limb", &target, targetLimb}}) {
          if (limb < 0 || limb >= static_cast<int>(analysis->limbs.limbs.size()))
            throwUsage(std::string(what) + ": expected a limb index below " +
                       std::to_string(analysis->limbs.limbs.size()) + ", found " + std::to_string(limb));
        }
        return scoreChains(source, sourceLimb, target, targetLimb, options.value_or(MatchOptions{}));
      },
      py::arg("source"), py::arg("source_limb"), py::arg("target"), py::arg("target_limb"),
      py::arg("options") = py::none(),
      "The MatchTerms of one source limb against one target limb (limb indices).");
  module.def(
      "total_score",
      [](const MatchTerms& terms, const std::optional<MatchWeights>& weights) {
        return totalScore(terms, weights.value_or(MatchWeights{}));
      },
      py::arg("terms"), py::arg("weights") = py::none(),
      "The weighted mean of the terms (the name term left out when it is -1), in [0, 1].");
}

}  // namespace rigforge::python
