#include "rigforge/rig/external_rigger.hpp"

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "rigforge/document/atomic_file.hpp"
#include "rigforge/document/json_document.hpp"
#include "rigforge/document/path_patterns.hpp"
#include "rigforge/rig/subprocess.hpp"
#include "rignet_format.hpp"
#include "skeleton_from_positions.hpp"

namespace rigforge {
namespace {

constexpr int kConfigVersion = 1;
constexpr size_t kStderrKept = 16 * 1024;  // bytes of a tool's stderr kept in reports and errors

// A scratch folder under a given root (the system temporary folder when empty), removed with everything in
// it when this goes away.
class ScratchFolder {
 public:
  static Result<ScratchFolder> create(const std::string& root) {
    std::error_code ec;
    const std::filesystem::path base =
        root.empty() ? std::filesystem::temp_directory_path(ec) : std::filesystem::path(root);
    std::string pattern = (base / "rigforge-rig-XXXXXX").string();
    if (ec || mkdtemp(pattern.data()) == nullptr) {
      return makeError(ErrorCode::kIo, "could not create a scratch folder for the external rigger", pattern);
    }
    return ScratchFolder(pattern);
  }
  ScratchFolder(ScratchFolder&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ScratchFolder& operator=(ScratchFolder&&) = delete;
  ~ScratchFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (std::filesystem::path(path_) / name).string(); }
  const std::string& path() const { return path_; }

