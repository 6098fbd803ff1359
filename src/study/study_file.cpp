#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "rigforge/document/json_document.hpp"
#include "rigforge/document/path_patterns.hpp"
#include "rigforge/document/strict_json_reader.hpp"
#include "rigforge/retarget/retarget_options_json.hpp"
#include "rigforge/study/study_definition.hpp"

namespace rigforge {
namespace {

using nlohmann::json;
constexpr int kStudyVersion = 1;

// Reads one study file, remembering the first error; every object it reads must have no unknown keys.
class StudyReader : StrictJsonReader {
 public:
  StudyReader(std::string file, StudyPaths paths)
      : StrictJsonReader(std::move(file), "study file"), paths_(std::move(paths)) {}

  Result<StudyDefinition> read(const json& body) {
    StudyDefinition study;
    study.file = file();
    study.folder = paths_.study;
    object(body, "", [&](JsonFieldReader& r) {
      r.get<std::string>("rigforge", "");
      r.get<int>("version", 1);
      study.name = r.get<std::string>("name", std::filesystem::path(file()).stem().string());
      study.description = r.get<std::string>("description", "");
      const std::string kind = r.require<std::string>("kind");
      if (kind == "rig") {
        study.kind = StudyKind::kRig;
      } else if (kind != "retarget" && r.status()) {
        fail(r.pathOf("kind"), "expected \"retarget\" or \"rig\", found \"" + kind + "\"");
      }
      if (!ok()) return;
      child(r, "inputs", true, [&](JsonFieldReader& inputs) { readInputs(inputs, study); });
      readMethods(r, study);
      child(r, "report", false, [&](JsonFieldReader& report) {
        study.primaryMetric = report.get<std::string>("primaryMetric", "");
        study.timeMetric = report.get<std::string>("timeMetric", "");
        study.sheetFrames = report.get<std::string>("sheetFrames", "");
      });
    });
    if (!status()) return status().error();
    return study;
  }

 private:
  std::vector<std::string> files(const std::string& written, const std::string& path) {
    if (!ok()) return {};
    const PathContext context{{{"{models}", paths_.models}, {"{study}", paths_.study}}, paths_.study};
    Result<std::vector<std::string>> expanded = expandFilePattern(written, context, file(), path);
    if (!expanded) {
      keep(expanded.error());
      return {};
    }
    return std::move(*expanded);
  }

  static std::string stemOf(const std::string& path) { return std::filesystem::path(path).stem().string(); }

  void readInputs(JsonFieldReader& r, StudyDefinition& study) {
    const json motions = array(r, "motions");
    for (size_t i = 0; i < motions.size() && ok(); ++i) {
      const std::string path = r.pathOf("motions") + "/" + std::to_string(i);
      std::string written;
      std::string clip;
      if (motions[i].is_string()) {
        written = motions[i].get<std::string>();
      } else {
        object(motions[i], path, [&](JsonFieldReader& m) {
          written = m.require<std::string>("file");
          clip = m.get<std::string>("clip", "");
        });
      }
      for (const std::string& file : files(written, path)) {
        study.motions.push_back({file, clip, clip.empty() ? stemOf(file) : stemOf(file) + " [" + clip + "]"});
      }
    }
    const json characters = array(r, "characters");
    for (size_t i = 0; i < characters.size() && ok(); ++i) {
      const std::string path = r.pathOf("characters") + "/" + std::to_string(i);
      std::string written;
      bool rig = false;
      if (characters[i].is_string()) {
        written = characters[i].get<std::string>();
      } else {
        object(characters[i], path, [&](JsonFieldReader& c) { written = c.require<std::string>("rig"); });
        rig = true;
      }
      for (const std::string& file : files(written, path))
        study.characters.push_back({file, rig ? stemOf(file) + " (rigged)" : stemOf(file), rig});
    }
    const json meshes = array(r, "meshes");
    for (size_t i = 0; i < meshes.size() && ok(); ++i)
      readMesh(meshes[i], r.pathOf("meshes") + "/" + std::to_string(i), study);
    const std::string rigMotion = r.get<std::string>("rigMotion", "");
    if (!rigMotion.empty()) {
      const std::vector<std::string> found = files(rigMotion, r.pathOf("rigMotion"));
      if (!found.empty()) study.rigMotion = found.front();
    }
    if (study.kind == StudyKind::kRig && study.rigMotion.empty()) {
      const std::vector<std::string> found = files("{models}/BVH/01_01.bvh", r.pathOf("rigMotion"));
      if (!found.empty()) study.rigMotion = found.front();
    }
    study.skinFrames = r.get<int>("skinFrames", study.skinFrames);
    study.voxelSize = r.get<float>("voxelSize", study.voxelSize);
    if (!ok()) return;
    if (study.kind == StudyKind::kRetarget && (study.motions.empty() || study.characters.empty()))
      fail(r.pathOf("motions"), "expected at least one motion and one character for a retarget study");
    if (study.kind == StudyKind::kRig && study.meshes.empty())
      fail(r.pathOf("meshes"), "expected at least one mesh for a rig study");
    if (study.skinFrames < 1 || study.skinFrames > 1000)
      fail(r.pathOf("skinFrames"), "expected 1 to 1000 frames, found " + std::to_string(study.skinFrames));
    if (!(study.voxelSize >= 0.002f && study.voxelSize <= 0.1f))
      fail(r.pathOf("voxelSize"), "expected 0.002 to 0.1 metres, found " + std::to_string(study.voxelSize));
  }

