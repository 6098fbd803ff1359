#include "rigforge/rig/character_rigging.hpp"

#include <map>
#include <numeric>
#include <string>

#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/weights_skin.hpp"

namespace rigforge {
namespace {

// Influences of every source vertex from those of `mesh`'s vertices through an index map.
VertexInfluences remapped(const VertexInfluences& influences, std::span<const std::uint32_t> sourceToMesh) {
  VertexInfluences out;
  out.perVertex = influences.perVertex;
  const int k = influences.perVertex;
  out.joints.resize(sourceToMesh.size() * k);
  out.weights.resize(sourceToMesh.size() * k);
  for (size_t v = 0; v < sourceToMesh.size(); ++v) {
    for (int i = 0; i < k; ++i) {
      out.joints[v * k + i] = influences.joints[sourceToMesh[v] * k + i];
      out.weights[v * k + i] = influences.weights[sourceToMesh[v] * k + i];
    }
  }
  return out;
}

// Renames the joints of `skeleton` found in `names`, in joint order; a joint keeps its name when the new one
// is already taken.
void renameJoints(Skeleton& skeleton, const std::map<std::string, std::string>& names) {
  for (std::string& name : skeleton.jointNames) {
    const auto renamed = names.find(name);
    if (renamed != names.end() && !renamed->second.empty() && skeleton.findJoint(renamed->second) < 0)
      name = renamed->second;
  }
}

}  // namespace

Result<CharacterRig> rigCharacter(const Character& input, AutoRigger& rigger,
                                  const CharacterRigOptions& options) {
  if (!reportProgress(options.progress, 0.0f, "preparing the mesh"))
    return cancelledError("preparing the mesh");
  const GatheredMesh gathered = gatherCharacterMesh(input);
  if (gathered.positions.empty()) {
    return makeError(ErrorCode::kInvalidData, "expected a character with at least one mesh, found none",
                     input.source.file);
  }
  Result<PreparedMesh> prepared = prepareMesh(gathered.positions, gathered.indices, options.prepare);
  if (!prepared) {
    Error error = prepared.error();
    if (error.file.empty()) error.file = input.source.file;
    return error;
  }
  const Transform toCanonical = prepared->frame.meshToCanonical();

  // Rig the analysis mesh (the decimated copy when there is one) in the canonical frame.
  const bool decimated = prepared->analysis.has_value();
  const std::vector<Vec3>& analysisSource = decimated ? prepared->analysis->positions : prepared->positions;
  const std::vector<std::uint32_t>& analysisIndices =
      decimated ? prepared->analysis->indices : prepared->indices;
  std::vector<Vec3> canonical;
  canonical.reserve(analysisSource.size());
  for (const Vec3& p : analysisSource) canonical.push_back(toCanonical.apply(p));
  AutoRigOptions rigOptions = options.rig;
  if (options.progress) rigOptions.progress = progressRange(options.progress, 0.1f, 0.95f);
  Result<RigResult> rig = rigger.rig(RigMesh{canonical, analysisIndices}, rigOptions);
  if (!rig) {
    Error error = rig.error();
    if (error.file.empty()) error.file = input.source.file;
    return error;
  }

  if (!reportProgress(options.progress, 0.95f, "writing the rig")) return cancelledError("writing the rig");
  // Back to every gathered vertex: analysis → welded → original.
  VertexInfluences welded = decimated ? remapped(rig->influences, prepared->analysis->sourceToDecimated)
                                      : std::move(rig->influences);
  const VertexInfluences perGathered = remapped(welded, prepared->weld.originalToWelded);

  CharacterRig result;
  result.preparation = prepared->report;
  result.report = std::move(rig->report);
  result.placement = placeRig(prepared->frame, options.normalize);
  const RigPlacement& placement = result.placement;
  for (size_t j = 0; j < rig->skeleton.restPose.size() && !placement.normalized; ++j) {
    if (rig->skeleton.parents[j] == kNoParent)
      rig->skeleton.restPose[j] = placement.canonicalToOutput * rig->skeleton.restPose[j];
  }
  Character& out = result.character;
  out.meshes = input.meshes;
  out.materials = input.materials;
  out.textures = input.textures;
  out.samplers = input.samplers;
  out.images = input.images;
  out.source = input.source;
  out.skeletons = {std::move(rig->skeleton)};
  renameJoints(out.skeletons.front(), options.jointNames);
  const Skeleton& skeleton = out.skeletons.front();

  std::vector<int> allJoints(skeleton.jointCount());
  std::iota(allJoints.begin(), allJoints.end(), 0);
  Result<Skin> skin = makeRestPoseSkin(skeleton, 0, allJoints, "rig");
  if (!skin) return skin.error();
  out.skins = {std::move(*skin)};

  const Mat3 rotation = placement.directionsToOutput();
  for (size_t g = 0; g < gathered.sources.size(); ++g) {
    const VertexSource& from = gathered.sources[g];
    Primitive& primitive = out.meshes[from.mesh].primitives[from.primitive];
    primitive.positions[from.vertex] = placement.toOutput(gathered.positions[g]);
  }
  for (size_t m = 0; m < out.meshes.size(); ++m) {
    for (size_t p = 0; p < out.meshes[m].primitives.size(); ++p) {
      Primitive& primitive = out.meshes[m].primitives[p];
      for (Vec3& n : primitive.normals) n = (rotation * n).normalized();
      for (Vec4& t : primitive.tangents) t.head<3>() = (rotation * t.head<3>()).normalized();
      primitive.influences.perVertex = perGathered.perVertex;
      primitive.influences.joints.assign(primitive.positions.size() * perGathered.perVertex, 0);
      primitive.influences.weights.assign(primitive.positions.size() * perGathered.perVertex, 0.0f);
    }
    out.instances.push_back(MeshInstance{static_cast<int>(m), 0, -1, 0});
  }
  const int k = perGathered.perVertex;
  for (size_t g = 0; g < gathered.sources.size(); ++g) {
    const VertexSource& from = gathered.sources[g];
    VertexInfluences& target = out.meshes[from.mesh].primitives[from.primitive].influences;
    for (int i = 0; i < k; ++i) {
      target.joints[from.vertex * k + i] = perGathered.joints[g * k + i];
      target.weights[from.vertex * k + i] = perGathered.weights[g * k + i];
    }
  }
  for (Mesh& mesh : out.meshes) {
    for (Primitive& primitive : mesh.primitives) {
      if (Status status = remapInfluencesToSkin(primitive.influences, out.skins.front()); !status) {
        return status.error();
      }
    }
  }
  out.source.conversions.push_back("rigged by \"" + result.report.rigger + "\"; " + placement.sentence());
  if (Status valid = out.validate(); !valid) return valid.error();
  if (!reportProgress(options.progress, 1.0f, "writing the rig")) return cancelledError("writing the rig");
  return result;
}

}  // namespace rigforge
