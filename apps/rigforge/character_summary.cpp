#include "character_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::cli {

namespace {

// Axis-aligned bounds of the character at rest, in metres: mesh vertices placed by their node (skinned
// vertices are already in bind space), or the joints when there is no mesh.
struct Bounds {
  Vec3 min = Vec3::Constant(std::numeric_limits<float>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<float>::infinity());

  void add(const Vec3& point) {
    min = min.cwiseMin(point);
    max = max.cwiseMax(point);
  }
  bool empty() const { return !(min.x() <= max.x()); }
};

Bounds restBounds(const Character& character) {
  std::vector<std::vector<Mat4>> model;
  for (const Skeleton& skeleton : character.skeletons)
    model.push_back(computeModelMatrices(skeleton, Pose::rest(skeleton)));
  Bounds bounds;
  for (const MeshInstance& instance : character.instances) {
    Mat4 placement = Mat4::Identity();
    if (instance.skin == -1 && instance.node >= 0) placement = model[instance.skeleton][instance.node];
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      for (const Vec3& position : primitive.positions) {
        bounds.add((placement * position.homogeneous()).head<3>());
      }
    }
  }
  if (bounds.empty()) {
    for (const std::vector<Mat4>& matrices : model) {
      for (const Mat4& matrix : matrices) bounds.add(matrix.topRightCorner<3, 1>());
    }
  }
  return bounds;
}

nlohmann::json vectorJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

nlohmann::json summarizeCharacter(const Character& character) {
  nlohmann::json summary;
  summary["file"] = character.source.file;
  summary["format"] = character.source.format;
  summary["unit"] = {{"detected", character.source.detectedUnit},
                     {"metresPerUnit", character.source.metresPerUnit},
                     {"up", character.source.detectedUp}};
  summary["conversions"] = character.source.conversions;
  summary["warnings"] = character.source.warnings;

  nlohmann::json meshes = nlohmann::json::array();
  for (const Mesh& mesh : character.meshes) {
    bool skinned = false;
    for (const Primitive& primitive : mesh.primitives) skinned = skinned || !primitive.influences.empty();
    meshes.push_back({{"name", mesh.name},
                      {"primitives", mesh.primitives.size()},
                      {"vertices", mesh.vertexCount()},
                      {"triangles", mesh.triangleCount()},
                      {"skinned", skinned}});
  }
  summary["meshes"] = meshes;

  nlohmann::json skins = nlohmann::json::array();
  for (const Skin& skin : character.skins) {
    skins.push_back({{"name", skin.name}, {"skeleton", skin.skeleton}, {"joints", skin.joints.size()}});
  }
  summary["skins"] = skins;

  nlohmann::json skeletons = nlohmann::json::array();
  for (const Skeleton& skeleton : character.skeletons) {
    nlohmann::json joints = nlohmann::json::array();
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
      joints.push_back({{"name", skeleton.jointNames[joint]},
                        {"parent", skeleton.parents[joint]},
                        {"depth", skeleton.depth(joint)}});
    }
    skeletons.push_back({{"name", skeleton.name}, {"jointCount", skeleton.jointCount()}, {"joints", joints}});
  }
  summary["skeletons"] = skeletons;

  nlohmann::json clips = nlohmann::json::array();
  for (const AnimationClip& clip : character.clips) {
    clips.push_back({{"name", clip.name},
                     {"skeleton", clip.skeleton},
                     {"duration", clip.duration()},
                     {"keys", clip.maxKeyCount()},
                     {"fps", clip.estimatedFps()},
                     {"animatedJoints", clip.tracks.size()}});
  }
  summary["clips"] = clips;

  const Bounds bounds = restBounds(character);
  if (!bounds.empty()) {
    summary["bounds"] = {{"min", vectorJson(bounds.min)}, {"max", vectorJson(bounds.max)}};
    summary["height"] = bounds.max.y() - bounds.min.y();
  }
  summary["materials"] = character.materials.size();
  summary["textures"] = character.textures.size();
  summary["images"] = character.images.size();
  return summary;
}

std::string formatSummary(const nlohmann::json& summary) {
  std::ostringstream out;
  char line[256];
  out << summary["file"].get<std::string>() << " (" << summary["format"].get<std::string>() << ")\n";
  const auto& unit = summary["unit"];
  std::snprintf(line, sizeof line, "  units: %s (%.6g m per unit), up %s\n",
                unit["detected"].get<std::string>().c_str(), unit["metresPerUnit"].get<double>(),
                unit["up"].get<std::string>().c_str());
  out << line;
  for (const auto& conversion : summary["conversions"])
    out << "  converted: " << conversion.get<std::string>() << "\n";
  for (const auto& warning : summary["warnings"]) out << "  warning: " << warning.get<std::string>() << "\n";
  if (summary.contains("height")) {
    const auto& min = summary["bounds"]["min"];
    const auto& max = summary["bounds"]["max"];
    std::snprintf(line, sizeof line, "  bounds: [%.3f %.3f %.3f] to [%.3f %.3f %.3f] m, height %.3f m\n",
                  min[0].get<double>(), min[1].get<double>(), min[2].get<double>(), max[0].get<double>(),
                  max[1].get<double>(), max[2].get<double>(), summary["height"].get<double>());
    out << line;
  }
  out << "  meshes: " << summary["meshes"].size() << "\n";
  for (const auto& mesh : summary["meshes"]) {
    out << "    " << mesh["name"].get<std::string>() << ": " << mesh["primitives"] << " primitives, "
        << mesh["vertices"] << " vertices, " << mesh["triangles"] << " triangles"
        << (mesh["skinned"].get<bool>() ? ", skinned" : "") << "\n";
  }
  out << "  skins: " << summary["skins"].size() << "\n";
  for (const auto& skin : summary["skins"]) {
    out << "    " << skin["name"].get<std::string>() << ": " << skin["joints"] << " joints\n";
  }
  out << "  materials: " << summary["materials"] << ", textures: " << summary["textures"]
      << ", images: " << summary["images"] << "\n";
  for (const auto& skeleton : summary["skeletons"]) {
    out << "  skeleton '" << skeleton["name"].get<std::string>() << "': " << skeleton["jointCount"]
        << " joints\n";
    for (const auto& joint : skeleton["joints"]) {
      out << "    " << std::string(2 * joint["depth"].get<size_t>(), ' ') << joint["name"].get<std::string>()
          << "\n";
    }
  }
  out << "  clips: " << summary["clips"].size() << "\n";
  for (const auto& clip : summary["clips"]) {
    std::snprintf(line, sizeof line, "    %s: %.3f s, %d keys, %.2f fps, %d animated joints\n",
                  clip["name"].get<std::string>().c_str(), clip["duration"].get<double>(),
                  clip["keys"].get<int>(), clip["fps"].get<double>(), clip["animatedJoints"].get<int>());
    out << line;
  }
  return out.str();
}

}  // namespace rigforge::cli