 private:
  explicit ScratchFolder(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

std::string objText(const RigMesh& mesh) {
  std::ostringstream out;
  out.precision(9);
  out << "# written by RigForge for an external rigger\n";
  for (const Vec3& p : mesh.positions) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    out << "f " << mesh.indices[t] + 1 << ' ' << mesh.indices[t + 1] + 1 << ' ' << mesh.indices[t + 2] + 1
        << '\n';
  }
  return out.str();
}

std::string tail(const std::string& text) {
  return text.size() <= kStderrKept ? text : "…" + text.substr(text.size() - kStderrKept);
}

Status validateMesh(const RigMesh& mesh) {
  if (mesh.positions.empty() || mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
    return makeError(ErrorCode::kInvalidData, "expected a triangle mesh, found " +
                                                  std::to_string(mesh.positions.size()) + " vertices and " +
                                                  std::to_string(mesh.indices.size()) + " indices");
  }
  for (const std::uint32_t index : mesh.indices) {
    if (index >= mesh.positions.size()) {
      return makeError(ErrorCode::kInvalidData, "expected vertex indices below " +
                                                    std::to_string(mesh.positions.size()) + ", found " +
                                                    std::to_string(index));
    }
  }
  return {};
}

// Influences of every vertex from the tool's sparse weights: the strongest `perVertex` kept and normalized;
// a vertex without weights is bound to its nearest joint. Joint indices are skeleton indices.
VertexInfluences influencesFrom(const ExternalRig& rig, const std::vector<int>& newIndexOf,
                                const RigMesh& mesh, int perVertex, int& unweighted) {
  VertexInfluences influences;
  influences.perVertex = perVertex;
  const size_t count = mesh.positions.size();
  influences.joints.assign(count * perVertex, 0);
  influences.weights.assign(count * perVertex, 0.0f);
  unweighted = 0;
  std::vector<std::pair<int, float>> sorted;
  for (size_t v = 0; v < count; ++v) {
    sorted = rig.skin[v];
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    float total = 0.0f;
    for (const auto& entry : sorted) total += entry.second;
    if (sorted.empty() || !(total > 0.0f)) {
      ++unweighted;
      int nearest = 0;
      for (size_t j = 1; j < rig.positions.size(); ++j) {
        if ((rig.positions[j] - mesh.positions[v]).squaredNorm() <
            (rig.positions[nearest] - mesh.positions[v]).squaredNorm()) {
          nearest = static_cast<int>(j);
        }
      }
      sorted = {{nearest, 1.0f}};
    }
    std::uint16_t* joints = &influences.joints[v * perVertex];
    float* weights = &influences.weights[v * perVertex];
    const int kept = std::min(perVertex, static_cast<int>(sorted.size()));
    for (int k = 0; k < kept; ++k) {
      joints[k] = static_cast<std::uint16_t>(newIndexOf[sorted[k].first]);
      weights[k] = sorted[k].second;
    }
    normalizeInfluences(joints, weights, perVertex);
  }
  return influences;
}

}  // namespace

Result<std::vector<ExternalRiggerConfig>> loadRiggerConfig(const std::string& path) {
  Result<std::string> text = readFileText(path);
  if (!text) return text.error();
  return parseRiggerConfig(*text, path);
}

Result<std::vector<ExternalRiggerConfig>> parseRiggerConfig(std::string_view text, const std::string& path) {
  Result<JsonDocument> document = parseJsonDocument(text, path, "config", kConfigVersion);
  if (!document) return document.error();
  const nlohmann::json& body = document->body;
  std::vector<ExternalRiggerConfig> riggers;
  if (!body.contains("riggers")) return riggers;
  const nlohmann::json& list = body.at("riggers");
  if (!list.is_array()) {
    return makeError(ErrorCode::kInvalidData, "expected an array of riggers", path, "/riggers");
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "/riggers/" + std::to_string(i);
    JsonFieldReader reader(list[i], where, path);
    ExternalRiggerConfig config;
    config.name = reader.require<std::string>("name");
    config.command = reader.require<std::vector<std::string>>("command");
    config.workingDirectory = reader.get<std::string>("workingDirectory", {});
    config.scratchRoot = reader.get<std::string>("scratchRoot", {});
    config.timeoutSeconds = reader.get<double>("timeoutSeconds", config.timeoutSeconds);
    config.format = reader.get<std::string>("format", config.format);
    if (!reader.status()) return reader.status().error();
    if (config.name.empty()) {
      return makeError(ErrorCode::kInvalidData, "expected a non-empty name", path, where + "/name");
    }
    if (config.command.empty() || config.command.front().empty()) {
      return makeError(ErrorCode::kInvalidData, "expected a non-empty array of strings", path,
                       where + "/command");
    }
    if (!(config.timeoutSeconds > 0.0) || !std::isfinite(config.timeoutSeconds)) {
      return makeError(ErrorCode::kInvalidData, "expected a time limit > 0 seconds", path,
                       where + "/timeoutSeconds");
    }
    if (config.format != "rignet") {
      return makeError(ErrorCode::kInvalidData,
                       "expected the format \"rignet\", found \"" + config.format + "\"", path,
                       where + "/format");
    }
    if (const std::vector<std::string> unknown = reader.unknownKeys(); !unknown.empty()) {
      return makeError(
          ErrorCode::kInvalidData,
          "expected one of name, command, workingDirectory, scratchRoot, timeoutSeconds, format, "
          "found an unknown key",
          path, unknown.front());
    }
    for (const ExternalRiggerConfig& earlier : riggers) {
      if (earlier.name == config.name) {
        return makeError(ErrorCode::kInvalidData,
                         "expected unique rigger names, found \"" + config.name + "\" twice", path,
                         where + "/name");
      }
    }
    riggers.push_back(std::move(config));
  }
  return riggers;
}

ExternalRigger::ExternalRigger(ExternalRiggerConfig config) : config_(std::move(config)) {}

Result<RigResult> ExternalRigger::rig(const RigMesh& mesh, const AutoRigOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (Status status = validateMesh(mesh); !status) return status.error();
  if (options.weights.influences != 4 && options.weights.influences != 8) {
    return makeError(ErrorCode::kUsage, "expected 4 or 8 influences per vertex, found " +
                                            std::to_string(options.weights.influences));
  }
  Result<ScratchFolder> scratch = ScratchFolder::create(config_.scratchRoot);
  if (!scratch) return scratch.error();
  const std::string meshPath = scratch->file("mesh.obj");
  const std::string outputPath = scratch->file("mesh_rig.txt");
  if (Status written = writeFileAtomically(meshPath, objText(mesh)); !written) return written.error();

  SubprocessSpec spec;
  for (const std::string& argument : config_.command) {
    spec.arguments.push_back(substitutePlaceholder(
        substitutePlaceholder(substitutePlaceholder(argument, "{mesh}", meshPath), "{output}", outputPath),
        "{workdir}", scratch->path()));
  }
  spec.workingDirectory = config_.workingDirectory.empty() ? scratch->path() : config_.workingDirectory;
  spec.timeoutSeconds = config_.timeoutSeconds;
  spec.stdoutPath = scratch->file("stdout.txt");
  spec.stderrPath = scratch->file("stderr.txt");
  const std::string stage = "running rigger \"" + config_.name + "\"";
  if (!reportProgress(options.progress, 0.0f, stage)) return cancelledError(stage);
  Result<SubprocessOutcome> outcome = runSubprocess(spec);
  if (!outcome) {
    Error error = outcome.error();
    error.message = "rigger \"" + config_.name + "\": " + error.message;
    return error;
  }
  Result<std::string> stderrText = readFileText(spec.stderrPath);
  const std::string toolStderr = stderrText ? tail(*stderrText) : std::string();
  const std::string program = config_.command.front();
  if (outcome->timedOut) {
    return makeError(ErrorCode::kIo,
                     "expected rigger \"" + config_.name + "\" to finish within " +
                         std::to_string(config_.timeoutSeconds) + " s, found it still running: killed" +
                         stderrNote(toolStderr, kStderrKept),
                     program);
  }
  if (outcome->exitCode != 0) {
    return makeError(ErrorCode::kIo,
                     "expected rigger \"" + config_.name + "\" to exit with status 0, found " +
                         std::to_string(outcome->exitCode) + stderrNote(toolStderr, kStderrKept),
                     program);
  }
  Result<std::string> rigText = readFileText(outputPath);
  if (!rigText) {
    return makeError(ErrorCode::kIo,
                     "expected rigger \"" + config_.name + "\" to write its rig to {output}, found no file" +
                         stderrNote(toolStderr, kStderrKept),
                     program);
  }
  Result<ExternalRig> parsed =
      parseRigNetRig(*rigText, "rig of \"" + config_.name + "\"", static_cast<int>(mesh.positions.size()));
  if (!parsed) return parsed.error();
  Result<SkeletonFromPositions> built =
      skeletonFromPositions(parsed->jointNames, parsed->parents, parsed->positions);
  if (!built) return built.error();

  RigResult result;
  result.skeleton = std::move(built->skeleton);
  result.skeleton.name = config_.name;
  int unweighted = 0;
  result.influences =
      influencesFrom(*parsed, built->newIndexOf, mesh, options.weights.influences, unweighted);
  result.report.rigger = config_.name;
  result.report.toolStderr = toolStderr;
  result.report.detected.push_back(std::to_string(result.skeleton.jointCount()) + " joints from \"" +
                                   config_.name + "\"");
  result.report.assumptions.push_back(
      "joint orientations: +Y towards the first child, +Z towards the model's +Z");
  result.report.jointSources.assign(static_cast<size_t>(result.skeleton.jointCount()),
                                    "\"" + config_.name + "\"'s output");
  if (unweighted > 0) {
    result.report.warnings.push_back(
        std::to_string(unweighted) +
        " vertices had no skin weights from the tool: bound to their nearest joint");
  }
  result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!reportProgress(options.progress, 1.0f, stage)) return cancelledError(stage);
  return result;
}

}  // namespace rigforge
