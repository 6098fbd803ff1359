#include "rigforge/batch/batch_manifest.hpp"

#include <filesystem>
#include <set>

#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/core/length_unit.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/document/path_patterns.hpp"
#include "rigforge/document/strict_json_reader.hpp"
#include "rigforge/retarget/retarget_options_json.hpp"

namespace rigforge {
namespace {

using nlohmann::json;

constexpr int kManifestVersion = 1;

// Reads one manifest, remembering the first error.
class ManifestReader : StrictJsonReader {
 public:
  ManifestReader(std::string file, BatchPaths paths)
      : StrictJsonReader(std::move(file), "batch manifest"), paths_(std::move(paths)) {}

  Result<BatchManifest> read(const json& body) {
    BatchManifest manifest;
    manifest.file = file();
    manifest.folder = paths_.manifest;
    manifest.paths = paths_;
    const std::string stem = std::filesystem::path(file()).stem().string();
    object(body, "", [&](JsonFieldReader& r) {
      r.get<std::string>("rigforge", "");
      r.get<int>("version", 1);
      manifest.name = r.get<std::string>("name", stem);
      manifest.state = resolve(r.get<std::string>("state", stem + ".batch"));
      const json jobs = r.require<json>("jobs");
      keep(r.status());
      if (!ok()) return;
      if (!jobs.is_array() || jobs.empty())
        return fail(r.pathOf("jobs"), "expected a non-empty array of job groups, found " + jobs.dump());
      for (size_t i = 0; i < jobs.size() && ok(); ++i) {
        const std::string path = "/jobs/" + std::to_string(i);
        object(jobs[i], path, [&](JsonFieldReader& g) { readGroup(g, path, manifest); });
      }
    });
    if (!status()) return status().error();
    return manifest;
  }

 private:
  std::string resolve(const std::string& written) const {
    return resolvePath(written,
                       {{{"{models}", paths_.models}, {"{manifest}", paths_.manifest}}, paths_.manifest});
  }

  void readGroup(JsonFieldReader& g, const std::string& path, BatchManifest& manifest) {
    BatchGroup group;
    group.location = path;
    group.name = g.require<std::string>("name");
    keep(g.status());
    if (!ok()) return;
    if (group.name.empty()) return fail(g.pathOf("name"), "expected a group name, found an empty one");
    for (const BatchGroup& earlier : manifest.groups) {
      if (earlier.name == group.name)
        return fail(g.pathOf("name"), "expected a unique group name, found \"" + group.name + "\" twice");
    }
    int kinds = 0;
    for (const char* key : {"rig", "retarget", "convert"}) {
      if (!g.get<json>(key, json()).is_null()) ++kinds;
    }
    if (kinds != 1) return fail(path, "expected exactly one of \"rig\", \"retarget\" or \"convert\"");
    child(g, "rig", false, [&](JsonFieldReader& r) { readRig(r, group, manifest); });
    child(g, "retarget", false, [&](JsonFieldReader& r) { readRetarget(r, group, manifest); });
    child(g, "convert", false, [&](JsonFieldReader& r) { readConvert(r, group, manifest); });
    if (ok()) manifest.groups.push_back(std::move(group));
  }

  // One input list: paths and globs, {"file", "clip"} (motions) and {"outputsOf"} (an earlier group).
  std::vector<BatchInput> inputs(JsonFieldReader& r, const std::string& key, bool clips,
                                 const BatchManifest& manifest) {
    std::vector<BatchInput> list;
    const json written = array(r, key);
    if (ok() && written.empty()) fail(r.pathOf(key), "expected at least one input, found none");
    for (size_t i = 0; i < written.size() && ok(); ++i) {
      BatchInput input;
      input.location = r.pathOf(key) + "/" + std::to_string(i);
      if (written[i].is_string()) {
        input.written = written[i].get<std::string>();
      } else {
        object(written[i], input.location, [&](JsonFieldReader& entry) {
          input.outputsOf = entry.get<std::string>("outputsOf", "");
          input.written = entry.get<std::string>("file", "");
          if (clips) input.clip = entry.get<std::string>("clip", "");
        });
        if (!ok()) break;
        if (input.written.empty() == input.outputsOf.empty())
          fail(input.location, "expected either \"file\" or \"outputsOf\"");
        const bool known =
            std::any_of(manifest.groups.begin(), manifest.groups.end(),
                        [&](const BatchGroup& earlier) { return earlier.name == input.outputsOf; });
        if (!input.outputsOf.empty() && !known)
          fail(input.location + "/outputsOf",
               "expected the name of a group listed before this one, found \"" + input.outputsOf + "\"");
      }
      if (ok() && input.outputsOf.empty() && input.written.empty())
        fail(input.location, "expected a path, found an empty one");
      list.push_back(std::move(input));
    }
    return list;
  }

