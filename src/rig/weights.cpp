#include "rigforge/rig/weights.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "bone_segments.hpp"
#include "heat_weights.hpp"
#include "nearest_bone.hpp"
#include "rigforge/rig/bone_visibility.hpp"
#include "voxel_weights.hpp"
#include "weights_components.hpp"
#include "weights_table.hpp"

namespace rigforge {

namespace {

Status validateInput(const WeightsMesh& mesh, const Skeleton& skeleton, const WeightsOptions& options) {
  if (mesh.positions.empty()) {
    return makeError(ErrorCode::kInvalidData, "expected a mesh with vertices to weight, found none");
  }
  if (mesh.indices.size() % 3 != 0) {
    return makeError(ErrorCode::kInvalidData, "expected a multiple of 3 triangle indices, found " +
                                                  std::to_string(mesh.indices.size()));
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      return makeError(ErrorCode::kInvalidData, "indices[" + std::to_string(i) +
                                                    "]: expected a vertex index below " +
                                                    std::to_string(mesh.positions.size()) + ", found " +
                                                    std::to_string(mesh.indices[i]));
    }
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (!mesh.positions[v].allFinite()) {
      return makeError(ErrorCode::kInvalidData, "positions[" + std::to_string(v) +
                                                    "]: expected a finite position, found a NaN or Inf");
    }
  }
  if (!mesh.componentIds.empty() && mesh.componentIds.size() != mesh.positions.size()) {
    return makeError(ErrorCode::kInvalidData, "component ids: expected one per vertex (" +
                                                  std::to_string(mesh.positions.size()) + "), found " +
                                                  std::to_string(mesh.componentIds.size()));
  }
  if (skeleton.empty())
    return makeError(ErrorCode::kInvalidData, "expected a skeleton with joints, found none");
  if (skeleton.jointCount() > 65535) {
    return makeError(ErrorCode::kUnsupported,
                     "expected at most 65535 joints, found " + std::to_string(skeleton.jointCount()));
  }
  if (options.influences != 4 && options.influences != 8) {
    return makeError(ErrorCode::kUsage,
                     "influences: expected 4 or 8, found " + std::to_string(options.influences));
  }
  if (options.heatFallback == WeightsMethod::kHeat) {
    return makeError(ErrorCode::kUsage, "heat fallback: expected voxel or nearest, found heat");
  }
  if (!(options.smoothStrength > 0.0f && options.smoothStrength <= 1.0f) || options.smoothIterations < 0) {
    return makeError(ErrorCode::kUsage, "smoothing: expected iterations >= 0 and strength in (0, 1], found " +
                                            std::to_string(options.smoothIterations) + " and " +
                                            std::to_string(options.smoothStrength));
  }
  if (!(options.nearest.falloffPower > 0.0f) || !(options.pruneBelow >= 0.0f && options.pruneBelow < 1.0f)) {
    return makeError(ErrorCode::kUsage,
                     "expected a nearest falloff power > 0 and a prune fraction in [0, 1), found " +
                         std::to_string(options.nearest.falloffPower) + " and " +
                         std::to_string(options.pruneBelow));
  }
  return {};
}

// The vertices and triangles of one component, in local numbering.
struct ComponentMesh {
  std::vector<std::uint32_t> globalIds;
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
};

std::vector<ComponentMesh> splitComponents(const WeightsMesh& mesh, const VertexComponents& components) {
  std::vector<ComponentMesh> parts(components.count);
  std::vector<std::uint32_t> local(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    ComponentMesh& part = parts[components.ofVertex[v]];
    local[v] = static_cast<std::uint32_t>(part.positions.size());
    part.globalIds.push_back(static_cast<std::uint32_t>(v));
    part.positions.push_back(mesh.positions[v]);
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const int c0 = components.ofVertex[mesh.indices[t]];
    // Given component ids may cut through a triangle; such a triangle belongs to no component's solve.
    if (components.ofVertex[mesh.indices[t + 1]] != c0 || components.ofVertex[mesh.indices[t + 2]] != c0)
      continue;
    for (int k = 0; k < 3; ++k) parts[c0].indices.push_back(local[mesh.indices[t + k]]);
  }
  return parts;
}

// The longest side of the bounding box of `positions`, metres.
float extent(std::span<const Vec3> positions) {
  Vec3 lower = positions[0], upper = positions[0];
  for (const Vec3& p : positions) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  return (upper - lower).maxCoeff();
}

// Fills the rows of `vertices` (global ids) with nearest-bone weights without visibility.
void fillNearest(const WeightsMesh& mesh, std::span<const std::uint32_t> vertices, const BoneSet& bones,
                 const WeightsOptions& options, float epsilon, WeightTable& table) {
  std::vector<Vec3> positions;
  for (std::uint32_t v : vertices) positions.push_back(mesh.positions[v]);
  WeightTable local(static_cast<int>(positions.size()), bones.boneCount());
  NearestOptions nearest = options.nearest;
  nearest.visibility = false;
  computeNearestWeights(positions, vertices, bones, nullptr, nearest, epsilon, local);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    std::copy(local.row(static_cast<int>(i)), local.row(static_cast<int>(i)) + bones.boneCount(),
              table.row(static_cast<int>(vertices[i])));
  }
}

