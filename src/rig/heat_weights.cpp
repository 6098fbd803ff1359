#include "heat_weights.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "nearest_bone.hpp"
#include "rigforge/rig/laplacian.hpp"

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
  bool cancelled = false;  // the progress callback stopped the search
};

constexpr std::size_t kHeatVerticesPerReport = 4096;

// The heat sources of every vertex; reports to `progress` every kHeatVerticesPerReport vertices, as 0–0.5.
HeatSources findHeatSources(std::span<const Vec3> positions, std::span<const Vec3> normals,
                            std::span<const std::uint32_t> globalIds, const BoneSet& bones,
                            const TriangleBvh* bvh, const HeatOptions& options, float diagonal,
                            const ProgressCallback& progress) {
  const float epsilon = 1e-5f * diagonal;
  const float jointTolerance = 1e-4f * diagonal;  // how near a bone's nearest point must be to a shared joint
  const double minDistance = std::max(static_cast<double>(options.minDistanceFraction) * diagonal, 1e-9);
  NearestBoneQuery query(bones, bvh, epsilon);
  HeatSources sources;
  sources.ofVertex.resize(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    if (v % kHeatVerticesPerReport == 0 &&
        !reportProgress(progress, 0.5f * static_cast<float>(v) / static_cast<float>(positions.size()),
                        "heat weights")) {
      sources.cancelled = true;
      return sources;
    }
    const std::uint32_t id = globalIds.empty() ? static_cast<std::uint32_t>(v) : globalIds[v];
    query.measure(positions[v], normals[v], options.normalAlignment);
    const std::span<const int> order = query.order();
    const std::span<const float> apparent = query.apparentDistances();
    int rank = 0;
    while (rank < static_cast<int>(order.size()) && !query.visible(order[rank], id)) ++rank;
    if (rank == static_cast<int>(order.size())) continue;
    const float nearest = apparent[order[rank]];
    HeatSource& source = sources.ofVertex[v];
    source.firstBone = static_cast<int>(sources.bones.size());
    sources.bones.push_back(order[rank]);
    const float limit = nearest * (1.0f + options.tieTolerance) + epsilon;
    for (int next = rank + 1; next < static_cast<int>(order.size()) && apparent[order[next]] <= limit;
         ++next) {
      if (query.visible(order[next], id)) sources.bones.push_back(order[next]);
    }
    source.boneCount = static_cast<int>(sources.bones.size()) - source.firstBone;
    // Two bones tied at the joint they share (a heel, behind both the shin and the foot): the child takes the
    // vertex, so a heel moves with its foot instead of half with the shin.
    if (source.boneCount == 2) {
      const int first = sources.bones[static_cast<size_t>(source.firstBone)];
      const int second = sources.bones[static_cast<size_t>(source.firstBone) + 1];
      const int owner = sharedJointOwner(bones, positions[v], first, second, jointTolerance);
      if (owner >= 0) {
        sources.bones.resize(static_cast<size_t>(source.firstBone));
        sources.bones.push_back(owner);
        source.boneCount = 1;
      }
    }
    const double d = std::max(static_cast<double>(query.distances()[order[rank]]), minDistance);
    source.heat = options.heatConstant / (d * d);
    ++sources.sourceVertices;
  }
  return sources;
}

using HeatLdlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;
using HeatColumns = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Solves P^T L D L^T P X = B for every column of `columns` (#V by #bones, row-major: one vertex's
// right-hand sides side by side) with the factorization in `solver`: the same arithmetic as one
// solver.solve per column, but one pass over L forward and one backward update a whole row of right-hand
// sides each, instead of two passes over L per bone (L is read from memory twice, not 2 × #bones times).
void solveHeatColumns(const HeatLdlt& solver, HeatColumns& columns) {
  const Eigen::SparseMatrix<double>& lower = solver.matrixL().nestedExpression();
  const Eigen::Index n = columns.rows();
  const Eigen::Index width = columns.cols();
  if (solver.permutationP().size() > 0) columns = solver.permutationP() * columns;
  double* x = columns.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* xj = x + j * width;
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, j); it; ++it) {
      if (it.index() <= j) continue;
      double* xi = x + it.index() * width;
      const double l = it.value();
      for (Eigen::Index k = 0; k < width; ++k) xi[k] -= l * xj[k];
    }
  }
  const Eigen::VectorXd& diagonal = solver.vectorD();
  for (Eigen::Index j = 0; j < n; ++j) {
    double* xj = x + j * width;
    const double inverse = 1.0 / diagonal[j];
    for (Eigen::Index k = 0; k < width; ++k) xj[k] *= inverse;
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    double* xj = x + j * width;
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, j); it; ++it) {
      if (it.index() <= j) continue;
      const double* xi = x + it.index() * width;
      const double l = it.value();
      for (Eigen::Index k = 0; k < width; ++k) xj[k] -= l * xi[k];
    }
  }
  if (solver.permutationPinv().size() > 0) columns = solver.permutationPinv() * columns;
}

}  // namespace

