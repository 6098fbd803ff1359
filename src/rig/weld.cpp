#include "rigforge/rig/weld.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace rigforge {

namespace {

// Open-addressing table from a cell key to the first welded vertex in that cell (others chained by `next`).
class CellTable {
 public:
  explicit CellTable(size_t expected) {
    size_t capacity = 16;
    while (capacity < 2 * expected) capacity *= 2;
    keys_.assign(capacity, kEmpty);
    heads_.assign(capacity, 0);
    mask_ = capacity - 1;
  }

  // Head of the chain for `key`, or kNone.
  std::uint32_t find(std::uint64_t key) const {
    for (size_t slot = hash(key);; slot = (slot + 1) & mask_) {
      if (keys_[slot] == key) return heads_[slot];
      if (keys_[slot] == kEmpty) return kNone;
    }
  }

  // Sets the chain head for `key`, returning the previous head (kNone if new).
  std::uint32_t exchange(std::uint64_t key, std::uint32_t head) {
    for (size_t slot = hash(key);; slot = (slot + 1) & mask_) {
      if (keys_[slot] == key) return std::exchange(heads_[slot], head);
      if (keys_[slot] == kEmpty) {
        keys_[slot] = key;
        heads_[slot] = head;
        return kNone;
      }
    }
  }

  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

 private:
  static constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();
  size_t hash(std::uint64_t key) const { return size_t((key * 0x9E3779B97F4A7C15ull) >> 17) & mask_; }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> heads_;
  size_t mask_ = 0;
};

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kBias = 1 << 20;
  constexpr std::uint64_t kMask = (1u << 21) - 1;
  return (std::uint64_t(x + kBias) & kMask) | ((std::uint64_t(y + kBias) & kMask) << 21) |
         ((std::uint64_t(z + kBias) & kMask) << 42);
}

}  // namespace

Result<WeldResult> weldVertices(std::span<const Vec3> positions, const WeldOptions& options) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!positions[i].allFinite()) {
      return makeError(ErrorCode::kInvalidData, "expected finite vertex coordinates, found a NaN or infinity",
                       {}, "positions[" + std::to_string(i) + "]");
    }
    lo = lo.cwiseMin(positions[i]);
    hi = hi.cwiseMax(positions[i]);
  }
  WeldResult result;
  if (positions.empty()) return result;
  const float diagonal = (hi - lo).norm();
  result.tolerance = std::max(options.relativeTolerance * diagonal, std::numeric_limits<float>::min());
  // Cells no smaller than a 2^20-th of the extent, so keys fit in 21 bits per axis.
  const float cell = std::max(result.tolerance, (hi - lo).maxCoeff() / float(1 << 20));
  const float limit2 = result.tolerance * result.tolerance;
  CellTable table(positions.size());
  std::vector<std::uint32_t> next;
  result.map.originalToWelded.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const Vec3 c = (positions[i] - lo) / cell;
    const std::int64_t x = std::int64_t(c.x()), y = std::int64_t(c.y()), z = std::int64_t(c.z());
    std::uint32_t match = CellTable::kNone;
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          for (std::uint32_t w = table.find(cellKey(x + dx, y + dy, z + dz)); w != CellTable::kNone;
               w = next[w]) {
            if ((result.positions[w] - positions[i]).squaredNorm() <= limit2 && w < match) match = w;
          }
        }
      }
    }
    if (match == CellTable::kNone) {
      match = std::uint32_t(result.positions.size());
      result.positions.push_back(positions[i]);
      result.map.weldedToOriginal.push_back(std::uint32_t(i));
      next.push_back(table.exchange(cellKey(x, y, z), match));
    }
    result.map.originalToWelded[i] = match;
  }
  return result;
}

}  // namespace rigforge