  void output(JsonFieldReader& r, BatchGroup& group, const std::vector<std::string>& extensions) {
    group.output = r.require<std::string>("output");
    keep(r.status());
    if (!ok()) return;
    const std::string extension = std::filesystem::path(group.output).extension().string();
    for (const std::string& allowed : extensions) {
      if (extension == allowed) return;
    }
    std::string list;
    for (const std::string& allowed : extensions) list += (list.empty() ? "" : ", ") + allowed;
    fail(r.pathOf("output"),
         "expected an output path ending in " + list + ", found \"" + group.output + "\"");
  }

  // The bytes of a file an option names are part of the job hash.
  std::string optionFile(JsonFieldReader& r, const std::string& key, BatchGroup& group) {
    const std::string written = r.get<std::string>(key, "");
    if (written.empty()) return {};
    const std::string path = resolve(written);
    group.optionFiles.push_back(path);
    return path;
  }

  // The group's "import": the unit, up axis and conversion its files are read with, as the verbs' flags.
  nlohmann::json readImport(JsonFieldReader& r, BatchGroup& group) {
    std::string unit;
    std::string up;
    bool keepUnits = false;
    child(r, "import", false, [&](JsonFieldReader& i) {
      const json written = i.get<json>("unit", json());
      if (written.is_number()) {
        unit = std::to_string(written.get<double>());
      } else if (written.is_string()) {
        unit = written.get<std::string>();
      } else if (!written.is_null()) {
        fail(i.pathOf("unit"), "expected a unit name or metres per unit, found " + written.dump());
      }
      up = i.get<std::string>("up", "");
      keepUnits = i.get<bool>("keepUnits", false);
      if (!ok()) return;
      if (!unit.empty()) {
        group.import.metresPerUnit = parseMetresPerUnit(unit);
        if (!group.import.metresPerUnit)
          fail(
              i.pathOf("unit"),
              "expected m, cm, mm, dm, inch, ft, cmu or a positive number of metres, found \"" + unit + "\"");
      }
      if (!up.empty()) {
        group.import.up = parseUpAxis(up);
        if (!group.import.up) fail(i.pathOf("up"), "expected y, z, -z or x, found \"" + up + "\"");
      }
      group.import.convertToMetresYUp = !keepUnits;
    });
    return {{"unit", unit}, {"up", up}, {"keepUnits", keepUnits}};
  }

  void readRig(JsonFieldReader& r, BatchGroup& group, const BatchManifest& manifest) {
    group.kind = BatchJobKind::kRig;
    group.inputs = inputs(r, "meshes", false, manifest);
    output(r, group, {".glb", ".gltf"});
    const std::string weights = r.get<std::string>("weights", "heat");
    const int influences = r.get<int>("influences", 4);
    const std::string profileName = r.get<std::string>("profile", "mixamo");
    const std::string up = r.get<std::string>("up", "auto");
    group.rig.rig.force = r.get<bool>("force", false);
    group.rig.normalize = r.get<bool>("normalize", false);
    group.rigReport = r.get<bool>("report", false);
    group.rigger = r.get<std::string>("rigger", "native");
    const json import = readImport(r, group);
    group.riggerConfig = optionFile(r, "config", group);
    keep(r.status());
    if (!ok()) return;
    const std::optional<WeightsMethod> method = parseWeightsMethod(weights);
    if (!method)
      return fail(r.pathOf("weights"), "expected heat, voxel or nearest, found \"" + weights + "\"");
    group.rig.rig.weights.method = *method;
    if (influences != 4 && influences != 8)
      return fail(r.pathOf("influences"), "expected 4 or 8, found " + std::to_string(influences));
    group.rig.rig.weights.influences = influences;
    const NameProfile* profile = findNameProfile(profileName);
    const NameProfile* mixamo = findNameProfile("mixamo");
    if (profile == nullptr || mixamo == nullptr)
      return fail(r.pathOf("profile"),
                  "expected mixamo, vrm, unity or unreal, found \"" + profileName + "\"");
    if (profile != mixamo) group.rig.jointNames = profileRenaming(*mixamo, *profile);
    if (up != "auto") {
      group.rig.prepare.frame.up = parseUpAxis(up);
      if (!group.rig.prepare.frame.up)
        return fail(r.pathOf("up"), "expected auto, y, z, -z or x, found \"" + up + "\"");
    }
    if (group.rigger != "native" && group.riggerConfig.empty())
      return fail(r.pathOf("rigger"),
                  "expected \"config\" naming the external rigger \"" + group.rigger + "\", found none");
    group.canonical = {{"weights", weights},           {"influences", influences},
                       {"profile", profileName},       {"up", up},
                       {"force", group.rig.rig.force}, {"normalize", group.rig.normalize},
                       {"report", group.rigReport},    {"rigger", group.rigger}};
    group.canonical["import"] = import;
  }

