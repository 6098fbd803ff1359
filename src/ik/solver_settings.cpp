#include "rigforge/ik/solver_settings.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>

namespace rigforge {
namespace {

constexpr std::array<SolverParameterInfo, 12> kParameters{{
    {"maxStepAngle", "Jacobian family: largest joint rotation per iteration, radians (> 0)"},
    {"singularValueCutoff",
     "pseudo-inverse: singular values below this fraction of the largest are dropped, [0, 1)"},
    {"damping", "damped least squares: damping λ, metres (≥ 0)"},
    {"adaptiveDamping", "damped least squares: scale λ with the remaining error (true/false)"},
    {"sdlsMaxAngle", "selectively damped least squares: γ_max, radians (> 0)"},
    {"ccdMaxAngle", "CCD: largest rotation of one joint per iteration, radians (> 0)"},
    {"poleVector", "two-bone: model-space point x,y,z the middle joint bends towards (0,0,0: keep the bend)"},
    {"softReach", "two-bone: fraction of the reach over which full extension eases out, [0, 0.5)"},
    {"hybridFirst", "hybrid: solver whose pose gets weight 1 - blend"},
    {"hybridSecond", "hybrid: solver whose pose gets weight blend, also used for the clean-up"},
    {"hybridBlend", "hybrid: interpolation factor between the two poses, [0, 1]"},
    {"hybridCleanupIterations", "hybrid: iterations of the second solver after blending (≥ 0)"},
}};

Status badValue(std::string_view name, std::string_view expected, std::string_view value) {
  return makeError(ErrorCode::kUsage,
                   "expected " + std::string(expected) + ", found \"" + std::string(value) + "\"", {},
                   "parameter " + std::string(name));
}

bool parseDouble(std::string_view text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

Status setDouble(double& field, std::string_view name, std::string_view value, double low, double high,
                 bool lowOpen, bool highOpen, std::string_view expected) {
  double parsed = 0.0;
  if (!parseDouble(value, parsed) || parsed < low || parsed > high || (lowOpen && parsed == low) ||
      (highOpen && parsed == high)) {
    return badValue(name, expected, value);
  }
  field = parsed;
  return {};
}

Status setVector(Vec3& field, std::string_view name, std::string_view value) {
  Vec3 parsed;
  std::string_view rest = value;
  for (int axis = 0; axis < 3; ++axis) {
    const size_t comma = rest.find(',');
    const std::string_view part = axis < 2 ? rest.substr(0, comma) : rest;
    double component = 0.0;
    if ((axis < 2 && comma == std::string_view::npos) || !parseDouble(part, component)) {
      return badValue(name, "three finite numbers x,y,z", value);
    }
    parsed[axis] = static_cast<float>(component);
    if (axis < 2) rest = rest.substr(comma + 1);
  }
  field = parsed;
  return {};
}

Status setKind(SolverKind& field, std::string_view name, std::string_view value) {
  const std::optional<SolverKind> kind = parseSolverKind(value);
  if (!kind || *kind == SolverKind::kHybrid) {
    return badValue(name, "a solver name other than hybrid (fabrik, dls, ccd-backward, …)", value);
  }
  field = *kind;
  return {};
}

std::string formatDouble(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

std::span<const SolverParameterInfo> solverParameters() { return kParameters; }

Status setSolverParameter(SolverSettings& settings, std::string_view name, std::string_view value) {
  constexpr double kHuge = 1e300;
  if (name == "maxStepAngle") {
    return setDouble(settings.maxStepAngle, name, value, 0.0, kHuge, true, false, "an angle > 0 radians");
  }
  if (name == "singularValueCutoff") {
    return setDouble(settings.singularValueCutoff, name, value, 0.0, 1.0, false, true,
                     "a fraction in [0, 1)");
  }
  if (name == "damping") {
    return setDouble(settings.damping, name, value, 0.0, kHuge, false, false, "a damping ≥ 0 metres");
  }
  if (name == "adaptiveDamping") {
    if (value != "true" && value != "false") return badValue(name, "true or false", value);
    settings.adaptiveDamping = value == "true";
    return {};
  }
  if (name == "sdlsMaxAngle") {
    return setDouble(settings.sdlsMaxAngle, name, value, 0.0, kHuge, true, false, "an angle > 0 radians");
  }
  if (name == "ccdMaxAngle") {
    return setDouble(settings.ccdMaxAngle, name, value, 0.0, kHuge, true, false, "an angle > 0 radians");
  }
  if (name == "poleVector") return setVector(settings.poleVector, name, value);
  if (name == "softReach") {
    return setDouble(settings.softReach, name, value, 0.0, 0.5, false, true, "a fraction in [0, 0.5)");
  }
  if (name == "hybridFirst") return setKind(settings.hybridFirst, name, value);
  if (name == "hybridSecond") return setKind(settings.hybridSecond, name, value);
  if (name == "hybridBlend") {
    return setDouble(settings.hybridBlend, name, value, 0.0, 1.0, false, false, "a factor in [0, 1]");
  }
  if (name == "hybridCleanupIterations") {
    int parsed = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), parsed);
    if (ec != std::errc() || ptr != value.data() + value.size() || parsed < 0) {
      return badValue(name, "a whole number ≥ 0", value);
    }
    settings.hybridCleanupIterations = parsed;
    return {};
  }
  std::string known;
  for (const SolverParameterInfo& info : kParameters) {
    known += known.empty() ? "" : ", ";
    known += info.name;
  }
  return makeError(ErrorCode::kUsage, "expected one of " + known + ", found \"" + std::string(name) + "\"",
                   {}, "parameter name");
}

std::string getSolverParameter(const SolverSettings& settings, std::string_view name) {
  if (name == "maxStepAngle") return formatDouble(settings.maxStepAngle);
  if (name == "singularValueCutoff") return formatDouble(settings.singularValueCutoff);
  if (name == "damping") return formatDouble(settings.damping);
  if (name == "adaptiveDamping") return settings.adaptiveDamping ? "true" : "false";
  if (name == "sdlsMaxAngle") return formatDouble(settings.sdlsMaxAngle);
  if (name == "ccdMaxAngle") return formatDouble(settings.ccdMaxAngle);
  if (name == "poleVector") {
    return formatDouble(settings.poleVector.x()) + "," + formatDouble(settings.poleVector.y()) + "," +
           formatDouble(settings.poleVector.z());
  }
  if (name == "softReach") return formatDouble(settings.softReach);
  if (name == "hybridFirst") return std::string(toString(settings.hybridFirst));
  if (name == "hybridSecond") return std::string(toString(settings.hybridSecond));
  if (name == "hybridBlend") return formatDouble(settings.hybridBlend);
  if (name == "hybridCleanupIterations") return std::to_string(settings.hybridCleanupIterations);
  return {};
}

}  // namespace rigforge
