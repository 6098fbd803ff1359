// The IK part of the module: solver names, SolverSettings (every knob as an attribute and by name),
// SolveParameters, SolveResult, IkTarget, JointConstraint, IkChain, chain solvers, IkArmature with its file
// and the armature solver. Solves return the solved pose as a new Pose and leave the one passed in untouched.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "armature_text.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "names.hpp"
#include "progress.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/ik/armature_file.hpp"
#include "rigforge/ik/armature_solver.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "rigforge/ik/ik_armature.hpp"
#include "rigforge/ik/ik_chain.hpp"
#include "rigforge/ik/ik_target.hpp"
#include "rigforge/ik/joint_constraint.hpp"
#include "rigforge/ik/solve_types.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/ik/solver_settings.hpp"
#include "transforms.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// ---- names
// -------------------------------------------------------------------------------------------------

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

std::vector<std::string> solverNames() {
  std::vector<std::string> names;
  for (SolverKind kind : allSolverKinds()) names.emplace_back(toString(kind));
  return names;
}

SolverKind solverOf(const std::string& name, const std::string& what) {
  return parseName(name, parseSolverKind, what, "one of " + joined(solverNames()));
}

std::vector<std::string> modeNames() {
  std::vector<std::string> names;
  for (ArmatureMode mode : allArmatureModes()) names.emplace_back(toString(mode));
  return names;
}

ArmatureMode modeOf(const std::string& name) {
  return parseName(name, parseArmatureMode, "mode", "one of " + joined(modeNames()));
}