  void readRetarget(JsonFieldReader& r, BatchGroup& group, const BatchManifest& manifest) {
    group.kind = BatchJobKind::kRetarget;
    group.inputs = inputs(r, "motions", true, manifest);
    group.characters = inputs(r, "characters", false, manifest);
    output(r, group, {".glb", ".gltf", ".bvh"});
    const json options = r.get<json>("options", json::object());
    const std::string poses[2] = {r.get<std::string>("sourcePose", "auto"),
                                  r.get<std::string>("targetPose", "auto")};
    const std::string map = optionFile(r, "map", group);
    const float fps = r.get<float>("fps", 0.0f);
    const json import = readImport(r, group);
    keep(r.status());
    if (!ok()) return;
    keep(readRetargetOptions(options, r.pathOf("options"), file(), group.retarget.retarget));
    for (int side = 0; side < 2 && ok(); ++side) {
      const std::optional<ReferencePoseChoice> choice = parseReferencePoseChoice(poses[side]);
      if (!choice)
        return fail(r.pathOf(side == 0 ? "sourcePose" : "targetPose"),
                    "expected auto, rest, first or a frame number, found \"" + poses[side] + "\"");
      (side == 0 ? group.retarget.sourcePose : group.targetPose) = *choice;
    }
    if (!(fps >= 0.0f))
      return fail(r.pathOf("fps"), "expected a frame rate ≥ 0, found " + std::to_string(fps));
    if (fps > 0.0f) group.retarget.retarget.bake.fps = fps;
    group.save.bvh.fps = group.retarget.retarget.bake.fps;
    if (!map.empty()) {
      Result<ChainMapFile> loaded = loadChainMap(map);
      if (!loaded) return keep(loaded.error());
      group.retarget.map = std::move(loaded->map);
      group.retarget.mapName = map;
    }
    group.canonical = {{"options", toJson(group.retarget.retarget)},
                       {"sourcePose", poses[0]},
                       {"targetPose", poses[1]},
                       {"fps", fps},
                       {"import", import}};
  }

  void readConvert(JsonFieldReader& r, BatchGroup& group, const BatchManifest& manifest) {
    group.kind = BatchJobKind::kConvert;
    group.inputs = inputs(r, "inputs", false, manifest);
    output(r, group, {".glb", ".gltf", ".bvh"});
    group.conversion.clip = r.get<std::string>("clip", "");
    group.conversion.scale = r.get<float>("scale", 1.0f);
    group.conversion.fps = r.get<float>("fps", 0.0f);
    group.save.bvh.rotationOrder = r.get<std::string>("rotationOrder", "ZXY");
    const json import = readImport(r, group);
    keep(r.status());
    if (!ok()) return;
    if (!(group.conversion.scale > 0.0f))
      return fail(r.pathOf("scale"),
                  "expected a positive factor, found " + std::to_string(group.conversion.scale));
    if (!(group.conversion.fps >= 0.0f))
      return fail(r.pathOf("fps"),
                  "expected a frame rate ≥ 0, found " + std::to_string(group.conversion.fps));
    static const std::set<std::string> kOrders = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    if (kOrders.count(group.save.bvh.rotationOrder) == 0)
      return fail(r.pathOf("rotationOrder"),
                  "expected XYZ, XZY, YXZ, YZX, ZXY or ZYX, found \"" + group.save.bvh.rotationOrder + "\"");
    group.save.bvh.fps = group.conversion.fps;
    group.canonical = {{"clip", group.conversion.clip},
                       {"scale", group.conversion.scale},
                       {"fps", group.conversion.fps},
                       {"rotationOrder", group.save.bvh.rotationOrder},
                       {"import", import}};
  }

  BatchPaths paths_;
};

}  // namespace

const char* toString(BatchJobKind kind) {
  switch (kind) {
    case BatchJobKind::kRig:
      return "rig";
    case BatchJobKind::kRetarget:
      return "retarget";
    case BatchJobKind::kConvert:
      return "convert";
  }
  return "rig";
}

Result<BatchManifest> parseBatchManifest(std::string_view text, const std::string& nameForErrors,
                                         const BatchPaths& paths) {
  Result<JsonDocument> document = parseJsonDocument(text, nameForErrors, "batch", kManifestVersion);
  if (!document) return document.error();
  BatchPaths resolved = paths;
  if (resolved.manifest.empty())
    resolved.manifest = std::filesystem::absolute(nameForErrors).parent_path().lexically_normal().string();
  return ManifestReader(nameForErrors, resolved).read(document->body);
}

Result<BatchManifest> loadBatchManifest(const std::string& path, const BatchPaths& paths) {
  Result<std::string> text = readFileText(path);
  if (!text) return text.error();
  return parseBatchManifest(*text, path, paths);
}

}  // namespace rigforge