HeatResult computeHeatWeights(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              std::span<const std::uint32_t> globalIds, const BoneSet& bones,
                              const TriangleBvh* bvh, const HeatOptions& options, float diagonal,
                              WeightTable& table, const ProgressCallback& progress) {
  HeatResult result;
  const int n = static_cast<int>(positions.size());
  const std::vector<Vec3> normals = computeVertexNormals(positions, indices);
  const HeatSources sources =
      findHeatSources(positions, normals, globalIds, bones, bvh, options, diagonal, progress);
  if (sources.cancelled || !reportProgress(progress, 0.5f, "heat weights")) {
    result.outcome = HeatOutcome::kCancelled;
    return result;
  }
  result.sourceVertices = sources.sourceVertices;
  if (sources.sourceVertices == 0) {
    result.outcome = HeatOutcome::kNoVisibleBone;
    result.detail = "expected a vertex that sees a bone, found none of " + std::to_string(n);
    return result;
  }
  CotangentLaplacian laplacian = buildCotangentLaplacian(positions, indices, options.laplacian);
  result.degenerateTriangles = laplacian.degenerateTriangles;
  Eigen::SparseMatrix<double> system = std::move(laplacian.stiffness);
  for (int v = 0; v < n; ++v) system.coeffRef(v, v) += laplacian.areas[v] * sources.ofVertex[v].heat;

  const HeatLdlt solver(system);
  if (solver.info() != Eigen::Success) {
    result.outcome = HeatOutcome::kFactorizationFailed;
    result.detail = "expected a positive definite heat system, found the LDLT factorization failing";
    return result;
  }
  if (!reportProgress(progress, 0.8f, "heat weights")) {
    result.outcome = HeatOutcome::kCancelled;
    return result;
  }
  // Right-hand sides of the bones that heat at least one vertex, side by side.
  std::vector<int> column(bones.boneCount(), -1);
  std::vector<int> heatedBones;
  for (const HeatSource& source : sources.ofVertex) {
    for (int k = 0; k < source.boneCount; ++k) {
      const int bone = sources.bones[source.firstBone + k];
      if (column[bone] < 0) {
        column[bone] = static_cast<int>(heatedBones.size());
        heatedBones.push_back(bone);
      }
    }
  }
  HeatColumns w = HeatColumns::Zero(n, static_cast<Eigen::Index>(heatedBones.size()));
  for (int v = 0; v < n; ++v) {
    const HeatSource& source = sources.ofVertex[v];
    for (int k = 0; k < source.boneCount; ++k) {
      w(v, column[sources.bones[source.firstBone + k]]) = laplacian.areas[v] * source.heat / source.boneCount;
    }
  }
  solveHeatColumns(solver, w);
  result.solves = static_cast<int>(heatedBones.size());
  for (std::size_t c = 0; c < heatedBones.size(); ++c) {
    if (!w.col(static_cast<Eigen::Index>(c)).allFinite()) {
      result.outcome = HeatOutcome::kFactorizationFailed;
      result.detail =
          "expected finite heat weights, found a failed solve for bone " + std::to_string(heatedBones[c]);
      return result;
    }
  }
  if (!reportProgress(progress, 1.0f, "heat weights")) {
    result.outcome = HeatOutcome::kCancelled;
    return result;
  }
  for (int v = 0; v < n; ++v) {
    float* row = table.row(v);
    for (std::size_t c = 0; c < heatedBones.size(); ++c) {
      row[heatedBones[c]] = static_cast<float>(std::clamp(w(v, static_cast<Eigen::Index>(c)), 0.0, 1.0));
    }
  }
  return result;
}

}  // namespace rigforge
