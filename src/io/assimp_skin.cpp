#include "assimp_skin.hpp"

#include <assimp/mesh.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace rigforge::assimp_detail {

namespace {

constexpr float kWeightSumTolerance = 1e-3f;

// Relative tolerance under which two offset matrices of one bone count as the same binding.
constexpr float kOffsetTolerance = 1e-4f;

int jointOfBone(const ImportContext& context, const aiBone& bone) {
  const auto found = context.nodes.jointOfOriginalName.find(toString(bone.mName));
  return found == context.nodes.jointOfOriginalName.end() ? -1 : found->second;
}

bool sameMatrix(const Mat4& a, const Mat4& b) {
  const float size = std::max(1.0f, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
  return (a - b).cwiseAbs().maxCoeff() <= kOffsetTolerance * size;
}

int slotFor(SkinBinding& binding, int joint, const Mat4& inverseBind) {
  const auto [entry, inserted] = binding.slotOfJoint.emplace(joint, static_cast<int>(binding.joints.size()));
  if (inserted) {
    binding.joints.push_back(joint);
    binding.inverseBindMatrices.push_back(inverseBind);
  }
  return entry->second;
}

// One bone weight of one vertex, before sorting.
struct Influence {
  int slot;
  float weight;
};

}  // namespace

bool bonesAgree(const ImportContext& context, const aiMesh& mesh, const SkinBinding& binding) {
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone* bone = mesh.mBones[b];
    if (bone == nullptr) continue;
    const auto slot = binding.slotOfJoint.find(jointOfBone(context, *bone));
    if (slot == binding.slotOfJoint.end()) continue;
    if (!sameMatrix(binding.inverseBindMatrices[slot->second], toMat4(bone->mOffsetMatrix))) return false;
  }
  return true;
}

void addBones(const ImportContext& context, const aiMesh& mesh, SkinBinding& binding,
              InfluenceRepairs& repairs) {
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone* bone = mesh.mBones[b];
    if (bone == nullptr) continue;
    const int joint = jointOfBone(context, *bone);
    if (joint < 0) {
      ++repairs.missingBones;
      continue;
    }
    slotFor(binding, joint, toMat4(bone->mOffsetMatrix));
  }
}

VertexInfluences buildInfluences(const ImportContext& context, const aiMesh& mesh, int meshNodeJoint,
                                 SkinBinding& binding, InfluenceRepairs& repairs) {
  const unsigned vertexCount = mesh.mNumVertices;
  // Two passes over the weights (count, then fill) into one flat array: no allocation per vertex.
  std::vector<unsigned> offsets(vertexCount + 1, 0);
  std::vector<int> slotOfBone(mesh.mNumBones, -1);
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone* bone = mesh.mBones[b];
    if (bone == nullptr) continue;
    const int joint = jointOfBone(context, *bone);
    if (joint < 0) continue;
    slotOfBone[b] = binding.slotOfJoint.at(joint);
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      const aiVertexWeight& weight = bone->mWeights[w];
      if (weight.mVertexId >= vertexCount) {
        ++repairs.outOfRangeWeights;
        continue;
      }
      if (weight.mWeight > 0.0f) ++offsets[weight.mVertexId + 1];
    }
  }
  for (unsigned v = 0; v < vertexCount; ++v) offsets[v + 1] += offsets[v];
  std::vector<Influence> all(offsets[vertexCount]);
  std::vector<unsigned> fill(offsets.begin(), offsets.end() - 1);
  int widest = 0;
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    if (slotOfBone[b] < 0) continue;
    const aiBone* bone = mesh.mBones[b];
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      const aiVertexWeight& weight = bone->mWeights[w];
      if (weight.mVertexId >= vertexCount || !(weight.mWeight > 0.0f)) continue;
      all[fill[weight.mVertexId]++] =
          Influence{slotOfBone[b], std::isfinite(weight.mWeight) ? weight.mWeight : 0.0f};
    }
  }
  for (unsigned v = 0; v < vertexCount; ++v)
    widest = std::max(widest, static_cast<int>(offsets[v + 1] - offsets[v]));

  VertexInfluences influences;
  influences.perVertex = widest <= 4 ? 4 : kMaxInfluences;
  const int per = influences.perVertex;
  influences.joints.assign(static_cast<size_t>(vertexCount) * per, 0);
  influences.weights.assign(static_cast<size_t>(vertexCount) * per, 0.0f);
  int rigidSlot = -1;
  for (unsigned v = 0; v < vertexCount; ++v) {
    const auto begin = all.begin() + offsets[v];
    const auto end = all.begin() + offsets[v + 1];
    const int count = static_cast<int>(end - begin);
    std::uint16_t* joints = influences.joints.data() + static_cast<size_t>(v) * per;
    float* weights = influences.weights.data() + static_cast<size_t>(v) * per;
    float sum = 0.0f;
    for (auto it = begin; it != end; ++it) sum += it->weight;
    if (!(sum > 0.0f)) {
      if (rigidSlot < 0) rigidSlot = slotFor(binding, meshNodeJoint, Mat4::Identity());
      joints[0] = static_cast<std::uint16_t>(rigidSlot);
      weights[0] = 1.0f;
      ++repairs.unweightedVertices;
      continue;
    }
    if (std::abs(sum - 1.0f) > kWeightSumTolerance) ++repairs.unnormalizedVertices;
    if (count > per) {
      std::partial_sort(begin, begin + per, end,
                        [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
      ++repairs.droppedInfluenceVertices;
    }
    const int kept = std::min(count, per);
    for (int i = 0; i < kept; ++i) {
      joints[i] = static_cast<std::uint16_t>(begin[i].slot);
      weights[i] = begin[i].weight;
    }
    normalizeInfluences(joints, weights, per);
  }
  return influences;
}

}  // namespace rigforge::assimp_detail
