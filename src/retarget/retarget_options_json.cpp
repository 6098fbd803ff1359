#include "rigforge/retarget/retarget_options_json.hpp"

#include <charconv>
#include <functional>

#include "rigforge/document/json_document.hpp"

namespace rigforge {
namespace {

using nlohmann::json;

// Reads one nested object with `read` and fails on the first bad or unknown key.
class OptionsReader {
 public:
  explicit OptionsReader(std::string file) : file_(std::move(file)) {}

  Status object(const json& value, const std::string& path,
                const std::function<void(JsonFieldReader&)>& read) {
    if (!value.is_object())
      return makeError(ErrorCode::kInvalidData, "expected an object, found " + value.dump(), file_, path);
    JsonFieldReader reader(value, path, file_);
    read(reader);
    if (!reader.status()) return reader.status();
    if (!status_) return status_;
    if (const std::vector<std::string> unknown = reader.unknownKeys(); !unknown.empty())
      return makeError(ErrorCode::kInvalidData, "expected a retarget option, found an unknown key", file_,
                       unknown.front());
    return {};
  }

  // A nested object at `key`, read when present.
  void child(JsonFieldReader& reader, const std::string& key,
             const std::function<void(JsonFieldReader&)>& read) {
    const json value = reader.get<json>(key, json());
    if (value.is_null() || !status_) return;
    status_ = object(value, reader.pathOf(key), read);
  }

  // An enum at `key` parsed by `parse`; `expected` lists the names for the message.
  template <typename T, typename Parse>
  void name(JsonFieldReader& reader, const std::string& key, T& field, Parse parse, const char* expected) {
    const std::string text = reader.get<std::string>(key, std::string());
    if (text.empty() || !status_) return;
    if (const auto parsed = parse(text)) {
      field = *parsed;
      return;
    }
    fail(reader.pathOf(key), std::string("expected ") + expected + ", found '" + text + "'");
  }

  void settings(JsonFieldReader& reader, const std::string& key, SolverSettings& settings) {
    const json value = reader.get<json>(key, json());
    if (value.is_null() || !status_) return;
    const std::string path = reader.pathOf(key);
    if (!value.is_object())
      return fail(path, "expected an object of solver parameters, found " + value.dump());
    for (const auto& [parameter, setting] : value.items()) {
      if (Status status = setSolverParameter(settings, parameter, textOf(setting)); !status)
        return fail(path + "/" + parameter, status.error().message);
    }
  }

  void fail(const std::string& path, const std::string& message) {
    if (status_) status_ = makeError(ErrorCode::kInvalidData, message, file_, path);
  }
  const Status& status() const { return status_; }

 private:
  static std::string textOf(const json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (!value.is_array()) return value.dump();
    std::string joined;
    for (const json& item : value) joined += (joined.empty() ? "" : ",") + item.dump();
    return joined;
  }

