#include "nearest_bone.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace rigforge {

namespace {

// Candidates tested for visibility per vertex by the nearest-bone method (the rest are too far to matter).
constexpr int kVisibilityCandidates = 8;

// The |cos θ| below which a bone's apparent distance grows no more (84°: a bone beside the surface).
constexpr float kLeastAlignment = 0.1f;

}  // namespace

NearestBoneQuery::NearestBoneQuery(const BoneSet& bones, const TriangleBvh* bvh, float epsilon)
    : bones_(bones),
      bvh_(bvh),
      epsilon_(epsilon),
      distance_(bones.boneCount()),
      apparent_(bones.boneCount()),
      closest_(bones.boneCount()),
      order_(bones.boneCount()) {}

void NearestBoneQuery::measure(const Vec3& point, const Vec3& normal, float normalAlignment) {
  point_ = point;
  distancesToBones(bones_, point, distance_, closest_);
  for (size_t b = 0; b < distance_.size(); ++b) {
    apparent_[b] = distance_[b];
    if (!(normalAlignment > 0.0f) || !(distance_[b] > 0.0f)) continue;
    const float aligned = std::max(std::abs(normal.dot(closest_[b] - point)) / distance_[b], kLeastAlignment);
    apparent_[b] = distance_[b] / (normalAlignment == 1.0f ? aligned : std::pow(aligned, normalAlignment));
  }
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return apparent_[a] < apparent_[b] || (apparent_[a] == apparent_[b] && a < b);
  });
}

bool NearestBoneQuery::visible(int bone, std::uint32_t vertex) const {
  if (bvh_ == nullptr) return true;
  const float length = distance_[bone];
  if (!(length > epsilon_)) return true;
  return !bvh_->segmentBlocked(point_, closest_[bone], vertex, epsilon_ / length);
}

int computeNearestWeights(std::span<const Vec3> positions, std::span<const std::uint32_t> globalIds,
                          const BoneSet& bones, const TriangleBvh* bvh, const NearestOptions& options,
                          float epsilon, WeightTable& table) {
  NearestBoneQuery query(bones, options.visibility ? bvh : nullptr, epsilon);
  const int boneCount = bones.boneCount();
  const int candidates = std::min(boneCount, kVisibilityCandidates);
  std::vector<bool> usable(boneCount);
  int blind = 0;
  for (int v = 0; v < static_cast<int>(positions.size()); ++v) {
    const std::uint32_t id = globalIds.empty() ? static_cast<std::uint32_t>(v) : globalIds[v];
    query.measure(positions[v]);
    const std::span<const int> order = query.order();
    std::fill(usable.begin(), usable.end(), true);
    if (options.visibility && bvh != nullptr) {
      bool anyVisible = false;
      for (int rank = 0; rank < boneCount; ++rank) {
        const bool seen = rank < candidates && query.visible(order[rank], id);
        usable[order[rank]] = seen;
        anyVisible = anyVisible || seen;
      }
      if (!anyVisible) {
        ++blind;
        std::fill(usable.begin(), usable.end(), true);
      }
    }
    float* row = table.row(v);
    std::fill(row, row + boneCount, 0.0f);
    int nearest = order[0];
    for (int bone : order) {
      if (usable[bone]) {
        nearest = bone;
        break;
      }
    }
    if (options.rigid) {
      row[nearest] = 1.0f;
      continue;
    }
    // Offsetting by a small length keeps a vertex lying on a bone finite and its neighbours smooth.
    const float offset = epsilon;
    const float nearestDistance = query.distances()[nearest] + offset;
    for (int bone = 0; bone < boneCount; ++bone) {
      if (!usable[bone]) continue;
      const float ratio = nearestDistance / (query.distances()[bone] + offset);
      row[bone] = std::pow(ratio, options.falloffPower);
    }
  }
  return blind;
}

}  // namespace rigforge
