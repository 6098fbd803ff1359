#include "rigforge/eval/rig_metrics_skin.hpp"

#include <algorithm>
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

// Vertices of the edges flagged in `edges` (and, when `unless` is given, not flagged there).
int countTornEdgeVertices(std::span<const std::uint32_t> indices, size_t vertexCount,
                          const std::vector<std::uint8_t>& edges, const std::vector<std::uint8_t>* unless) {
  std::vector<std::uint8_t> torn(vertexCount, 0);
  for (size_t i = 0; i < indices.size(); ++i) {
    if (!edges[i] || (unless != nullptr && (*unless)[i])) continue;
    const std::uint32_t a = indices[i];
    const std::uint32_t b = indices[i - i % 3 + (i + 1) % 3];
    if (a < vertexCount && b < vertexCount) torn[a] = torn[b] = 1;
  }
  return static_cast<int>(std::count(torn.begin(), torn.end(), std::uint8_t{1}));
}

}  // namespace

SkinComparison compareSkinnedMotion(std::span<const Vec3> rest, std::span<const std::uint32_t> indices,
                                    std::span<const Vec3> evaluated, std::span<const Vec3> reference,
                                    float height, const SkinComparisonOptions& options) {
  SkinComparison result;
  const size_t vertexCount = rest.size();
  if (vertexCount == 0 || evaluated.size() != reference.size() || evaluated.size() % vertexCount != 0)
    return result;
  const size_t frameCount = evaluated.size() / vertexCount;
  result.frames = static_cast<int>(frameCount);
  result.vertices = static_cast<int>(vertexCount);
  if (frameCount == 0) return result;

  std::vector<float> distances(evaluated.size());
  double sum = 0.0;
  for (size_t i = 0; i < evaluated.size(); ++i) {
    distances[i] = (evaluated[i] - reference[i]).norm();
    sum += distances[i];
    result.max = std::max(result.max, static_cast<double>(distances[i]));
  }
  result.mean = sum / static_cast<double>(distances.size());
  const size_t rank = std::min(distances.size() - 1, static_cast<size_t>(0.95 * distances.size()));
  std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(rank), distances.end());
  result.p95 = distances[rank];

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
    if (farthest <= options.stuckMinMotion) continue;
    if ((evaluated[at * vertexCount + v] - rest[v]).norm() < options.stuckFraction * farthest)
      ++result.stuckVertices;
  }
  const std::vector<std::uint8_t> tornEvaluated =
      tornEdgeFlags(rest, indices, evaluated, frameCount, options.tornStretch);
  const std::vector<std::uint8_t> tornReference =
      tornEdgeFlags(rest, indices, reference, frameCount, options.tornStretch);
  result.tornVertices = countTornEdgeVertices(indices, vertexCount, tornEvaluated, nullptr);
  result.referenceTornVertices = countTornEdgeVertices(indices, vertexCount, tornReference, nullptr);
  result.tornBeyondReference = countTornEdgeVertices(indices, vertexCount, tornEvaluated, &tornReference);
  if (height > 0.0f) {
    result.meanPercent = 100.0 * result.mean / height;
    result.p95Percent = 100.0 * result.p95 / height;
    result.maxPercent = 100.0 * result.max / height;
  }
  return result;
}

}  // namespace rigforge
