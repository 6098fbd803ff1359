#include "rigforge/rig/heat_weights.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rigforge/rig/laplacian.hpp"
#include "rigforge/rig/nearest_bone.hpp"

namespace rigforge {

namespace {

// The heat source of one vertex: its H_ii and the bones that share p_i.
struct HeatSource {
  double heat = 0.0;
  int firstBone = 0;  // into HeatSources::bones
  int boneCount = 0;
};

struct HeatSources {
  std::vector<HeatSource> ofVertex;
  std::vector<int> bones;
  int sourceVertices = 0;
};

HeatSources findHeatSources(std::span<const Vec3> positions, std::span<const std::uint32_t> globalIds,
                            const BoneSet& bones, const TriangleBvh* bvh, const HeatOptions& options,
                            float diagonal) {
  const float epsilon = 1e-5f * diagonal;
  const double minDistance = std::max(static_cast<double>(options.minDistanceFraction) * diagonal, 1e-9);
  NearestBoneQuery query(bones, bvh, epsilon);
  HeatSources sources;
  sources.ofVertex.resize(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const std::uint32_t id = globalIds.empty() ? static_cast<std::uint32_t>(v) : globalIds[v];
    query.measure(positions[v]);
    const std::span<const int> order = query.order();
    const std::span<const float> distance = query.distances();
    int rank = 0;
    while (rank < static_cast<int>(order.size()) && !query.visible(order[rank], id)) ++rank;
    if (rank == static_cast<int>(order.size())) continue;
    const float nearest = distance[order[rank]];
    HeatSource& source = sources.ofVertex[v];
    source.firstBone = static_cast<int>(sources.bones.size());
    sources.bones.push_back(order[rank]);
    const float limit = nearest * (1.0f + options.tieTolerance) + epsilon;
    for (int next = rank + 1; next < static_cast<int>(order.size()) && distance[order[next]] <= limit;
         ++next) {
      if (query.visible(order[next], id)) sources.bones.push_back(order[next]);
    }
    source.boneCount = static_cast<int>(sources.bones.size()) - source.firstBone;
    const double d = std::max(static_cast<double>(nearest), minDistance);
    source.heat = options.heatConstant / (d * d);
    ++sources.sourceVertices;
  }
  return sources;
}

}  // namespace

HeatResult computeHeatWeights(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              std::span<const std::uint32_t> globalIds, const BoneSet& bones,
                              const TriangleBvh* bvh, const HeatOptions& options, float diagonal,
                              WeightTable& table) {
  HeatResult result;
  const int n = static_cast<int>(positions.size());
  const HeatSources sources = findHeatSources(positions, globalIds, bones, bvh, options, diagonal);
  result.sourceVertices = sources.sourceVertices;
  if (sources.sourceVertices == 0) {
    result.outcome = HeatOutcome::kNoVisibleBone;
    result.detail = "expected a vertex that sees a bone, found none of " + std::to_string(n);
    return result;
  }
  CotangentLaplacian laplacian = buildCotangentLaplacian(positions, indices, options.laplacian);
  result.degenerateTriangles = laplacian.degenerateTriangles;
  Eigen::SparseMatrix<double> system = laplacian.stiffness;
  for (int v = 0; v < n; ++v) system.coeffRef(v, v) += laplacian.areas[v] * sources.ofVertex[v].heat;

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success) {
    result.outcome = HeatOutcome::kFactorizationFailed;
    result.detail = "expected a positive definite heat system, found the LDLT factorization failing";
    return result;
  }
  std::vector<bool> heated(bones.boneCount(), false);
  for (const HeatSource& source : sources.ofVertex) {
    for (int k = 0; k < source.boneCount; ++k) heated[sources.bones[source.firstBone + k]] = true;
  }
  Eigen::VectorXd rhs(n);
  for (int bone = 0; bone < bones.boneCount(); ++bone) {
    if (!heated[bone]) continue;
    rhs.setZero();
    for (int v = 0; v < n; ++v) {
      const HeatSource& source = sources.ofVertex[v];
      for (int k = 0; k < source.boneCount; ++k) {
        if (sources.bones[source.firstBone + k] == bone) {
          rhs[v] = laplacian.areas[v] * source.heat / source.boneCount;
        }
      }
    }
    const Eigen::VectorXd w = solver.solve(rhs);
    ++result.solves;
    if (solver.info() != Eigen::Success || !w.allFinite()) {
      result.outcome = HeatOutcome::kFactorizationFailed;
      result.detail = "expected finite heat weights, found a failed solve for bone " + std::to_string(bone);
      return result;
    }
    for (int v = 0; v < n; ++v) table.row(v)[bone] = static_cast<float>(std::clamp(w[v], 0.0, 1.0));
  }
  return result;
}

}  // namespace rigforge
