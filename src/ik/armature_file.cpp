#include "rigforge/ik/armature_file.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

#include "rigforge/document/atomic_file.hpp"
#include "rigforge/document/json_document.hpp"

namespace rigforge {
namespace {

using nlohmann::json;

constexpr double kDegrees = 180.0 / std::numbers::pi;

std::string inQuotes(const std::string& text) { return "\"" + text + "\""; }

// Reads one armature document, remembering the file name for errors and collecting unknown keys.
class ArmatureReader {
 public:
  ArmatureReader(const std::string& file, const Skeleton& skeleton) : file_(file), skeleton_(skeleton) {}

  Result<ArmatureFile> read(const json& body) {
    ArmatureFile out;
    JsonFieldReader top(body, "", file_);
    top.get<std::string>("rigforge", "");
    top.get<int>("version", 1);
    out.armature.name = top.get<std::string>("name", "");
    const std::string mode = top.get<std::string>("mode", "sequential");
    if (!top.status()) return top.status().error();
    if (const auto parsed = parseArmatureMode(mode)) {
      out.armature.mode = *parsed;
    } else {
      std::string names;
      for (const ArmatureMode each : allArmatureModes())
        names += (names.empty() ? "" : ", ") + inQuotes(std::string(toString(each)));
      return error("/mode", "expected one of [" + names + "], found " + inQuotes(mode));
    }
    if (body.contains("settings")) {
      if (Status status = readSettings(body["settings"], out.armature.settings); !status)
        return status.error();
    }
    top.get<json>("settings", json::object());
    const json chains = top.require<json>("chains");
    if (!top.status()) return top.status().error();
    if (!chains.is_array()) return error("/chains", "expected an array of chains, found " + chains.dump());
    for (size_t c = 0; c < chains.size(); ++c) {
      Result<ArmatureChain> chain = readChain(chains[c], "/chains/" + std::to_string(c));
      if (!chain) return chain.error();
      for (const ArmatureChain& earlier : out.armature.chains) {
        if (earlier.chain.name == chain->chain.name) {
          return error("/chains/" + std::to_string(c) + "/name",
                       "expected a unique chain name, found " + inQuotes(chain->chain.name) + " twice");
        }
      }
      out.armature.chains.push_back(std::move(*chain));
    }
    const json order = top.get<json>("order", json::array());
    if (!top.status()) return top.status().error();
    if (!order.is_array()) return error("/order", "expected an array of chain names, found " + order.dump());
    for (size_t i = 0; i < order.size(); ++i) {
      const std::string place = "/order/" + std::to_string(i);
      if (!order[i].is_string()) return error(place, "expected a chain name, found " + order[i].dump());
      const std::string name = order[i].get<std::string>();
      int found = -1;
      for (size_t c = 0; c < out.armature.chains.size(); ++c) {
        if (out.armature.chains[c].chain.name == name) found = static_cast<int>(c);
      }
      if (found < 0)
        return error(place, "expected the name of a chain of this file, found " + inQuotes(name));
      out.armature.order.push_back(found);
    }
    noteUnknown(top);
    if (Status status = validateArmature(skeleton_, out.armature); !status) {
      // In a file the armature is bad data, not bad usage.
      Error failure = status.error();
      failure.code = ErrorCode::kInvalidData;
      failure.file = file_;
      failure.location = "/" + failure.location;
      return failure;
    }
    out.warnings = std::move(warnings_);
    return out;
  }

 private:
  Error error(const std::string& path, const std::string& message) const {
    return makeError(ErrorCode::kInvalidData, message, file_, path);
  }

  void noteUnknown(const JsonFieldReader& reader) {
    for (const std::string& key : reader.unknownKeys()) warnings_.push_back(key + ": unknown key ignored");
  }

  Status readSettings(const json& object, ArmatureSettings& settings) {
    JsonFieldReader reader(object, "/settings", file_);
    settings.passes = reader.get<int>("passes", settings.passes);
    settings.damping = reader.get<double>("damping", settings.damping);
    settings.maxStepAngle = reader.get<double>("maxStepAngle", settings.maxStepAngle);
    settings.nullSpaceGain = reader.get<double>("nullSpaceGain", settings.nullSpaceGain);
    if (!reader.status()) return reader.status();
    noteUnknown(reader);
    return {};
  }

  Result<int> jointNamed(const json& value, const std::string& path) const {
    if (!value.is_string()) return error(path, "expected a joint name, found " + value.dump());
    const int joint = skeleton_.findJoint(value.get<std::string>());
    if (joint < 0) {
      return error(path,
                   "expected a joint of skeleton " + inQuotes(skeleton_.name) + ", found " + value.dump());
    }
    return joint;
  }

