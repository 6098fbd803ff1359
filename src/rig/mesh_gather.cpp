#include "rigforge/rig/mesh_gather.hpp"

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

GatheredMesh gatherCharacterMesh(const Character& character) {
  GatheredMesh gathered;
  std::vector<bool> placed(character.meshes.size(), false);
  const auto add = [&gathered, &character](int meshIndex, const Mat4& transform) {
    const Mesh& mesh = character.meshes[meshIndex];
    for (int p = 0; p < int(mesh.primitives.size()); ++p) {
      const Primitive& primitive = mesh.primitives[p];
      const std::uint32_t base = std::uint32_t(gathered.positions.size());
      for (int v = 0; v < primitive.vertexCount(); ++v) {
        gathered.positions.push_back((transform * primitive.positions[v].homogeneous()).head<3>());
        gathered.sources.push_back(VertexSource{meshIndex, p, v});
      }
      for (size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
        for (int c = 0; c < 3; ++c) gathered.indices.push_back(base + primitive.indices[i + c]);
      }
    }
  };
  std::vector<std::vector<Mat4>> model(character.skeletons.size());
  for (const MeshInstance& instance : character.instances) {
    if (instance.mesh < 0 || size_t(instance.mesh) >= character.meshes.size()) continue;
    Mat4 transform = Mat4::Identity();
    if (instance.skin < 0 && instance.node >= 0 && instance.skeleton >= 0 &&
        size_t(instance.skeleton) < character.skeletons.size()) {
      const Skeleton& skeleton = character.skeletons[instance.skeleton];
      if (model[instance.skeleton].empty())
        model[instance.skeleton] = computeModelMatrices(skeleton, Pose::rest(skeleton));
      if (instance.node < skeleton.jointCount()) transform = model[instance.skeleton][instance.node];
    }
    placed[instance.mesh] = true;
    add(instance.mesh, transform);
  }
  for (size_t m = 0; m < character.meshes.size(); ++m) {
    if (!placed[m]) add(int(m), Mat4::Identity());
  }
  return gathered;
}

}  // namespace rigforge