void copyRows(const WeightTable& local, std::span<const std::uint32_t> globalIds, WeightTable& table) {
  for (std::size_t i = 0; i < globalIds.size(); ++i) {
    std::copy(local.row(static_cast<int>(i)), local.row(static_cast<int>(i)) + local.boneCount,
              table.row(static_cast<int>(globalIds[i])));
  }
}

// Bone heat per component, with the fallback for each component heat cannot solve. Each component is its
// share of the vertices in `progress`; cancelled when `progress` returns false.
Status runHeat(const std::vector<ComponentMesh>& parts, const BoneSet& bones, const TriangleBvh& bvh,
               const WeightsOptions& options, float diagonal, float meshExtent, WeightTable& table,
               WeightsReport& report, const ProgressCallback& progress) {
  const float epsilon = 1e-5f * diagonal;
  const float vertexCount = static_cast<float>(table.vertexCount);
  std::size_t done = 0;  // vertices of the components before this one
  for (std::size_t c = 0; c < parts.size(); ++c) {
    const ComponentMesh& part = parts[c];
    ComponentWeightsReport& entry = report.components[c];
    const ProgressCallback partProgress =
        progressRange(progress, static_cast<float>(done) / vertexCount,
                      static_cast<float>(done + part.positions.size()) / vertexCount);
    done += part.positions.size();
    WeightTable local(static_cast<int>(part.positions.size()), bones.boneCount());
    const HeatResult heat = computeHeatWeights(part.positions, part.indices, part.globalIds, bones, &bvh,
                                               options.heat, diagonal, local, partProgress);
    if (heat.outcome == HeatOutcome::kCancelled) return cancelledError("heat weights");
    if (heat.outcome == HeatOutcome::kSolved) {
      copyRows(local, part.globalIds, table);
      if (heat.degenerateTriangles > 0) {
        entry.note =
            std::to_string(heat.degenerateTriangles) + " degenerate triangles left out of the Laplacian";
      }
      continue;
    }
    entry.fellBack = true;
    entry.method = options.heatFallback;
    entry.note = heat.detail;
    std::fill(local.values.begin(), local.values.end(), 0.0f);
    if (options.heatFallback == WeightsMethod::kVoxel) {
      // Same voxel size as for the whole mesh: a small piece gets a coarse grid of its own size.
      VoxelOptions voxelOptions = options.voxel;
      const int scaled =
          static_cast<int>(std::ceil(options.voxel.resolution * extent(part.positions) / meshExtent));
      voxelOptions.resolution =
          std::min(options.voxel.resolution, std::max(scaled, 8 + 4 * voxelOptions.closingRadius));
      // The failed heat solve reported up to 0.8 of the component at most; the fallback gets the rest.
      Result<VoxelWeightsResult> voxel = computeVoxelWeights(
          part.positions, part.indices, bones, voxelOptions, local, progressRange(partProgress, 0.8f, 1.0f));
      if (voxel) {
        copyRows(local, part.globalIds, table);
        continue;
      }
      if (voxel.error().code == ErrorCode::kCancelled) return voxel.error();
      entry.method = WeightsMethod::kNearest;
      entry.note += "; voxel binding failed too: " + voxel.error().message;
    }
    computeNearestWeights(part.positions, part.globalIds, bones, &bvh, options.nearest, epsilon, local);
    copyRows(local, part.globalIds, table);
  }
  return {};
}

}  // namespace