  Result<ArmatureChain> readChain(const json& object, const std::string& path) {
    JsonFieldReader reader(object, path, file_);
    if (!reader.status()) return reader.status().error();
    const std::string root = reader.require<std::string>("root");
    const std::string effector = reader.require<std::string>("effector");
    if (!reader.status()) return reader.status().error();
    if (Result<int> joint = jointNamed(object["root"], path + "/root"); !joint) return joint.error();
    if (Result<int> joint = jointNamed(object["effector"], path + "/effector"); !joint) return joint.error();
    Result<IkChain> made = makeChain(skeleton_, root, effector);
    if (!made) return error(path + "/effector", made.error().message);
    ArmatureChain entry;
    entry.chain = std::move(*made);
    entry.chain.name = reader.get<std::string>("name", entry.chain.name);
    const std::string solver = reader.get<std::string>("solver", std::string(toString(entry.chain.solver)));
    entry.chain.weight = reader.get<float>("weight", entry.chain.weight);
    entry.priority = reader.get<int>("priority", entry.priority);
    const json parameters = reader.get<json>("parameters", json::object());
    const json constraints = reader.get<json>("constraints", json::array());
    if (!reader.status()) return reader.status().error();
    if (const auto kind = parseSolverKind(solver)) {
      entry.chain.solver = *kind;
    } else {
      std::string names;
      for (const SolverKind each : allSolverKinds())
        names += (names.empty() ? "" : ", ") + inQuotes(std::string(toString(each)));
      return error(path + "/solver", "expected one of [" + names + "], found " + inQuotes(solver));
    }
    if (!std::isfinite(entry.chain.weight) || entry.chain.weight < 0.0f) {
      return error(path + "/weight", "expected a finite weight ≥ 0, found " + object["weight"].dump());
    }
    if (entry.priority < 0) {
      return error(path + "/priority", "expected a priority ≥ 0, found " + std::to_string(entry.priority));
    }
    if (!parameters.is_object()) {
      return error(path + "/parameters",
                   "expected an object of solver parameters, found " + parameters.dump());
    }
    for (const auto& item : parameters.items()) {
      const std::string place = path + "/parameters/" + item.key();
      Result<std::string> text = parameterText(item.value(), place);
      if (!text) return text.error();
      if (Status status = setSolverParameter(entry.chain.settings, item.key(), *text); !status) {
        return error(place, status.error().message);
      }
    }
    if (!constraints.is_array()) {
      return error(path + "/constraints", "expected an array of constraints, found " + constraints.dump());
    }
    for (size_t i = 0; i < constraints.size(); ++i) {
      Result<JointConstraint> constraint =
          readConstraint(constraints[i], entry.chain, path + "/constraints/" + std::to_string(i));
      if (!constraint) return constraint.error();
      entry.chain.constraints.push_back(*constraint);
    }
    noteUnknown(reader);
    return entry;
  }

  Result<std::string> parameterText(const json& value, const std::string& path) const {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return std::string(value.get<bool>() ? "true" : "false");
    if (value.is_number()) return value.dump();
    if (value.is_array()) {
      std::string text;
      for (const json& element : value) {
        if (!element.is_number()) return error(path, "expected an array of numbers, found " + value.dump());
        text += (text.empty() ? "" : ",") + element.dump();
      }
      return text;
    }
    return error(path, "expected a number, a boolean, a name or an array of numbers, found " + value.dump());
  }

  Result<JointConstraint> readConstraint(const json& object, const IkChain& chain, const std::string& path) {
    JsonFieldReader reader(object, path, file_);
    if (!reader.status()) return reader.status().error();
    reader.require<std::string>("joint");
    const std::string kind = reader.require<std::string>("kind");
    const std::vector<float> axis = reader.get<std::vector<float>>("axis", {});
    JointConstraint constraint;
    const double cone = reader.get<double>("cone", constraint.coneAngle * kDegrees);
    const double low = reader.get<double>("min", constraint.minAngle * kDegrees);
    const double high = reader.get<double>("max", constraint.maxAngle * kDegrees);
    if (!reader.status()) return reader.status().error();
    Result<int> joint = jointNamed(object["joint"], path + "/joint");
    if (!joint) return joint.error();
    if (std::find(chain.joints.begin(), chain.joints.end(), *joint) == chain.joints.end()) {
      return error(path + "/joint",
                   "expected a joint of chain " + inQuotes(chain.name) + ", found " + object["joint"].dump());
    }
    constraint.joint = *joint;
    const std::optional<ConstraintKind> parsedKind = parseConstraintKind(kind);
    if (!parsedKind) {
      return error(path + "/kind",
                   "expected one of [\"ball-socket\", \"hinge\", \"twist\"], found " + inQuotes(kind));
    }
    constraint.kind = *parsedKind;
    if (!axis.empty()) {
      if (axis.size() != 3)
        return error(path + "/axis", "expected 3 numbers, found " + object["axis"].dump());
      constraint.axis = Vec3(axis[0], axis[1], axis[2]);
    }
    constraint.coneAngle = static_cast<float>(cone / kDegrees);
    constraint.minAngle = static_cast<float>(low / kDegrees);
    constraint.maxAngle = static_cast<float>(high / kDegrees);
    if (Status status = validateConstraint(constraint); !status) {
      const std::string field = status.error().location;
      const std::string key = field == "constraint.coneAngle"  ? "cone"
                              : field == "constraint.minAngle" ? "min"
                              : field == "constraint.maxAngle" ? "max"
                                                               : "axis";
      return error(path + "/" + key, status.error().message);
    }
    noteUnknown(reader);
    return constraint;
  }