  void readMesh(const json& value, const std::string& path, StudyDefinition& study) {
    object(value, path, [&](JsonFieldReader& m) {
      const json synthetic = m.get<json>("synthetic", json());
      const std::string written = m.get<std::string>("file", "");
      const std::string reference = m.get<std::string>("reference", "own");
      if (!synthetic.is_null()) {
        object(synthetic, m.pathOf("synthetic"), [&](JsonFieldReader& s) {
          const json seeds = s.require<json>("seeds");
          if (!seeds.is_array() || seeds.empty())
            return fail(s.pathOf("seeds"), "expected a non-empty array of seeds, found " + seeds.dump());
          for (const json& seed : seeds) {
            if (!seed.is_number_unsigned())
              return fail(s.pathOf("seeds"), "expected seeds as whole numbers, found " + seed.dump());
            StudyMesh mesh;
            mesh.seed = seed.get<std::uint32_t>();
            mesh.name = "seed " + std::to_string(mesh.seed);
            study.meshes.push_back(mesh);
          }
        });
        return;
      }
      if (written.empty()) return fail(path, "expected \"synthetic\" or \"file\", found neither");
      if (reference != "own" && reference != "none")
        return fail(m.pathOf("reference"), "expected \"own\" or \"none\", found \"" + reference + "\"");
      for (const std::string& file : files(written, m.pathOf("file"))) {
        StudyMesh mesh;
        mesh.source = reference == "own" ? StudyMesh::Source::kOwnRig : StudyMesh::Source::kStatic;
        mesh.path = file;
        mesh.name = std::filesystem::path(file).filename().string();
        study.meshes.push_back(mesh);
      }
    });
  }

  void readMethods(JsonFieldReader& r, StudyDefinition& study) {
    const json methods = r.require<json>("methods");
    keep(r.status());
    if (!ok()) return;
    if (!methods.is_array() || methods.empty())
      return fail(r.pathOf("methods"), "expected a non-empty array of methods, found " + methods.dump());
    std::set<std::string> names;
    for (size_t i = 0; i < methods.size() && ok(); ++i) {
      const std::string path = r.pathOf("methods") + "/" + std::to_string(i);
      StudyMethod method = readMethod(methods[i], path, study.kind);
      if (!ok()) return;
      if (!names.insert(method.name).second)
        return fail(path + "/name", "expected a method name used once, found \"" + method.name + "\" again");
      study.methods.push_back(std::move(method));
    }
  }

  StudyMethod readMethod(const json& value, const std::string& path, StudyKind kind) {
    StudyMethod method;
    object(value, path, [&](JsonFieldReader& m) {
      method.name = m.require<std::string>("name");
      if (m.status() && method.name.empty()) fail(m.pathOf("name"), "expected a non-empty method name");
      const json command = m.get<json>("command", json());
      if (!command.is_null()) {
        readCommand(m, command, kind, method);
      } else if (kind == StudyKind::kRetarget) {
        readRetargetMethod(m, method);
      } else {
        readRigMethod(m, method);
      }
    });
    return method;
  }