Result<SkinWeights> computeSkinWeights(const WeightsMesh& mesh, const Skeleton& skeleton,
                                       const WeightsOptions& options) {
  if (Status status = validateInput(mesh, skeleton, options); !status) return status.error();
  const std::string stage = std::string(toString(options.method)) + " weights";
  Result<BoneSet> boneSet = buildBoneSet(skeleton, options.joints, options.leafLengthFraction);
  if (!boneSet) return boneSet.error();
  const BoneSet& bones = *boneSet;

  const VertexComponents components =
      mesh.componentIds.empty() ? findVertexComponents(static_cast<int>(mesh.positions.size()), mesh.indices)
                                : compactComponents(mesh.componentIds);
  const std::vector<ComponentMesh> parts = splitComponents(mesh, components);
  Vec3 lower = mesh.positions[0], upper = mesh.positions[0];
  for (const Vec3& p : mesh.positions) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  const float diagonal = std::max((upper - lower).norm(), 1e-6f);
  const float epsilon = 1e-5f * diagonal;

  SkinWeights out;
  WeightsReport& report = out.report;
  report.requested = options.method;
  for (std::size_t c = 0; c < parts.size(); ++c) {
    ComponentWeightsReport entry;
    entry.component = static_cast<int>(c);
    entry.vertexCount = static_cast<int>(parts[c].positions.size());
    entry.triangleCount = static_cast<int>(parts[c].indices.size() / 3);
    entry.method = options.method;
    report.components.push_back(entry);
  }

  // Progress: the method's own 0.05–0.9 (bone heat per component, voxel paths per bone; nearest bone in one
  // step), the rest setting up and finishing.
  if (!reportProgress(options.progress, 0.0f, stage)) return cancelledError(stage);
  WeightTable table(static_cast<int>(mesh.positions.size()), bones.boneCount());
  std::unique_ptr<TriangleBvh> bvh;
  if (options.method == WeightsMethod::kHeat || options.nearest.visibility) {
    bvh = std::make_unique<TriangleBvh>(mesh.positions, mesh.indices);
  }
  if (!reportProgress(options.progress, 0.05f, stage)) return cancelledError(stage);
  const ProgressCallback methodProgress = progressRange(options.progress, 0.05f, 0.9f);
  switch (options.method) {
    case WeightsMethod::kHeat:
      if (Status status = runHeat(parts, bones, *bvh, options, diagonal,
                                  std::max(extent(mesh.positions), 1e-6f), table, report, methodProgress);
          !status)
        return status.error();
      break;
    case WeightsMethod::kNearest: {
      const int blind =
          computeNearestWeights(mesh.positions, {}, bones, bvh.get(), options.nearest, epsilon, table);
      if (blind > 0 && options.nearest.visibility) {
        report.warnings.push_back(
            std::to_string(blind) +
            " vertices see no bone through the mesh and use the nearest bone regardless");
      }
      break;
    }
    case WeightsMethod::kVoxel: {
      Result<VoxelWeightsResult> voxel =
          computeVoxelWeights(mesh.positions, mesh.indices, bones, options.voxel, table, methodProgress);
      if (!voxel) return voxel.error();
      for (int bone : voxel->bonesOutside) {
        report.warnings.push_back(
            "joint '" + skeleton.jointNames[bones.joints[bone]] +
            "' lies outside the voxelized volume: its distances start at the nearest voxel");
      }
      break;
    }
  }

  if (!reportProgress(options.progress, 0.9f, "finishing weights"))
    return cancelledError("finishing weights");
  std::vector<std::uint32_t> unusable;
  for (int v = 0; v < table.vertexCount; ++v) {
    if (!rowUsable(table.row(v), table.boneCount)) unusable.push_back(static_cast<std::uint32_t>(v));
  }
  if (!unusable.empty()) {
    fillNearest(mesh, unusable, bones, options, epsilon, table);
    report.warnings.push_back(std::to_string(unusable.size()) + " vertices got no weight from " +
                              toString(options.method) + " and use the nearest bone");
  }
  for (int v = 0; v < table.vertexCount; ++v) {
    float* row = table.row(v);
    float sum = 0.0f;
    for (int b = 0; b < table.boneCount; ++b) sum += row[b];
    for (int b = 0; b < table.boneCount; ++b) row[b] /= sum;
  }
  smoothWeightTable(table, mesh.indices, options.smoothIterations, options.smoothStrength);
  out.influences = toInfluences(table, bones.joints, options.influences, options.pruneBelow);
  if (!reportProgress(options.progress, 1.0f, "finishing weights"))
    return cancelledError("finishing weights");
  return out;
}

}  // namespace rigforge