  std::string file_;
  const Skeleton& skeleton_;
  std::vector<std::string> warnings_;
};

// A parameter's text as the JSON value a person would write: a boolean, a number, an array or a name.
json parameterValue(const std::string& text) {
  if (text == "true" || text == "false") return text == "true";
  const auto number = [](std::string_view part, double& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc() && end == part.data() + part.size();
  };
  double value = 0.0;
  if (number(text, value)) return value;
  if (text.find(',') != std::string::npos) {
    json array = json::array();
    size_t start = 0;
    while (start <= text.size()) {
      const size_t comma = std::min(text.find(',', start), text.size());
      if (!number(std::string_view(text).substr(start, comma - start), value)) return text;
      array.push_back(value);
      start = comma + 1;
    }
    return array;
  }
  return text;
}

}  // namespace

Result<ArmatureFile> parseArmature(std::string_view text, const std::string& nameForErrors,
                                   const Skeleton& skeleton) {
  Result<JsonDocument> document = parseJsonDocument(text, nameForErrors, "ik-armature", kArmatureFileVersion);
  if (!document) return document.error();
  return ArmatureReader(nameForErrors, skeleton).read(document->body);
}

Result<ArmatureFile> loadArmature(const std::string& path, const Skeleton& skeleton) {
  Result<std::string> text = readFileText(path);
  if (!text) return text.error();
  return parseArmature(*text, path, skeleton);
}

Result<std::string> armatureToText(const IkArmature& armature, const Skeleton& skeleton) {
  if (Status status = validateArmature(skeleton, armature); !status) return status.error();
  JsonDocument document;
  document.kind = "ik-armature";
  document.version = kArmatureFileVersion;
  json& body = document.body;
  body = json::object();
  body["name"] = armature.name;
  body["mode"] = std::string(toString(armature.mode));
  body["settings"] = {{"passes", armature.settings.passes},
                      {"damping", armature.settings.damping},
                      {"maxStepAngle", armature.settings.maxStepAngle},
                      {"nullSpaceGain", armature.settings.nullSpaceGain}};
  json chains = json::array();
  const SolverSettings defaults;
  for (const ArmatureChain& entry : armature.chains) {
    const IkChain& chain = entry.chain;
    json object = {{"name", chain.name},
                   {"root", skeleton.jointNames[chain.joints.front()]},
                   {"effector", skeleton.jointNames[chain.joints.back()]},
                   {"solver", std::string(toString(chain.solver))},
                   {"weight", chain.weight},
                   {"priority", entry.priority}};
    json parameters = json::object();
    for (const SolverParameterInfo& info : solverParameters()) {
      const std::string value = getSolverParameter(chain.settings, info.name);
      if (value != getSolverParameter(defaults, info.name)) {
        parameters[std::string(info.name)] = parameterValue(value);
      }
    }
    object["parameters"] = parameters;
    json constraints = json::array();
    for (const JointConstraint& constraint : chain.constraints) {
      json limit = {{"joint", skeleton.jointNames[constraint.joint]}, {"kind", toString(constraint.kind)}};
      if (constraint.axis.squaredNorm() > 0.0f) {
        limit["axis"] = {constraint.axis.x(), constraint.axis.y(), constraint.axis.z()};
      }
      if (constraint.kind == ConstraintKind::kBallSocket) {
        limit["cone"] = constraint.coneAngle * kDegrees;
      } else {
        limit["min"] = constraint.minAngle * kDegrees;
        limit["max"] = constraint.maxAngle * kDegrees;
      }
      constraints.push_back(limit);
    }
    object["constraints"] = constraints;
    chains.push_back(object);
  }
  body["chains"] = chains;
  json order = json::array();
  for (const int c : solveOrder(armature)) order.push_back(armature.chains[c].chain.name);
  body["order"] = order;
  return document.dump();
}

Status saveArmature(const IkArmature& armature, const std::string& path, const Skeleton& skeleton) {
  Result<std::string> text = armatureToText(armature, skeleton);
  if (!text) return text.error();
  return writeFileAtomically(path, *text);
}

}  // namespace rigforge
