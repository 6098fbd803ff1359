#include "rigforge/eval/rig_metrics_skin.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rigforge {

namespace {

// Per triangle corner i (the edge from corner i to the next corner): whether some frame stretches it beyond
// `stretch` × its rest length, an edge shorter than the mesh's mean edge counting as that long (marching
// cubes and scans have slivers whose tiny edges double under any deformation).
std::vector<std::uint8_t> tornEdgeFlags(std::span<const Vec3> rest, std::span<const std::uint32_t> indices,
                                        std::span<const Vec3> frames, size_t frameCount, float stretch) {
  const size_t vertexCount = rest.size();
  std::vector<std::uint8_t> torn(indices.size(), 0);
  double lengthSum = 0.0;
  for (size_t i = 0; i < indices.size(); ++i) {
    const std::uint32_t a = indices[i];
    const std::uint32_t b = indices[i - i % 3 + (i + 1) % 3];
    if (a < vertexCount && b < vertexCount) lengthSum += (rest[a] - rest[b]).norm();
  }
  const float meanLength = indices.empty() ? 0.0f : static_cast<float>(lengthSum / indices.size());
  for (size_t i = 0; i < indices.size(); ++i) {
    const std::uint32_t a = indices[i];
    const std::uint32_t b = indices[i - i % 3 + (i + 1) % 3];
    if (a >= vertexCount || b >= vertexCount) continue;
    const float restLength = std::max((rest[a] - rest[b]).norm(), meanLength);
    if (restLength <= 0.0f) continue;
    for (size_t f = 0; f < frameCount; ++f) {
      const size_t base = f * vertexCount;
      if ((frames[base + a] - frames[base + b]).norm() > stretch * restLength) {
        torn[i] = 1;
        break;
      }
    }
  }
  return torn;
}

// Per vertex: whether it belongs to an edge flagged in `edges` (and, when `unless` is given, not flagged
// there).
std::vector<std::uint8_t> tornEdgeVertices(std::span<const std::uint32_t> indices, size_t vertexCount,
                                           const std::vector<std::uint8_t>& edges,
                                           const std::vector<std::uint8_t>* unless) {
  std::vector<std::uint8_t> torn(vertexCount, 0);
  for (size_t i = 0; i < indices.size(); ++i) {
    if (!edges[i] || (unless != nullptr && (*unless)[i])) continue;
    const std::uint32_t a = indices[i];
    const std::uint32_t b = indices[i - i % 3 + (i + 1) % 3];
    if (a < vertexCount && b < vertexCount) torn[a] = torn[b] = 1;
  }
  return torn;
}

// Per vertex: whether the evaluated rig leaves it behind (see compareSkinnedMotion).
std::vector<std::uint8_t> stuckVertexFlags(std::span<const Vec3> rest, std::span<const Vec3> evaluated,
                                           std::span<const Vec3> reference, size_t frameCount,
                                           const SkinComparisonOptions& options) {
  const size_t vertexCount = rest.size();
  std::vector<std::uint8_t> stuck(vertexCount, 0);
  for (size_t v = 0; v < vertexCount; ++v) {
    float farthest = 0.0f;
    size_t at = 0;
    for (size_t f = 0; f < frameCount; ++f) {
      const float motion = (reference[f * vertexCount + v] - rest[v]).norm();
      if (motion > farthest) {
        farthest = motion;
        at = f;
      }
    }
    if (farthest > options.stuckMinMotion &&
        (evaluated[at * vertexCount + v] - rest[v]).norm() < options.stuckFraction * farthest)
      stuck[v] = 1;
  }
  return stuck;
}

// Everything measured per vertex (and per vertex and frame), before it is summed up by group.
struct VertexSkinFigures {
  size_t frames = 0;
  std::vector<float> distances;                                      // frames × #V, frame-major, metres
  std::vector<std::uint8_t> torn, referenceTorn, tornBeyond, stuck;  // #V flags
};

VertexSkinFigures measureVertices(std::span<const Vec3> rest, std::span<const std::uint32_t> indices,
                                  std::span<const Vec3> evaluated, std::span<const Vec3> reference,
                                  const SkinComparisonOptions& options) {
  VertexSkinFigures figures;
  const size_t vertexCount = rest.size();
  figures.frames = evaluated.size() / vertexCount;
  figures.distances.resize(evaluated.size());
  for (size_t i = 0; i < evaluated.size(); ++i) figures.distances[i] = (evaluated[i] - reference[i]).norm();
  const std::vector<std::uint8_t> tornEvaluated =
      tornEdgeFlags(rest, indices, evaluated, figures.frames, options.tornStretch);
  const std::vector<std::uint8_t> tornReference =
      tornEdgeFlags(rest, indices, reference, figures.frames, options.tornStretch);
  figures.torn = tornEdgeVertices(indices, vertexCount, tornEvaluated, nullptr);
  figures.referenceTorn = tornEdgeVertices(indices, vertexCount, tornReference, nullptr);
  figures.tornBeyond = tornEdgeVertices(indices, vertexCount, tornEvaluated, &tornReference);
  figures.stuck = stuckVertexFlags(rest, evaluated, reference, figures.frames, options);
  return figures;
}

// The comparison of the vertices of `group` (every vertex when groupOfVertex is empty).
SkinComparison summarizeGroup(const VertexSkinFigures& figures, size_t vertexCount, float height,
                              std::span<const int> groupOfVertex, int group,
                              const SkinComparisonOptions& options) {
  SkinComparison result;
  result.frames = static_cast<int>(figures.frames);
  const auto member = [&](size_t v) { return groupOfVertex.empty() || groupOfVertex[v] == group; };
  const double beyond = height > 0.0f ? 0.01 * options.beyondPercent * height : INFINITY;
  std::vector<float> distances;
  double sum = 0.0;
  for (size_t v = 0; v < vertexCount; ++v) {
    if (!member(v)) continue;
    ++result.vertices;
    float farthest = 0.0f;
    for (size_t f = 0; f < figures.frames; ++f) {
      const float d = figures.distances[f * vertexCount + v];
      distances.push_back(d);
      sum += d;
      farthest = std::max(farthest, d);
    }
    result.max = std::max(result.max, static_cast<double>(farthest));
    if (farthest > beyond) ++result.verticesBeyond;
    result.tornVertices += figures.torn[v];
    result.referenceTornVertices += figures.referenceTorn[v];
    result.tornBeyondReference += figures.tornBeyond[v];
    result.stuckVertices += figures.stuck[v];
  }
  if (distances.empty()) return result;
  result.mean = sum / static_cast<double>(distances.size());
  const size_t rank = std::min(distances.size() - 1, static_cast<size_t>(0.95 * distances.size()));
  std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(rank), distances.end());
  result.p95 = distances[rank];
  result.verticesBeyondPercent = 100.0 * result.verticesBeyond / result.vertices;
  if (height > 0.0f) {
    result.meanPercent = 100.0 * result.mean / height;
    result.p95Percent = 100.0 * result.p95 / height;
    result.maxPercent = 100.0 * result.max / height;
  }
  return result;
}