  void readCommand(JsonFieldReader& m, const json& command, StudyKind kind, StudyMethod& method) {
    StudyCommand parsed;
    const bool strings =
        command.is_array() && !command.empty() &&
        std::all_of(command.begin(), command.end(), [](const json& item) { return item.is_string(); });
    if (!strings)
      return fail(m.pathOf("command"), "expected a non-empty array of strings, found " + command.dump());
    for (const json& argument : command) parsed.arguments.push_back(argument.get<std::string>());
    parsed.timeoutSeconds = m.get<double>("timeoutSeconds", parsed.timeoutSeconds);
    if (!(parsed.timeoutSeconds > 0.0))
      fail(m.pathOf("timeoutSeconds"), "expected a positive number of seconds");
    if (kind == StudyKind::kRetarget) {
      parsed.outputExtension = m.get<std::string>("output", parsed.outputExtension);
    } else {
      parsed.format = m.get<std::string>("format", parsed.format);
      if (parsed.format != "rignet")
        fail(m.pathOf("format"), "expected \"rignet\", found \"" + parsed.format + "\"");
    }
    method.canonical = {{"command", command},
                        {"timeoutSeconds", parsed.timeoutSeconds},
                        {"output", parsed.outputExtension},
                        {"format", parsed.format}};
    method.command = std::move(parsed);
  }

  void readRetargetMethod(JsonFieldReader& m, StudyMethod& method) {
    const json options = m.get<json>("retarget", json::object());
    if (Status status = readRetargetOptions(options, m.pathOf("retarget"), file(), method.retarget);
        !status && ok())
      keep(status);
    std::string poses[2];
    for (int side = 0; side < 2; ++side) {
      const std::string key = side == 0 ? "sourcePose" : "targetPose";
      poses[side] = m.get<std::string>(key, "auto");
      const std::optional<ReferencePoseChoice> choice = parseReferencePoseChoice(poses[side]);
      if (!choice)
        return fail(m.pathOf(key),
                    "expected auto, rest, first or a frame number, found \"" + poses[side] + "\"");
      (side == 0 ? method.sourcePose : method.targetPose) = *choice;
    }
    method.canonical = {
        {"retarget", toJson(method.retarget)}, {"sourcePose", poses[0]}, {"targetPose", poses[1]}};
  }

  void readRigMethod(JsonFieldReader& m, StudyMethod& method) {
    std::string weights = toString(method.weights);
    child(m, "rig", false, [&](JsonFieldReader& rig) {
      weights = rig.get<std::string>("weights", weights);
      method.influences = rig.get<int>("influences", method.influences);
    });
    if (!ok()) return;
    const std::optional<WeightsMethod> parsed = parseWeightsMethod(weights);
    if (!parsed)
      return fail(m.pathOf("rig") + "/weights", "expected heat, voxel or nearest, found \"" + weights + "\"");
    method.weights = *parsed;
    if (method.influences != 4 && method.influences != 8)
      return fail(m.pathOf("rig") + "/influences",
                  "expected 4 or 8, found " + std::to_string(method.influences));
    method.canonical = {{"rig", {{"weights", weights}, {"influences", method.influences}}}};
  }

  StudyPaths paths_;
};

}  // namespace

const char* toString(StudyKind kind) { return kind == StudyKind::kRig ? "rig" : "retarget"; }

Result<StudyDefinition> parseStudy(std::string_view text, const std::string& nameForErrors,
                                   const StudyPaths& paths) {
  Result<JsonDocument> document = parseJsonDocument(text, nameForErrors, "study", kStudyVersion);
  if (!document) return document.error();
  StudyPaths resolved = paths;
  if (resolved.study.empty()) {
    const std::filesystem::path folder = std::filesystem::absolute(nameForErrors).parent_path();
    resolved.study = folder.lexically_normal().string();
  }
  return StudyReader(nameForErrors, resolved).read(document->body);
}

Result<StudyDefinition> loadStudy(const std::string& path, const StudyPaths& paths) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(ErrorCode::kIo, "expected a readable study file, found none", path);
  std::ostringstream text;
  text << in.rdbuf();
  return parseStudy(text.str(), path, paths);
}

}  // namespace rigforge