  std::string file_;
  Status status_;
};

void readIk(OptionsReader& in, JsonFieldReader& r, IkCleanupOptions& ik) {
  ik.enabled = r.get<bool>("enabled", ik.enabled);
  std::optional<SolverKind> solver;
  in.name(r, "solver", solver, parseSolverKind, "a solver name (two-bone, fabrik, dls, ccd, …)");
  if (solver) ik.solver = solver;
  in.name(r, "otherSolver", ik.otherSolver, parseSolverKind, "a solver name (two-bone, fabrik, dls, ccd, …)");
  in.settings(r, "settings", ik.settings);
  in.child(r, "parameters", [&](JsonFieldReader& p) {
    ik.parameters.maxIterations = p.get<int>("maxIterations", ik.parameters.maxIterations);
    ik.parameters.tolerance = p.get<double>("tolerance", ik.parameters.tolerance);
    ik.parameters.orientationTolerance =
        p.get<double>("orientationTolerance", ik.parameters.orientationTolerance);
    ik.parameters.minProgress = p.get<double>("minProgress", ik.parameters.minProgress);
  });
  ik.warmStart = r.get<bool>("warmStart", ik.warmStart);
  ik.spine = r.get<bool>("spine", ik.spine);
  ik.keepEffectorOrientation = r.get<bool>("keepEffectorOrientation", ik.keepEffectorOrientation);
  const json byKind = r.get<json>("byKind", json());
  if (byKind.is_null()) return;
  if (!byKind.is_object()) return in.fail(r.pathOf("byKind"), "expected an object keyed by chain kind");
  for (const auto& [kindName, entry] : byKind.items()) {
    const std::string path = r.pathOf("byKind") + "/" + kindName;
    const std::optional<LimbKind> kind = parseLimbKind(kindName);
    if (!kind) return in.fail(path, "expected a chain kind (leg, arm, spine, neck, finger, tail, other)");
    ChainKindIk chosen{*kind, std::nullopt, std::nullopt};
    const Status status = in.object(entry, path, [&](JsonFieldReader& k) {
      in.name(k, "solver", chosen.solver, parseSolverKind, "a solver name (two-bone, fabrik, dls, ccd, …)");
      if (k.get<json>("settings", json()).is_null()) return;
      SolverSettings settings = ik.settings;
      in.settings(k, "settings", settings);
      chosen.settings = settings;
    });
    if (!status) return in.fail(status.error().location, status.error().message);
    ik.byKind.push_back(chosen);
  }
}

void readContacts(JsonFieldReader& r, ContactOptions& c) {
  c.enabled = r.get<bool>("enabled", c.enabled);
  c.heightOn = r.get<float>("heightOn", c.heightOn);
  c.heightOff = r.get<float>("heightOff", c.heightOff);
  c.speedOn = r.get<float>("speedOn", c.speedOn);
  c.speedOff = r.get<float>("speedOff", c.speedOff);
  c.minDuration = r.get<float>("minDuration", c.minDuration);
  c.blendTime = r.get<float>("blendTime", c.blendTime);
  c.clampToFloor = r.get<bool>("clampToFloor", c.clampToFloor);
  c.lowerToReach = r.get<bool>("lowerToReach", c.lowerToReach);
  c.mapFloor = r.get<bool>("mapFloor", c.mapFloor);
}

// A solver parameter's text as JSON: a whole number, a number or a boolean when it reads as one, else the
// text.
json settingValue(const std::string& text) {
  if (text == "true" || text == "false") return text == "true";
  long long whole = 0;
  if (const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), whole);
      error == std::errc() && end == text.data() + text.size())
    return whole;
  double number = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (error == std::errc() && end == text.data() + text.size()) return number;
  return text;
}

json settingsJson(const SolverSettings& settings) {
  json out = json::object();
  for (const SolverParameterInfo& info : solverParameters()) {
    const std::string name(info.name);
    out[name] = settingValue(getSolverParameter(settings, name));
  }
  return out;
}

}  // namespace