ConstraintKind constraintKindOf(const std::string& name) {
  return parseName(name, parseConstraintKind, "kind", "one of ball-socket, hinge or twist");
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void requireFinite(double value, const std::string& what, bool nonNegative) {
  if (!std::isfinite(value) || (nonNegative && value < 0.0)) {
    throwUsage(what + ": expected a finite number" + (nonNegative ? " >= 0" : "") + ", found " +
               number(value));
  }
}

// ---- SolverSettings by name
// --------------------------------------------------------------------------------

enum class ParameterType { kDouble, kBool, kInt, kVec3, kSolver };

// One SolverSettings field: the library's name (setSolverParameter, `--param`), the Python attribute, its
// type.
struct SettingField {
  const char* name;
  const char* attribute;
  ParameterType type;
  const char* shape;  // the Python type and unit, for docstrings
};

constexpr SettingField kSettingFields[] = {
    {"maxStepAngle", "max_step_angle", ParameterType::kDouble, "float, radians"},
    {"singularValueCutoff", "singular_value_cutoff", ParameterType::kDouble, "float, fraction"},
    {"damping", "damping", ParameterType::kDouble, "float, metres"},
    {"adaptiveDamping", "adaptive_damping", ParameterType::kBool, "bool"},
    {"sdlsMaxAngle", "sdls_max_angle", ParameterType::kDouble, "float, radians"},
    {"ccdMaxAngle", "ccd_max_angle", ParameterType::kDouble, "float, radians"},
    {"poleVector", "pole_vector", ParameterType::kVec3, "(3,) float32 model-space point, metres (a copy)"},
    {"softReach", "soft_reach", ParameterType::kDouble, "float, fraction of the reach"},
    {"hybridFirst", "hybrid_first", ParameterType::kSolver, "str, a solver name"},
    {"hybridSecond", "hybrid_second", ParameterType::kSolver, "str, a solver name"},
    {"hybridBlend", "hybrid_blend", ParameterType::kDouble, "float, factor"},
    {"hybridCleanupIterations", "hybrid_cleanup_iterations", ParameterType::kInt, "int"},
};

std::string parameterNames() {
  std::string known;
  for (const SolverParameterInfo& info : solverParameters()) {
    known += known.empty() ? "" : ", ";
    known += info.name;
  }
  return known;
}

// The field called `name` (the library's name or the Python attribute), or the usage error listing the names.
const SettingField& settingField(std::string_view name) {
  for (const SettingField& field : kSettingFields) {
    if (name == field.name || name == field.attribute) return field;
  }
  throw ErrorException{makeError(
      ErrorCode::kUsage, "expected one of " + parameterNames() + ", found \"" + std::string(name) + "\"", {},
      "parameter name")};
}

std::string_view descriptionOf(const SettingField& field) {
  for (const SolverParameterInfo& info : solverParameters()) {
    if (info.name == field.name) return info.description;
  }
  return {};
}

std::string exactText(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

bool isBool(py::handle value) {
  return PyBool_Check(value.ptr()) || std::string_view(Py_TYPE(value.ptr())->tp_name) == "numpy.bool_" ||
         std::string_view(Py_TYPE(value.ptr())->tp_name) == "numpy.bool";
}

// `value` as the text setSolverParameter reads: a str as it is (the CLI's form), else the Python value of the
// field's type written out exactly.
std::string parameterText(const SettingField& field, py::handle value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  const std::string what = std::string("parameter ") + field.name;
  const auto wrongType = [&](const char* expected) {
    throwUsage(what + ": expected " + expected + ", found " + reprOf(value));
  };
  switch (field.type) {
    case ParameterType::kDouble: {
      if (isBool(value)) wrongType("a number");
      try {
        return exactText(value.cast<double>());
      } catch (const py::cast_error&) {
        wrongType("a number");
      }
      break;
    }
    case ParameterType::kBool:
      if (!isBool(value)) wrongType("True or False");
      return value.cast<bool>() ? "true" : "false";
    case ParameterType::kInt: {
      if (isBool(value)) wrongType("a whole number");
      try {
        return std::to_string(value.cast<long long>());
      } catch (const py::cast_error&) {
        wrongType("a whole number");
      }
      break;
    }
    case ParameterType::kVec3: {
      try {
        const Eigen::Vector3d v = value.cast<Eigen::Vector3d>();
        return exactText(v.x()) + "," + exactText(v.y()) + "," + exactText(v.z());
      } catch (const py::cast_error&) {
        wrongType("three numbers x, y, z");
      }
      break;
    }
    case ParameterType::kSolver:
      wrongType("a solver name (str)");
  }
  return {};
}

void setSetting(SolverSettings& settings, const SettingField& field, py::handle value) {
  check(setSolverParameter(settings, field.name, parameterText(field, value)));
}

py::object settingValue(const SolverSettings& s, const SettingField& field) {
  const std::string_view name = field.name;
  if (name == "maxStepAngle") return py::float_(s.maxStepAngle);
  if (name == "singularValueCutoff") return py::float_(s.singularValueCutoff);
  if (name == "damping") return py::float_(s.damping);
  if (name == "adaptiveDamping") return py::bool_(s.adaptiveDamping);
  if (name == "sdlsMaxAngle") return py::float_(s.sdlsMaxAngle);
  if (name == "ccdMaxAngle") return py::float_(s.ccdMaxAngle);
  if (name == "poleVector") return py::cast(Vec3(s.poleVector));
  if (name == "softReach") return py::float_(s.softReach);
  if (name == "hybridFirst") return py::str(toString(s.hybridFirst));
  if (name == "hybridSecond") return py::str(toString(s.hybridSecond));
  if (name == "hybridBlend") return py::float_(s.hybridBlend);
  return py::int_(s.hybridCleanupIterations);
}

bool sameSettings(const SolverSettings& a, const SolverSettings& b) {
  for (const SettingField& field : kSettingFields) {
    if (getSolverParameter(a, field.name) != getSolverParameter(b, field.name)) return false;
  }
  return true;
}

SolverSettings settingsFrom(const py::kwargs& values) {
  SolverSettings settings;
  for (const auto& [key, value] : values) setSetting(settings, settingField(key.cast<std::string>()), value);
  return settings;
}

// Docstrings built at run time must outlive the module's functions.
const char* keep(std::string text) {
  static std::deque<std::string> texts;
  return texts.emplace_back(std::move(text)).c_str();
}

void bindSolverSettings(py::module_& module) {
  py::class_<SolverSettings> settings(
      module, "SolverSettings",
      "The tuning knobs of every IK solver in one value (each solver reads the fields of its own family), so "
      "a "
      "chain keeps its settings when it switches solver. Every field is an attribute (snake_case) and is "
      "also "
      "settable by its library name, the one `rigforge ik --param NAME=VALUE` and armature files use: "
      "set('damping', 0.2), get('damping'), parameters(). Values are checked when set: a value out of range "
      "raises UsageError naming the parameter. Copyable and picklable.");
  settings
      .def(py::init(&settingsFrom),
           "SolverSettings(**values): the defaults, then each keyword (attribute or library name, e.g. "
           "damping=0.2, hybridFirst='ccd') set as by set().")
      .def(
          "set",
          [](SolverSettings& s, const std::string& name, const py::object& value) {
            setSetting(s, settingField(name), value);
          },
          py::arg("name"), py::arg("value"),
          "Sets one parameter by name: the library name ('maxStepAngle', as `--param` takes it) or the "
          "attribute "
          "('max_step_angle'). value: a Python value of the parameter's type (float, bool, int, (3,) "
          "sequence, "
          "solver name) or the CLI's text form ('0.2', 'true', '1,2,3', 'fabrik'). An unknown name or a bad "
          "value "
          "raises UsageError listing what is expected.")
      .def(
          "get",
          [](const SolverSettings& s, const std::string& name, bool asText) -> py::object {
            const SettingField& field = settingField(name);
            if (asText) return py::str(getSolverParameter(s, field.name));
            return settingValue(s, field);
          },
          py::arg("name"), py::kw_only(), py::arg("as_text") = false,
          "The value of one parameter by name (library name or attribute): a Python value of its type, or "
          "with "
          "as_text=True the text form set() reads back to the same value.")
      .def_static(
          "parameters",
          [] {
            std::vector<std::pair<std::string, std::string>> out;
            for (const SolverParameterInfo& info : solverParameters())
              out.emplace_back(std::string(info.name), std::string(info.description));
            return out;
          },
          "Every parameter set() accepts, in a stable order: a list of (library name, one-line description).")
      .def(
          "to_dict",
          [](const SolverSettings& s) {
            py::dict out;
            for (const SettingField& field : kSettingFields) out[field.name] = settingValue(s, field);
            return out;
          },
          "Every parameter as {library name: value}; SolverSettings(**d) builds the same settings back.")
      .def(
          "copy", [](const SolverSettings& s) { return s; }, "A copy.")
      .def("__copy__", [](const SolverSettings& s) { return s; })
      .def(
          "__deepcopy__", [](const SolverSettings& s, py::dict) { return s; }, py::arg("memo"))
      .def("__eq__", [](const SolverSettings& a, const SolverSettings& b) { return sameSettings(a, b); })
      .def("__repr__",
           [](const SolverSettings& s) {
             std::string out = "SolverSettings(";
             for (const SettingField& field : kSettingFields) {
               if (out.back() != '(') out += ", ";
               std::string value = reprOf(settingValue(s, field));
               if (field.type == ParameterType::kVec3) {
                 value = getSolverParameter(s, field.name);
                 for (size_t comma = value.find(','); comma != std::string::npos;
                      comma = value.find(',', comma + 2))
                   value.insert(comma + 1, " ");
                 value = "[" + value + "]";
               }
               out += std::string(field.attribute) + "=" + value;
             }
             return out + ")";
           })
      .def(py::pickle(
          [](const SolverSettings& s) {
            py::dict state;
            for (const SettingField& field : kSettingFields)
              state[field.name] = getSolverParameter(s, field.name);
            return state;
          },
          [](const py::dict& state) {
            SolverSettings s;
            for (const auto& [key, value] : state)
              setSetting(s, settingField(key.cast<std::string>()), value);
            return s;
          }));
  settings.attr("__hash__") = py::none();
  for (const SettingField& field : kSettingFields) {
    const std::string doc = std::string(field.shape) + ": " + std::string(descriptionOf(field)) + " (set('" +
                            field.name + "', …) by name)";
    const SettingField* f = &field;
    settings.def_property(
        field.attribute, [f](const SolverSettings& s) { return settingValue(s, *f); },
        [f](SolverSettings& s, const py::object& value) { setSetting(s, *f, value); }, keep(doc));
  }
}

// ---- SolveParameters, SolveResult, IkTarget ---------------------------------------------------------------

void bindSolveTypes(py::module_& module) {
  py::class_<SolveParameters> parameters(
      module, "SolveParameters",
      "Stopping rules shared by every solver: a solve stops at the first of the effector within tolerance "
      "(and "
      "within orientation_tolerance when the target has an orientation), max_iterations spent, or progress "
      "stalled (the error shrank by less than min_progress in one iteration). Copyable.");
  parameters
      .def(py::init([](int maxIterations, double tolerance, double orientationTolerance, double minProgress) {
             if (maxIterations < 0)
               throwUsage("max_iterations: expected >= 0, found " + std::to_string(maxIterations));
             requireFinite(tolerance, "tolerance", true);
             requireFinite(orientationTolerance, "orientation_tolerance", true);
             requireFinite(minProgress, "min_progress", true);
             return SolveParameters{maxIterations, tolerance, orientationTolerance, minProgress};
           }),
           py::kw_only(), py::arg("max_iterations") = 50, py::arg("tolerance") = 1e-4,
           py::arg("orientation_tolerance") = 1e-3, py::arg("min_progress") = 1e-9,
           "Each keyword checked (UsageError for a negative or non-finite value).")
      .def_property(
          "max_iterations", [](const SolveParameters& p) { return p.maxIterations; },
          [](SolveParameters& p, int value) {
            if (value < 0) throwUsage("max_iterations: expected >= 0, found " + std::to_string(value));
            p.maxIterations = value;
          },
          "int >= 0: iterations at most (one iteration = one sweep over the chain)")
      .def_property(
          "tolerance", [](const SolveParameters& p) { return p.tolerance; },
          [](SolveParameters& p, double value) {
            requireFinite(value, "tolerance", true);
            p.tolerance = value;
          },
          "float, metres: effector position error to accept")
      .def_property(
          "orientation_tolerance", [](const SolveParameters& p) { return p.orientationTolerance; },
          [](SolveParameters& p, double value) {
            requireFinite(value, "orientation_tolerance", true);
            p.orientationTolerance = value;
          },
          "float, radians: effector orientation error to accept")
      .def_property(
          "min_progress", [](const SolveParameters& p) { return p.minProgress; },
          [](SolveParameters& p, double value) {
            requireFinite(value, "min_progress", true);
            p.minProgress = value;
          },
          "float, metres: error decrease per iteration below which the solve stops")
      .def(
          "copy", [](const SolveParameters& p) { return p; }, "A copy.")
      .def("__copy__", [](const SolveParameters& p) { return p; })
      .def(
          "__deepcopy__", [](const SolveParameters& p, py::dict) { return p; }, py::arg("memo"))
      .def("__eq__",
           [](const SolveParameters& a, const SolveParameters& b) {
             return a.maxIterations == b.maxIterations && a.tolerance == b.tolerance &&
                    a.orientationTolerance == b.orientationTolerance && a.minProgress == b.minProgress;
           })
      .def("__repr__",
           [](const SolveParameters& p) {
             return "SolveParameters(max_iterations=" + std::to_string(p.maxIterations) +
                    ", tolerance=" + number(p.tolerance) +
                    ", orientation_tolerance=" + number(p.orientationTolerance) +
                    ", min_progress=" + number(p.minProgress) + ")";
           })
      .def(py::pickle(
          [](const SolveParameters& p) {
            return py::make_tuple(p.maxIterations, p.tolerance, p.orientationTolerance, p.minProgress);
          },
          [](const py::tuple& t) {
            return SolveParameters{t[0].cast<int>(), t[1].cast<double>(), t[2].cast<double>(),
                                   t[3].cast<double>()};
          }));
  parameters.attr("__hash__") = py::none();

  py::class_<SolveResult>(module, "SolveResult",
                          "What one chain solve achieved; errors are measured on the pose written.")
      .def(py::init<>(), "An empty result (no iterations, not converged).")
      .def_readonly("iterations", &SolveResult::iterations,
                    "int: iterations run (0 when the pose already met the target)")
      .def_readonly("position_error", &SolveResult::positionError,
                    "float, metres: distance from the effector to the target position")
      .def_readonly("orientation_error", &SolveResult::orientationError,
                    "float, radians: angle between effector and target orientations (0 without one)")
      .def_readonly("converged", &SolveResult::converged, "bool: both errors within their tolerances")
      .def_readonly("reachable", &SolveResult::reachable,
                    "bool: the target position lies within the chain's reach from its root")
      .def(
          "copy", [](const SolveResult& r) { return r; }, "A copy.")
      .def("__copy__", [](const SolveResult& r) { return r; })
      .def(
          "__deepcopy__", [](const SolveResult& r, py::dict) { return r; }, py::arg("memo"))
      .def("__repr__", [](const SolveResult& r) {
        return "SolveResult(iterations=" + std::to_string(r.iterations) +
               ", position_error=" + number(r.positionError) +
               ", orientation_error=" + number(r.orientationError) +
               ", converged=" + (r.converged ? "True" : "False") +
               ", reachable=" + (r.reachable ? "True" : "False") + ")";
      });

  py::class_<IkTarget>(
      module, "IkTarget",
      "Where an end effector should go: a model-space position in metres and optionally the "
      "effector joint's model-space orientation (x, y, z, w). The weights balance position "
      "against orientation in the Jacobian solvers and one chain against another in armatures. "
      "Wherever a target is expected, a plain position (x, y, z) is accepted too.")
      .def(py::init([](const Vec3& position, const std::optional<Vec4>& orientation, float positionWeight,
                       float orientationWeight) {
             IkTarget target;
             target.position = position;
             if (orientation) target.orientation = quatFromXyzw(*orientation, "orientation");
             target.positionWeight = positionWeight;
             target.orientationWeight = orientationWeight;
             if (Status status = validateTarget(target); !status)
               throwUsage("IkTarget: " + status.error().toString());
             return target;
           }),
           py::arg("position"), py::arg("orientation") = py::none(), py::kw_only(),
           py::arg("position_weight") = 1.0f, py::arg("orientation_weight") = 1.0f,
           "position: (3,) metres, model space; orientation: (4,) x, y, z, w or None (normalized).")
      .def_property(
          "position", [](const IkTarget& t) { return t.position; },
          [](IkTarget& t, const Vec3& p) {
            if (!p.allFinite()) throwUsage("position: expected finite x, y, z");
            t.position = p;
          },
          "(3,) float32, metres, model space (a copy)")
      .def_property(
          "orientation",
          [](const IkTarget& t) -> std::optional<Vec4> {
            if (!t.orientation) return std::nullopt;
            return xyzwOf(*t.orientation);
          },
          [](IkTarget& t, const std::optional<Vec4>& q) {
            if (q) {
              t.orientation = quatFromXyzw(*q, "orientation");
            } else {
              t.orientation.reset();
            }
          },
          "(4,) float32 unit quaternion x, y, z, w of the effector in model space, or None")
      .def_property(
          "position_weight", [](const IkTarget& t) { return t.positionWeight; },
          [](IkTarget& t, float w) {
            requireFinite(w, "position_weight", true);
            t.positionWeight = w;
          },
          "float >= 0")
      .def_property(
          "orientation_weight", [](const IkTarget& t) { return t.orientationWeight; },
          [](IkTarget& t, float w) {
            requireFinite(w, "orientation_weight", true);
            t.orientationWeight = w;
          },
          "float >= 0, per radian against metres; used only with an orientation")
      .def(
          "copy", [](const IkTarget& t) { return t; }, "A copy.")
      .def("__copy__", [](const IkTarget& t) { return t; })
      .def(
          "__deepcopy__", [](const IkTarget& t, py::dict) { return t; }, py::arg("memo"))
      .def("__repr__", [](const IkTarget& t) {
        std::ostringstream out;
        out << "IkTarget(position=[" << t.position.x() << ", " << t.position.y() << ", " << t.position.z()
            << "]";
        if (t.orientation) {
          const Vec4 q = xyzwOf(*t.orientation);
          out << ", orientation=[" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]";
        }
        out << ")";
        return out.str();
      });
}

// A target given as an IkTarget or as a position (x, y, z), checked; `what` names it in errors.
IkTarget targetOf(py::handle value, const std::string& what) {
  IkTarget target;
  if (py::isinstance<IkTarget>(value)) {
    target = value.cast<IkTarget>();
  } else {
    try {
      target.position = value.cast<Vec3>();
    } catch (const py::cast_error&) {
      throwUsage(what + ": expected an IkTarget or a position (x, y, z) in metres, found " + reprOf(value));
    }
  }
  if (Status status = validateTarget(target); !status) throwUsage(what + ": " + status.error().toString());
  return target;
}

std::vector<IkTarget> targetsOf(py::handle values, const std::string& what) {
  if (py::isinstance<IkTarget>(values) || py::isinstance<py::str>(values) ||
      !py::isinstance<py::iterable>(values))
    throwUsage(what + ": expected a sequence of targets (IkTarget or x, y, z), found " + reprOf(values));
  std::vector<IkTarget> out;
  size_t i = 0;
  for (py::handle item : values) {
    out.push_back(targetOf(item, what + "[" + std::to_string(i) + "]"));
    ++i;
  }
  return out;
}

// ---- constraints and chains -------------------------------------------------------------------------------

JointConstraint checkedConstraint(JointConstraint constraint) {
  if (Status status = validateConstraint(constraint); !status) check(status);
  return constraint;
}

Eigen::Vector4d xyzwOfd(const Eigen::Quaterniond& q) { return q.coeffs(); }

Eigen::Quaterniond quatdOf(const Eigen::Vector4d& xyzw, const std::string& what) {
  const double norm = xyzw.norm();
  if (!std::isfinite(norm) || norm < 1e-12)
    throwUsage(what + ": expected a non-zero finite quaternion (x, y, z, w)");
  const Eigen::Vector4d unit = xyzw / norm;
  return Eigen::Quaterniond(unit.w(), unit.x(), unit.y(), unit.z());
}

Eigen::Vector3d unitOf(const Eigen::Vector3d& axis, const std::string& what) {
  const double norm = axis.norm();
  if (!std::isfinite(norm) || norm < 1e-12) throwUsage(what + ": expected a non-zero finite vector");
  return axis / norm;
}

void bindConstraints(py::module_& module) {
  py::class_<JointConstraint>(
      module, "JointConstraint",
      "One limit on one joint's rotation, relative to its rest rotation (rest⁻¹·local), so a joint at rest "
      "meets "
      "any sensible limit. kind: 'ball-socket' (the bone swings inside a cone of cone_angle around axis, "
      "zero "
      "axis = the bone direction), 'hinge' (turns only about axis, between min_angle and max_angle) or "
      "'twist' "
      "(the twist about the bone's own direction stays between min_angle and max_angle). Angles in radians, "
      "axes in the joint's rest frame. A joint may carry several limits, applied in order.")
      .def(py::init([](int joint, const std::string& kind, const Vec3& axis, float coneAngle, float minAngle,
                       float maxAngle) {
             return checkedConstraint(
                 JointConstraint{joint, constraintKindOf(kind), axis, coneAngle, minAngle, maxAngle});
           }),
           py::arg("joint"), py::arg("kind") = "ball-socket", py::kw_only(), py::arg("axis") = Vec3::Zero(),
           py::arg("cone_angle") = std::numbers::pi_v<float> / 2,
           py::arg("min_angle") = -std::numbers::pi_v<float>,
           py::arg("max_angle") = std::numbers::pi_v<float>,
           "joint: skeleton joint index; the values are checked (UsageError naming the field).")
      .def_static(
          "ball_socket",
          [](int joint, float coneAngle, const Vec3& axis) {
            JointConstraint c;
            c.joint = joint;
            c.kind = ConstraintKind::kBallSocket;
            c.coneAngle = coneAngle;
            c.axis = axis;
            return checkedConstraint(c);
          },
          py::arg("joint"), py::arg("cone_angle"), py::arg("axis") = Vec3::Zero(),
          "A cone limit: half-angle cone_angle radians in [0, π] around axis (rest frame; zero = the bone "
          "direction).")
      .def_static(
          "hinge",
          [](int joint, const Vec3& axis, float minAngle, float maxAngle) {
            JointConstraint c;
            c.joint = joint;
            c.kind = ConstraintKind::kHinge;
            c.axis = axis;
            c.minAngle = minAngle;
            c.maxAngle = maxAngle;
            return checkedConstraint(c);
          },
          py::arg("joint"), py::arg("axis"), py::arg("min_angle"), py::arg("max_angle"),
          "A hinge about axis (rest frame, non-zero) between min_angle and max_angle radians in [-π, π].")
      .def_static(
          "twist",
          [](int joint, float minAngle, float maxAngle) {
            JointConstraint c;
            c.joint = joint;
            c.kind = ConstraintKind::kTwist;
            c.minAngle = minAngle;
            c.maxAngle = maxAngle;
            return checkedConstraint(c);
          },
          py::arg("joint"), py::arg("min_angle"), py::arg("max_angle"),
          "A twist range about the bone's own direction, radians in [-π, π].")
      .def_readwrite("joint", &JointConstraint::joint, "int: skeleton joint index")
      .def_property(
          "kind", [](const JointConstraint& c) { return toString(c.kind); },
          [](JointConstraint& c, const std::string& kind) { c.kind = constraintKindOf(kind); },
          "str: 'ball-socket', 'hinge' or 'twist'")
      .def_readwrite(
          "axis", &JointConstraint::axis,
          "(3,) float32 in the joint's rest frame (a copy; assign to change): cone axis (zero = the bone "
          "direction) or hinge axis")
      .def_readwrite("cone_angle", &JointConstraint::coneAngle,
                     "float, radians in [0, π]: ball-socket half-angle")
      .def_readwrite("min_angle", &JointConstraint::minAngle, "float, radians >= -π: hinge/twist lower limit")
      .def_readwrite("max_angle", &JointConstraint::maxAngle, "float, radians <= π: hinge/twist upper limit")
      .def(
          "validate", [](const JointConstraint& c) { check(validateConstraint(c)); },
          "Raises UsageError naming the field when a value is out of range (min_angle > max_angle, zero "
          "hinge "
          "axis, …).")
      .def(
          "project",
          [](const JointConstraint& c, const Eigen::Vector4d& relative, const Eigen::Vector3d& boneAxis) {
            check(validateConstraint(c));
            return xyzwOfd(
                projectOntoConstraint(c, unitOf(boneAxis, "bone_axis"), quatdOf(relative, "relative")));
          },
          py::arg("relative"), py::arg("bone_axis") = Eigen::Vector3d::UnitY(),
          "The relative rotation (rest⁻¹·local, (4,) x, y, z, w) closest to relative that meets the limit, "
          "for a "
          "joint whose bone points along bone_axis (rest frame): (4,) float64 x, y, z, w.")
      .def(
          "violation",
          [](const JointConstraint& c, const Eigen::Vector4d& relative, const Eigen::Vector3d& boneAxis) {
            check(validateConstraint(c));
            return constraintViolation(c, unitOf(boneAxis, "bone_axis"), quatdOf(relative, "relative"));
          },
          py::arg("relative"), py::arg("bone_axis") = Eigen::Vector3d::UnitY(),
          "How far relative (rest⁻¹·local, x, y, z, w) is outside the limit, radians (0 inside).")
      .def(
          "copy", [](const JointConstraint& c) { return c; }, "A copy.")
      .def("__copy__", [](const JointConstraint& c) { return c; })
      .def(
          "__deepcopy__", [](const JointConstraint& c, py::dict) { return c; }, py::arg("memo"))
      .def("__repr__", [](const JointConstraint& c) {
        std::ostringstream out;
        out << "JointConstraint(" << c.joint << ", '" << toString(c.kind) << "', axis=[" << c.axis.x() << ", "
            << c.axis.y() << ", " << c.axis.z() << "], cone_angle=" << c.coneAngle
            << ", min_angle=" << c.minAngle << ", max_angle=" << c.maxAngle << ")";
        return out.str();
      });

  module.def(
      "swing_twist",
      [](const Eigen::Vector4d& rotation, const Eigen::Vector3d& axis) {
        Eigen::Quaterniond swing, twist;
        swingTwistDecompose(quatdOf(rotation, "rotation"), unitOf(axis, "axis"), swing, twist);
        return std::pair<Eigen::Vector4d, Eigen::Vector4d>(xyzwOfd(swing), xyzwOfd(twist));
      },
      py::arg("rotation"), py::arg("axis"),
      "Splits rotation ((4,) x, y, z, w) into swing·twist, twist turning about axis ((3,), normalized) and "
      "swing "
      "about an axis perpendicular to it: a tuple of two (4,) float64 x, y, z, w quaternions.");
}

int jointIndexOf(const Skeleton& skeleton, py::handle joint, const char* what) {
  if (py::isinstance<py::str>(joint)) {
    const std::string name = joint.cast<std::string>();
    const int index = skeleton.findJoint(name);
    if (index < 0)
      throwUsage(std::string(what) + ": expected a joint of skeleton '" + skeleton.name + "', found '" +
                 name + "'");
    return index;
  }
  int index = -1;
  try {
    index = joint.cast<int>();
  } catch (const py::cast_error&) {
    throwUsage(std::string(what) + ": expected a joint name or index, found " + reprOf(joint));
  }
  if (index < 0 || index >= skeleton.jointCount())
    throwUsage(std::string(what) + ": expected a joint index in [0, " +
               std::to_string(skeleton.jointCount()) + "), found " + std::to_string(index));
  return index;
}

void setWeight(IkChain& chain, float weight) {
  requireFinite(weight, "weight", true);
  chain.weight = weight;
}

void bindChains(py::module_& module) {
  py::class_<IkChain>(
      module, "IkChain",
      "An unbranched run of skeleton joints from a chain root to an end effector, with the solver that moves "
      "it "
      "(by name), that solver's SolverSettings, the chain's weight among several chains and the limits of "
      "its "
      "joints. Solvers rotate the chain's joints only. Copyable; joints and constraints are copies (assign a "
      "list to change them); settings refers into the chain (chain.settings.damping = 0.2 changes it).")
      .def(py::init<>(), "An empty chain (set joints before solving).")
      .def(py::init([](const Skeleton& skeleton, const py::object& root, const py::object& effector,
                       const std::string& solver, const std::optional<SolverSettings>& settings,
                       const std::optional<std::string>& name, float weight,
                       const std::vector<JointConstraint>& constraints) {
             const int rootIndex = jointIndexOf(skeleton, root, "root");
             const int effectorIndex = jointIndexOf(skeleton, effector, "effector");
             IkChain chain = unwrap(makeChain(skeleton, skeleton.jointNames[static_cast<size_t>(rootIndex)],
                                              skeleton.jointNames[static_cast<size_t>(effectorIndex)]));
             chain.solver = solverOf(solver, "solver");
             if (settings) chain.settings = *settings;
             if (name) chain.name = *name;
             setWeight(chain, weight);
             chain.constraints = constraints;
             check(validateChain(skeleton, chain));
             return chain;
           }),
           py::arg("skeleton"), py::arg("root"), py::arg("effector"), py::kw_only(),
           py::arg("solver") = "fabrik", py::arg("settings") = py::none(), py::arg("name") = py::none(),
           py::arg("weight") = 1.0f, py::arg("constraints") = std::vector<JointConstraint>{},
           "The chain of skeleton from root down to effector (joint names or indices; the effector must "
           "descend "
           "from the root, or be it). solver: one of rigforge.solver_names(). name defaults to "
           "'ROOT:EFFECTOR'. "
           "Raises UsageError naming a missing joint or one not below the root.")
      .def_readwrite("name", &IkChain::name, "str: unique within an armature")
      .def_readwrite(
          "joints", &IkChain::joints,
          "list[int]: skeleton joint indices, root first, effector last, each the parent of the next (a "
          "copy; assign a list to change)")
      .def_property(
          "solver", [](const IkChain& c) { return toString(c.solver); },
          [](IkChain& c, const std::string& name) { c.solver = solverOf(name, "solver"); },
          "str: the solver's name, one of rigforge.solver_names()")
      .def_readwrite("settings", &IkChain::settings,
                     "SolverSettings of the chain's solver (refers into the chain)")
      .def_property(
          "weight", [](const IkChain& c) { return c.weight; }, &setWeight,
          "float >= 0: importance against other chains")
      .def_readwrite(
          "constraints", &IkChain::constraints,
          "list[JointConstraint] on joints of this chain (a copy; assign a list or use add_constraint)")
      .def(
          "add_constraint",
          [](IkChain& c, const JointConstraint& constraint) {
            c.constraints.push_back(checkedConstraint(constraint));
          },
          py::arg("constraint"), "Appends a limit (on a joint of the chain).")
      .def_property_readonly(
          "root", [](const IkChain& c) { return c.joints.empty() ? -1 : c.joints.front(); },
          "int: the root joint index, -1 when empty")
      .def_property_readonly(
          "effector", [](const IkChain& c) { return c.joints.empty() ? -1 : c.joints.back(); },
          "int: the effector joint index, -1 when empty")
      .def(
          "validate", [](const IkChain& c, const Skeleton& skeleton) { check(validateChain(skeleton, c)); },
          py::arg("skeleton"),
          "Raises UsageError when the chain does not fit skeleton: a bad index, joints not parent and child, "
          "a "
          "constraint off the chain or out of range, a negative weight.")
      .def("__len__", [](const IkChain& c) { return c.joints.size(); })
      .def(
          "copy", [](const IkChain& c) { return c; }, "A copy.")
      .def("__copy__", [](const IkChain& c) { return c; })
      .def(
          "__deepcopy__", [](const IkChain& c, py::dict) { return c; }, py::arg("memo"))
      .def("__repr__", [](const IkChain& c) {
        return "<rigforge.IkChain '" + c.name + "': " + std::to_string(c.joints.size()) + " joints, " +
               toString(c.solver) + ", weight " + number(c.weight) + ", " +
               std::to_string(c.constraints.size()) + " constraints>";
      });
}

// ---- solving ----------------------------------------------------------------------------------------------

void requirePose(const Skeleton& skeleton, const Pose& pose, const std::string& what) {
  if (pose.jointCount() != skeleton.jointCount())
    throwUsage(what + ": expected " + std::to_string(skeleton.jointCount()) +
               " joints (the skeleton's), found " + std::to_string(pose.jointCount()));
  for (const Transform& t : pose.local) {
    if (!t.translation.allFinite() || !t.rotation.coeffs().allFinite() || !t.scale.allFinite())
      throwUsage(what + ": expected finite transforms, found NaN or Inf");
  }
}

// The start poses of a run of frames: a list of F poses, or one Pose used for every frame.
std::vector<Pose> posesOf(const Skeleton& skeleton, py::handle poses, size_t frames) {
  std::vector<Pose> out;
  if (py::isinstance<Pose>(poses)) {
    const Pose& pose = poses.cast<const Pose&>();
    requirePose(skeleton, pose, "poses");
    out.assign(frames, pose);
    return out;
  }
  try {
    out = poses.cast<std::vector<Pose>>();
  } catch (const py::cast_error&) {
    throwUsage("poses: expected a Pose or a list of Pose, found " + reprOf(poses));
  }
  if (out.size() != frames)
    throwUsage("poses: expected " + std::to_string(frames) + " poses (one per target frame), found " +
               std::to_string(out.size()));
  for (size_t f = 0; f < out.size(); ++f) requirePose(skeleton, out[f], "poses[" + std::to_string(f) + "]");
  return out;
}

// Reports progress every ~1 % of `frames`; false when cancelled.
bool frameProgress(const ProgressCallback& progress, size_t frame, size_t frames) {
  const size_t every = std::max<size_t>(1, frames / 100);
  if (frame % every != 0) return true;
  return reportProgress(progress, static_cast<float>(frame) / static_cast<float>(frames), "solving");
}

// A solver bound to one chain of one skeleton (both copied), for solving many poses.
struct BoundChainSolver {
  Skeleton skeleton;
  IkChain chain;
  std::unique_ptr<ChainSolver> solver;
  std::mutex mutex;  // solves run without the GIL; one at a time per solver

  BoundChainSolver(const Skeleton& s, const IkChain& c, const std::optional<std::string>& solverName,
                   const std::optional<SolverSettings>& settings)
      : skeleton(s), chain(c) {
    if (solverName) chain.solver = solverOf(*solverName, "solver");
    if (settings) chain.settings = *settings;
    check(validateChain(skeleton, chain));
    solver = createSolver(chain.solver, chain.settings);
    check(solver->bind(skeleton, chain));
  }

  std::tuple<SolveResult, Pose> solve(const Pose& pose, const py::object& targetValue,
                                      const std::optional<SolveParameters>& parameters) {
    requirePose(skeleton, pose, "pose");
    const IkTarget target = targetOf(targetValue, "target");
    const SolveParameters rules = parameters.value_or(SolveParameters{});
    Pose solved = pose;
    Result<SolveResult> result = withoutGil([&] {
      std::lock_guard<std::mutex> lock(mutex);
      return solver->solve(solved, target, rules);
    });
    return {unwrap(std::move(result)), std::move(solved)};
  }

  std::tuple<std::vector<SolveResult>, std::vector<Pose>> solveFrames(
      const py::object& poses, const py::object& targetValues,
      const std::optional<SolveParameters>& parameters, py::object progressCallable) {
    const std::vector<IkTarget> targets = targetsOf(targetValues, "targets");
    std::vector<Pose> solved = posesOf(skeleton, poses, targets.size());
    const SolveParameters rules = parameters.value_or(SolveParameters{});
    std::vector<SolveResult> results(targets.size());
    PythonProgress progress(std::move(progressCallable));
    const ProgressCallback callback = progress.callback();
    Status status = withoutGil([&]() -> Status {
      std::lock_guard<std::mutex> lock(mutex);
      for (size_t f = 0; f < targets.size(); ++f) {
        if (!frameProgress(callback, f, targets.size())) return cancelledError("solving");
        Result<SolveResult> result = solver->solve(solved[f], targets[f], rules);
        if (!result) {
          Error error = result.error();
          error.location =
              "frame " + std::to_string(f) + (error.location.empty() ? "" : " " + error.location);
          return error;
        }
        results[f] = *result;
      }
      reportProgress(callback, 1.0f, "solving");
      return {};
    });
    progress.rethrowIfRaised();
    check(status);
    return {std::move(results), std::move(solved)};
  }
};

// An armature solve's summary with its per-chain results (the Python ArmatureSolveSummary).
struct ArmatureOutcome {
  ArmatureSolveSummary summary;
  std::vector<SolveResult> chains;
};

struct BoundArmatureSolver {
  Skeleton skeleton;
  IkArmature armature;
  ArmatureSolver solver;
  std::mutex mutex;

  BoundArmatureSolver(const Skeleton& s, const IkArmature& a, const std::optional<Pose>& reference)
      : skeleton(s), armature(a) {
    check(solver.bind(skeleton, armature));
    if (reference) setReference(*reference);
  }

  void setReference(const Pose& reference) {
    requirePose(skeleton, reference, "reference_pose");
    check(solver.setReferencePose(reference));
  }

  // One target per chain: a sequence in chain order, or a dict keyed by chain name naming every chain.
  std::vector<IkTarget> targetsFor(py::handle values, const std::string& what) const {
    const size_t chains = armature.chains.size();
    std::vector<IkTarget> targets;
    if (py::isinstance<py::dict>(values)) {
      const py::dict byName = values.cast<py::dict>();
      std::vector<std::string> names;
      for (const ArmatureChain& entry : armature.chains) names.push_back(entry.chain.name);
      for (const auto& [key, value] : byName) {
        const std::string name = py::str(key).cast<std::string>();
        if (std::find(names.begin(), names.end(), name) == names.end())
          throwUsage(what + ": expected chain names (" + joined(names) + "), found '" + name + "'");
      }
      for (const std::string& name : names) {
        if (!byName.contains(name))
          throwUsage(what + ": expected a target for chain '" + name + "', found none");
        targets.push_back(targetOf(byName[py::str(name)], what + "['" + name + "']"));
      }
      return targets;
    }
    targets = targetsOf(values, what);
    if (targets.size() != chains)
      throwUsage(what + ": expected " + std::to_string(chains) +
                 " targets (one per chain, in chain order), found " + std::to_string(targets.size()));
    return targets;
  }

  std::tuple<ArmatureOutcome, Pose> solve(const Pose& pose, const py::object& targetValues,
                                          const std::optional<SolveParameters>& parameters) {
    requirePose(skeleton, pose, "pose");
    const std::vector<IkTarget> targets = targetsFor(targetValues, "targets");
    const SolveParameters rules = parameters.value_or(SolveParameters{});
    Pose solved = pose;
    ArmatureOutcome outcome;
    outcome.chains.resize(targets.size());
    Result<ArmatureSolveSummary> summary = withoutGil([&] {
      std::lock_guard<std::mutex> lock(mutex);
      return solver.solve(solved, targets, rules, outcome.chains);
    });
    outcome.summary = unwrap(std::move(summary));
    return {std::move(outcome), std::move(solved)};
  }

  std::tuple<std::vector<ArmatureOutcome>, std::vector<Pose>> solveFrames(
      const py::object& poses, const py::object& targetValues,
      const std::optional<SolveParameters>& parameters, py::object progressCallable) {
    if (py::isinstance<py::str>(targetValues) || py::isinstance<py::dict>(targetValues) ||
        !py::isinstance<py::iterable>(targetValues))
      throwUsage("targets: expected one entry per frame, each one target per chain, found " +
                 reprOf(targetValues));
    std::vector<std::vector<IkTarget>> targets;
    size_t f = 0;
    for (py::handle frame : targetValues)
      targets.push_back(targetsFor(frame, "targets[" + std::to_string(f++) + "]"));
    std::vector<Pose> solved = posesOf(skeleton, poses, targets.size());
    const SolveParameters rules = parameters.value_or(SolveParameters{});
    std::vector<ArmatureOutcome> outcomes(targets.size());
    PythonProgress progress(std::move(progressCallable));
    const ProgressCallback callback = progress.callback();
    Status status = withoutGil([&]() -> Status {
      std::lock_guard<std::mutex> lock(mutex);
      for (size_t i = 0; i < targets.size(); ++i) {
        if (!frameProgress(callback, i, targets.size())) return cancelledError("solving");
        outcomes[i].chains.resize(targets[i].size());
        Result<ArmatureSolveSummary> summary = solver.solve(solved[i], targets[i], rules, outcomes[i].chains);
        if (!summary) {
          Error error = summary.error();
          error.location =
              "frame " + std::to_string(i) + (error.location.empty() ? "" : " " + error.location);
          return error;
        }
        outcomes[i].summary = *summary;
      }
      reportProgress(callback, 1.0f, "solving");
      return {};
    });
    progress.rethrowIfRaised();
    check(status);
    return {std::move(outcomes), std::move(solved)};
  }
};

constexpr const char* kSolveReturns =
    "Returns (result, solved): the solve's result and the solved pose as a new Pose (the pose passed in is "
    "left "
    "untouched). Runs without the GIL.";

void bindSolvers(py::module_& module) {
  module.def(
      "solver_names", &solverNames,
      "Every IK solver's name, in a stable order: the names IkChain.solver, the CLI's --solver and armature "
      "files take ('ccd' is accepted too, for 'ccd-backward').");

  py::class_<BoundChainSolver>(
      module, "ChainSolver",
      "A solver bound to one chain of one skeleton (both copied), for solving many poses "
      "without binding again. Solves are deterministic and never write NaN; unreachable "
      "targets give the chain stretched straight towards them.")
      .def(py::init<const Skeleton&, const IkChain&, const std::optional<std::string>&,
                    const std::optional<SolverSettings>&>(),
           py::arg("skeleton"), py::arg("chain"), py::kw_only(), py::arg("solver") = py::none(),
           py::arg("settings") = py::none(),
           "Binds the chain's solver (or solver, a name from solver_names(), with settings instead of the "
           "chain's). "
           "Raises UsageError for an invalid chain or one the solver cannot solve (two-bone needs three "
           "joints).")
      .def_property_readonly(
          "solver", [](const BoundChainSolver& s) { return toString(s.chain.solver); }, "str")
      .def_property_readonly(
          "chain", [](const BoundChainSolver& s) { return s.chain; }, "IkChain (a copy)")
      .def("solve", &BoundChainSolver::solve, py::arg("pose"), py::arg("target"),
           py::arg("parameters") = py::none(),
           (std::string(
                "Moves the chain of pose (the skeleton's local transforms) towards target (IkTarget or "
                "(3,) position, metres, model space) under parameters (SolveParameters, default when "
                "None). ") +
            kSolveReturns)
               .c_str())
      .def("solve_frames", &BoundChainSolver::solveFrames, py::arg("poses"), py::arg("targets"),
           py::arg("parameters") = py::none(), py::kw_only(), py::arg("progress") = py::none(),
           "Solves F frames: targets is a sequence of F targets (IkTarget or position) or an (F, 3) array in "
           "metres; poses is a list of F start poses, or one Pose every frame starts from. Returns (results, "
           "solved): F SolveResults and F new Poses. Runs without the GIL; progress(fraction, stage) -> bool "
           "| "
           "None is called every ~1 % and False cancels (CancelledError).");

  module.def(
      "solve_chain",
      [](const Skeleton& skeleton, const IkChain& chain, const Pose& pose, const py::object& target,
         const std::optional<SolveParameters>& parameters, const std::optional<std::string>& solver,
         const std::optional<SolverSettings>& settings) {
        BoundChainSolver bound(skeleton, chain, solver, settings);
        return bound.solve(pose, target, parameters);
      },
      py::arg("skeleton"), py::arg("chain"), py::arg("pose"), py::arg("target"),
      py::arg("parameters") = py::none(), py::kw_only(), py::arg("solver") = py::none(),
      py::arg("settings") = py::none(),
      (std::string(
           "Solves one chain of skeleton in pose towards target (IkTarget or (3,) model-space position, "
           "metres) with the chain's solver and settings, or solver (a name from solver_names()) and "
           "settings given here. parameters: SolveParameters (default when None). ") +
       kSolveReturns + " Use ChainSolver to solve many poses.")
          .c_str());
}

// ---- armatures --------------------------------------------------------------------------------------------

std::vector<ArmatureChain> chainsOf(py::handle values) {
  if (py::isinstance<py::str>(values) || !py::isinstance<py::iterable>(values))
    throwUsage("chains: expected a list of IkChain or ArmatureChain, found " + reprOf(values));
  std::vector<ArmatureChain> chains;
  size_t i = 0;
  for (py::handle value : values) {
    if (py::isinstance<ArmatureChain>(value)) {
      chains.push_back(value.cast<ArmatureChain>());
    } else if (py::isinstance<IkChain>(value)) {
      chains.push_back({value.cast<IkChain>(), 0});
    } else {
      throwUsage("chains[" + std::to_string(i) + "]: expected an IkChain or ArmatureChain, found " +
                 reprOf(value));
    }
    ++i;
  }
  return chains;
}

void bindArmatures(py::module_& module) {
  module.def("armature_mode_names", &modeNames,
             "Every armature mode's name: 'sequential', 'multi-fabrik', 'jacobian', 'priority'.");

  py::class_<ArmatureChain>(module, "ArmatureChain",
                            "One chain of an IkArmature with its priority level (kPriority mode solves lower "
                            "levels first: 0 for the spine, 1 for the limbs; other modes ignore it).")
      .def(py::init([](const IkChain& chain, int priority) {
             if (priority < 0) throwUsage("priority: expected >= 0, found " + std::to_string(priority));
             return ArmatureChain{chain, priority};
           }),
           py::arg("chain"), py::arg("priority") = 0, "chain: IkChain (copied); priority: int >= 0.")
      .def_readwrite("chain", &ArmatureChain::chain, "IkChain (refers into this ArmatureChain)")
      .def_property(
          "priority", [](const ArmatureChain& c) { return c.priority; },
          [](ArmatureChain& c, int priority) {
            if (priority < 0) throwUsage("priority: expected >= 0, found " + std::to_string(priority));
            c.priority = priority;
          },
          "int >= 0, lower first")
      .def(
          "copy", [](const ArmatureChain& c) { return c; }, "A copy.")
      .def("__copy__", [](const ArmatureChain& c) { return c; })
      .def(
          "__deepcopy__", [](const ArmatureChain& c, py::dict) { return c; }, py::arg("memo"))
      .def("__repr__", [](const ArmatureChain& c) {
        return "<rigforge.ArmatureChain '" + c.chain.name + "' priority " + std::to_string(c.priority) + ">";
      });

  py::class_<ArmatureSettings>(module, "ArmatureSettings",
                               "Tuning of the armature modes themselves (each chain's solver keeps its own "
                               "IkChain.settings).")
      .def(py::init([](int passes, double damping, double maxStepAngle, double nullSpaceGain) {
             ArmatureSettings s{passes, damping, maxStepAngle, nullSpaceGain};
             if (passes < 1) throwUsage("passes: expected >= 1, found " + std::to_string(passes));
             requireFinite(damping, "damping", true);
             requireFinite(maxStepAngle, "max_step_angle", true);
             requireFinite(nullSpaceGain, "null_space_gain", true);
             return s;
           }),
           py::kw_only(), py::arg("passes") = 4, py::arg("damping") = 0.1, py::arg("max_step_angle") = 0.3,
           py::arg("null_space_gain") = 0.0, "The defaults, or the values given (checked).")
      .def_readwrite("passes", &ArmatureSettings::passes,
                     "int >= 1: sequential/priority passes over the chains when they share joints")
      .def_readwrite("damping", &ArmatureSettings::damping, "float > 0, metres: jacobian mode's λ")
      .def_readwrite("max_step_angle", &ArmatureSettings::maxStepAngle,
                     "float > 0, radians: jacobian mode's largest rotation of one joint per iteration")
      .def_readwrite("null_space_gain", &ArmatureSettings::nullSpaceGain,
                     "float in [0, 1]: jacobian mode's pull towards the reference pose")
      .def(
          "copy", [](const ArmatureSettings& s) { return s; }, "A copy.")
      .def("__copy__", [](const ArmatureSettings& s) { return s; })
      .def(
          "__deepcopy__", [](const ArmatureSettings& s, py::dict) { return s; }, py::arg("memo"))
      .def("__repr__", [](const ArmatureSettings& s) {
        return "ArmatureSettings(passes=" + std::to_string(s.passes) + ", damping=" + number(s.damping) +
               ", max_step_angle=" + number(s.maxStepAngle) + ", null_space_gain=" + number(s.nullSpaceGain) +
               ")";
      });

  py::class_<IkArmature>(module, "IkArmature",
                         "A set of IK chains on one skeleton solved together, in a mode ('sequential', "
                         "'multi-fabrik', 'jacobian', "
                         "'priority'). Chains may share joints and form a tree; order lists chain indices in "
                         "the solve order (empty: "
                         "declaration order). chains and order are copies: change one and assign the list "
                         "back, or use add_chain. "
                         "Files: load_armature, save_armature.")
      .def(py::init([](const std::string& name, const py::object& chains, const std::string& mode,
                       const std::vector<int>& order, const std::optional<ArmatureSettings>& settings) {
             IkArmature armature;
             armature.name = name;
             if (!chains.is_none()) armature.chains = chainsOf(chains);
             armature.mode = modeOf(mode);
             armature.order = order;
             if (settings) armature.settings = *settings;
             return armature;
           }),
           py::arg("name") = "", py::arg("chains") = py::none(), py::kw_only(),
           py::arg("mode") = "sequential", py::arg("order") = std::vector<int>{},
           py::arg("settings") = py::none(), "chains: IkChain (priority 0) or ArmatureChain items.")
      .def_readwrite("name", &IkArmature::name, "str")
      .def_property(
          "chains", [](const IkArmature& a) { return a.chains; },
          [](IkArmature& a, const py::object& chains) { a.chains = chainsOf(chains); },
          "list[ArmatureChain] (copies; assign a list of ArmatureChain or IkChain to change)")
      .def_readwrite("order", &IkArmature::order,
                     "list[int]: chain indices in the solve order, each once; [] = declaration order")
      .def_property(
          "mode", [](const IkArmature& a) { return toString(a.mode); },
          [](IkArmature& a, const std::string& mode) { a.mode = modeOf(mode); },
          "str: one of armature_mode_names()")
      .def_readwrite("settings", &IkArmature::settings, "ArmatureSettings (refers into the armature)")
      .def(
          "add_chain",
          [](IkArmature& a, const IkChain& chain, int priority) {
            if (priority < 0) throwUsage("priority: expected >= 0, found " + std::to_string(priority));
            a.chains.push_back({chain, priority});
            return a.chains.size() - 1;
          },
          py::arg("chain"), py::arg("priority") = 0, "Appends a chain (a copy) and returns its index.")
      .def(
          "find_chain",
          [](const IkArmature& a, const std::string& name) {
            for (size_t i = 0; i < a.chains.size(); ++i) {
              if (a.chains[i].chain.name == name) return static_cast<int>(i);
            }
            return -1;
          },
          py::arg("name"), "Index of the chain called name, or -1.")
      .def_property_readonly(
          "chain_names",
          [](const IkArmature& a) {
            std::vector<std::string> names;
            for (const ArmatureChain& c : a.chains) names.push_back(c.chain.name);
            return names;
          },
          "list[str], in chain order")
      .def(
          "solve_order", [](const IkArmature& a) { return solveOrder(a); },
          "The chain indices in the order actually used.")
      .def(
          "validate",
          [](const IkArmature& a, const Skeleton& skeleton) { check(validateArmature(skeleton, a)); },
          py::arg("skeleton"),
          "Raises UsageError naming the chain ('chains/2') or setting that does not fit skeleton.")
      .def("__len__", [](const IkArmature& a) { return a.chains.size(); })
      .def(
          "copy", [](const IkArmature& a) { return a; }, "A copy.")
      .def("__copy__", [](const IkArmature& a) { return a; })
      .def(
          "__deepcopy__", [](const IkArmature& a, py::dict) { return a; }, py::arg("memo"))
      .def("__repr__", [](const IkArmature& a) {
        return "<rigforge.IkArmature '" + a.name + "': " + std::to_string(a.chains.size()) + " chains, " +
               toString(a.mode) + ">";
      });

  module.def(
      "load_armature",
      [](const std::string& path, const Skeleton& skeleton) {
        ArmatureFile file = unwrapText(withoutGil([&] { return loadArmature(path, skeleton); }));
        warnEachText(file.warnings);
        return file.armature;
      },
      py::arg("path"), py::arg("skeleton"),
      "Reads an 'ik-armature' JSON file against skeleton (the file names joints; angles in degrees there, "
      "radians here). Unknown keys are issued as rigforge.Warning. Errors carry .file and the JSON path in "
      ".location.");
  module.def(
      "parse_armature",
      [](const std::string& text, const Skeleton& skeleton, const std::string& name) {
        ArmatureFile file = unwrapText(parseArmature(text, name, skeleton));
        warnEachText(file.warnings);
        return file.armature;
      },
      py::arg("text"), py::arg("skeleton"), py::arg("name") = "<string>",
      "The same from the document's text; name stands for the file in errors.");
  module.def(
      "armature_to_text",
      [](const IkArmature& armature, const Skeleton& skeleton) {
        return unwrap(armatureToText(armature, skeleton));
      },
      py::arg("armature"), py::arg("skeleton"),
      "The 'ik-armature' document text (validated against skeleton, whose joint names it writes).");
  module.def(
      "save_armature",
      [](const IkArmature& armature, const std::string& path, const Skeleton& skeleton) {
        check(withoutGil([&] { return saveArmature(armature, path, skeleton); }));
      },
      py::arg("armature"), py::arg("path"), py::arg("skeleton"), "Writes the document atomically.");

  py::class_<ArmatureOutcome>(module, "ArmatureSolveSummary",
                              "What one armature solve achieved as a whole, with each chain's SolveResult.")
      .def_property_readonly(
          "iterations", [](const ArmatureOutcome& o) { return o.summary.iterations; },
          "int: passes (sequential, priority) or iterations (multi-fabrik, jacobian)")
      .def_property_readonly(
          "max_position_error", [](const ArmatureOutcome& o) { return o.summary.maxPositionError; },
          "float, metres: worst effector position error over the chains with weight > 0")
      .def_property_readonly(
          "max_orientation_error", [](const ArmatureOutcome& o) { return o.summary.maxOrientationError; },
          "float, radians: worst orientation error over those chains")
      .def_property_readonly(
          "converged", [](const ArmatureOutcome& o) { return o.summary.converged; },
          "bool: every chain with weight > 0 within its tolerances")
      .def_property_readonly(
          "chains", [](const ArmatureOutcome& o) { return o.chains; },
          "list[SolveResult], one per chain in chain order")
      .def("__repr__", [](const ArmatureOutcome& o) {
        return "<rigforge.ArmatureSolveSummary " +
               std::string(o.summary.converged ? "converged" : "not converged") + " after " +
               std::to_string(o.summary.iterations) + ", max position error " +
               number(o.summary.maxPositionError) + " m>";
      });

  constexpr const char* kTargets =
      "targets: one per chain, in chain order (a sequence of IkTarget or (3,) positions, or a (C, 3) array, "
      "metres, "
      "model space), or a dict {chain name: target} naming every chain.";
  py::class_<BoundArmatureSolver>(
      module, "ArmatureSolver",
      "An IkArmature bound to a skeleton (both copied), solving every chain at once in "
      "the armature's mode; deterministic, never writes NaN. Chains of weight 0 are "
      "carried along, not solved.")
      .def(py::init<const Skeleton&, const IkArmature&, const std::optional<Pose>&>(), py::arg("skeleton"),
           py::arg("armature"), py::kw_only(), py::arg("reference_pose") = py::none(),
           "Checks and binds the armature (UsageError naming the chain otherwise). reference_pose: the pose "
           "the "
           "jacobian mode's null-space task pulls towards (default: the rest pose).")
      .def("set_reference_pose", &BoundArmatureSolver::setReference, py::arg("pose"),
           "The pose the null-space task (jacobian mode, null_space_gain > 0) pulls towards.")
      .def_property_readonly(
          "chain_count", [](const BoundArmatureSolver& s) { return s.armature.chains.size(); },
          "int: chains of the bound armature (targets needed per solve)")
      .def_property_readonly(
          "armature", [](const BoundArmatureSolver& s) { return s.armature; }, "IkArmature (a copy)")
      .def("solve", &BoundArmatureSolver::solve, py::arg("pose"), py::arg("targets"),
           py::arg("parameters") = py::none(),
           (std::string(
                "Moves the armature's chains in pose towards targets under parameters (SolveParameters, "
                "default when None). ") +
            kTargets +
            " Returns (summary, solved): an ArmatureSolveSummary and the solved pose as a new Pose (the pose "
            "passed in is left untouched). Runs without the GIL.")
               .c_str())
      .def("solve_frames", &BoundArmatureSolver::solveFrames, py::arg("poses"), py::arg("targets"),
           py::arg("parameters") = py::none(), py::kw_only(), py::arg("progress") = py::none(),
           "Solves F frames: targets holds one entry per frame, each as solve() takes it (or an (F, C, 3) "
           "array); "
           "poses is a list of F start poses or one Pose every frame starts from. Returns (summaries, "
           "solved): F "
           "ArmatureSolveSummary and F new Poses. Runs without the GIL; progress(fraction, stage) -> bool | "
           "None "
           "is called every ~1 % and False cancels (CancelledError).");

  module.def(
      "solve_armature",
      [](const Skeleton& skeleton, const IkArmature& armature, const Pose& pose, const py::object& targets,
         const std::optional<SolveParameters>& parameters, const std::optional<Pose>& reference) {
        requirePose(skeleton, pose, "pose");
        BoundArmatureSolver bound(skeleton, armature, reference);
        return bound.solve(pose, targets, parameters);
      },
      py::arg("skeleton"), py::arg("armature"), py::arg("pose"), py::arg("targets"),
      py::arg("parameters") = py::none(), py::kw_only(), py::arg("reference_pose") = py::none(),
      (std::string("Solves every chain of armature on skeleton in pose at once, in the armature's mode. ") +
       kTargets +
       " Returns (summary, solved): an ArmatureSolveSummary (with .chains, one SolveResult each) and the "
       "solved "
       "pose as a new Pose (the pose passed in is left untouched). Runs without the GIL. Use ArmatureSolver "
       "to "
       "solve many poses.")
          .c_str());
}

}  // namespace

void bindIk(py::module_& module) {
  bindSolverSettings(module);
  bindSolveTypes(module);
  bindConstraints(module);
  bindChains(module);
  bindSolvers(module);
  bindArmatures(module);
}

}  // namespace rigforge::python