bool comparable(std::span<const Vec3> rest, std::span<const Vec3> evaluated,
                std::span<const Vec3> reference) {
  return !rest.empty() && evaluated.size() == reference.size() && evaluated.size() % rest.size() == 0;
}

}  // namespace

SkinComparison compareSkinnedMotion(std::span<const Vec3> rest, std::span<const std::uint32_t> indices,
                                    std::span<const Vec3> evaluated, std::span<const Vec3> reference,
                                    float height, const SkinComparisonOptions& options) {
  if (!comparable(rest, evaluated, reference)) return {};
  if (evaluated.empty()) return SkinComparison{.vertices = static_cast<int>(rest.size())};
  const VertexSkinFigures figures = measureVertices(rest, indices, evaluated, reference, options);
  return summarizeGroup(figures, rest.size(), height, {}, 0, options);
}

std::vector<SkinComparison> compareSkinnedMotionByGroup(std::span<const Vec3> rest,
                                                        std::span<const std::uint32_t> indices,
                                                        std::span<const Vec3> evaluated,
                                                        std::span<const Vec3> reference, float height,
                                                        std::span<const int> groupOfVertex, int groupCount,
                                                        const SkinComparisonOptions& options) {
  if (!comparable(rest, evaluated, reference) || groupOfVertex.size() != rest.size() || groupCount < 0)
    return {};
  const VertexSkinFigures figures = measureVertices(rest, indices, evaluated, reference, options);
  std::vector<SkinComparison> groups;
  for (int g = 0; g < groupCount; ++g)
    groups.push_back(summarizeGroup(figures, rest.size(), height, groupOfVertex, g, options));
  return groups;
}

}  // namespace rigforge