Status readRetargetOptions(const json& object, const std::string& path, const std::string& file,
                           RetargetOptions& options) {
  OptionsReader in(file);
  RetargetOptions read = options;
  const Status status = in.object(object, path, [&](JsonFieldReader& r) {
    read.alignBodyFrames = r.get<bool>("alignBodyFrames", read.alignBodyFrames);
    read.restAlignment = r.get<bool>("restAlignment", read.restAlignment);
    in.name(r, "indexing", read.indexing, parseJointIndexing, "index, arc-length or nearest");
    read.keyJointAnchors = r.get<bool>("keyJointAnchors", read.keyJointAnchors);
    in.child(r, "root", [&](JsonFieldReader& root) {
      read.root.inPlace = root.get<bool>("inPlace", read.root.inPlace);
      read.root.rootScale = root.get<float>("rootScale", read.root.rootScale);
    });
    read.limbScale = r.get<float>("limbScale", read.limbScale);
    const json byLabel = r.get<json>("limbScaleByLabel", json::object());
    if (!byLabel.is_object())
      in.fail(r.pathOf("limbScaleByLabel"), "expected an object of chain labels and scales");
    for (auto entry = byLabel.begin(); byLabel.is_object() && entry != byLabel.end(); ++entry) {
      const std::optional<LimbLabel> label = parseLimbLabel(entry.key());
      if (!label || !entry.value().is_number()) {
        in.fail(r.pathOf("limbScaleByLabel") + "/" + entry.key(),
                "expected a chain label (arm.L, leg.R, spine…) with a number");
        break;
      }
      read.limbScaleByLabel.emplace_back(*label, entry.value().get<float>());
    }
    in.child(r, "ik", [&](JsonFieldReader& ik) { readIk(in, ik, read.ik); });
    in.child(r, "contacts", [&](JsonFieldReader& contacts) { readContacts(contacts, read.contacts); });
    in.child(r, "smoothing", [&](JsonFieldReader& smoothing) {
      read.smoothing.enabled = smoothing.get<bool>("enabled", read.smoothing.enabled);
      read.smoothing.sigma = smoothing.get<float>("sigma", read.smoothing.sigma);
    });
    in.child(r, "bake", [&](JsonFieldReader& bake) {
      read.bake.fps = bake.get<float>("fps", read.bake.fps);
      read.bake.clipName = bake.get<std::string>("clipName", read.bake.clipName);
      read.bake.keepTargetClips = bake.get<bool>("keepTargetClips", read.bake.keepTargetClips);
      read.bake.recordPoses = bake.get<bool>("recordPoses", read.bake.recordPoses);
    });
  });
  if (!status) return status;
  if (!in.status()) return in.status();
  options = std::move(read);
  return {};
}

json toJson(const RetargetOptions& options) {
  json byLabel = json::object();
  for (const auto& [label, scale] : options.limbScaleByLabel) byLabel[toString(label)] = scale;
  json byKind = json::object();
  for (const ChainKindIk& entry : options.ik.byKind) {
    json chosen = json::object();
    if (entry.solver) chosen["solver"] = toString(*entry.solver);
    if (entry.settings) chosen["settings"] = settingsJson(*entry.settings);
    byKind[toString(entry.kind)] = chosen;
  }
  const IkCleanupOptions& ik = options.ik;
  json ikJson = {{"enabled", ik.enabled},
                 {"otherSolver", toString(ik.otherSolver)},
                 {"settings", settingsJson(ik.settings)},
                 {"parameters",
                  {{"maxIterations", ik.parameters.maxIterations},
                   {"tolerance", ik.parameters.tolerance},
                   {"orientationTolerance", ik.parameters.orientationTolerance},
                   {"minProgress", ik.parameters.minProgress}}},
                 {"warmStart", ik.warmStart},
                 {"spine", ik.spine},
                 {"keepEffectorOrientation", ik.keepEffectorOrientation},
                 {"byKind", byKind}};
  if (ik.solver) ikJson["solver"] = toString(*ik.solver);
  const ContactOptions& c = options.contacts;
  return {{"alignBodyFrames", options.alignBodyFrames},
          {"restAlignment", options.restAlignment},
          {"indexing", toString(options.indexing)},
          {"keyJointAnchors", options.keyJointAnchors},
          {"root", {{"inPlace", options.root.inPlace}, {"rootScale", options.root.rootScale}}},
          {"limbScale", options.limbScale},
          {"limbScaleByLabel", byLabel},
          {"ik", ikJson},
          {"contacts",
           {{"enabled", c.enabled},
            {"heightOn", c.heightOn},
            {"heightOff", c.heightOff},
            {"speedOn", c.speedOn},
            {"speedOff", c.speedOff},
            {"minDuration", c.minDuration},
            {"blendTime", c.blendTime},
            {"clampToFloor", c.clampToFloor},
            {"lowerToReach", c.lowerToReach},
            {"mapFloor", c.mapFloor}}},
          {"smoothing", {{"enabled", options.smoothing.enabled}, {"sigma", options.smoothing.sigma}}},
          {"bake",
           {{"fps", options.bake.fps},
            {"clipName", options.bake.clipName},
            {"keepTargetClips", options.bake.keepTargetClips},
            {"recordPoses", options.bake.recordPoses}}}};
}

}  // namespace rigforge
