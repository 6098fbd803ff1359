#include "rigforge/editor/triangle_bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace rigforge::editor {

namespace {

constexpr float kBvhInfinity = std::numeric_limits<float>::infinity();
constexpr int kBvhBins = 16;
constexpr std::uint32_t kBvhMaxLeaf = 4;   // triangles; larger leaves are always split
constexpr float kBvhTraversalCost = 2.0f;  // of visiting a node, against 1 for testing a triangle
// Below this depth nodes split where the heuristic says; deeper ones at the median, so that the depth stays
// under 64 + 32 and within the traversal stack whatever the triangles.
constexpr int kBvhMaxHeuristicDepth = 64;
constexpr int kBvhStackSize = 128;
// Squared sine of the angle between the ray and a triangle's plane below which the two count as parallel.
constexpr float kBvhParallel = 1e-12f;
// Widens the far end of each box test by three float roundings (Pharr et al., "Robust ray–bounds
// intersection"), so that a triangle lying in a box face is never missed by its box.
constexpr float kBvhFarWidening = 1.0f + 2.0f * 3.0f * 0.5f * std::numeric_limits<float>::epsilon();

// An axis-aligned box, model space, metres; empty until it grows. Six plain floats that the compiler keeps in
// registers: GCC inlines neither Eigen's AlignedBox::extend nor vector min and max at -O2, and those calls
// and their stores were most of the refit's time.
struct BvhBox {
  float lowerX = kBvhInfinity, lowerY = kBvhInfinity, lowerZ = kBvhInfinity;
  float upperX = -kBvhInfinity, upperY = -kBvhInfinity, upperZ = -kBvhInfinity;

  void grow(const Vec3& lower, const Vec3& upper) {
    lowerX = std::min(lowerX, lower.x());
    lowerY = std::min(lowerY, lower.y());
    lowerZ = std::min(lowerZ, lower.z());
    upperX = std::max(upperX, upper.x());
    upperY = std::max(upperY, upper.y());
    upperZ = std::max(upperZ, upper.z());
  }
  void grow(const Vec3& point) { grow(point, point); }
  void grow(const BvhBox& box) { grow(box.lower(), box.upper()); }
  Vec3 lower() const { return Vec3(lowerX, lowerY, lowerZ); }
  Vec3 upper() const { return Vec3(upperX, upperY, upperZ); }
  float area() const {
    const float x = upperX - lowerX, y = upperY - lowerY, z = upperZ - lowerZ;
    return x >= 0.0f && y >= 0.0f && z >= 0.0f ? 2.0f * (x * y + y * z + z * x) : 0.0f;
  }
};

// The range of triangles (slots of the order) a node still to be built covers.
struct BvhTask {
  std::uint32_t node;
  std::uint32_t begin;
  std::uint32_t end;
  int depth;
};

// Where the heuristic would split a node: triangles whose centroid falls in a bin below `bin` on `axis` go
// left. `axis` is -1 when no split separates the triangles.
struct BvhSplit {
  int axis = -1;
  int bin = 0;
  float cost = std::numeric_limits<float>::infinity();  // Σ area × count of both sides
};

// Bins centroids along one axis of the centroids' box.
struct BvhBinning {
  float lower = 0.0f;
  float scale = 0.0f;  // bins per metre

  int binOf(float coordinate) const {
    return std::min(kBvhBins - 1, static_cast<int>((coordinate - lower) * scale));
  }
};

// Möller–Trumbore, both sides: true when the ray (unit `direction`) meets triangle abc at a distance in
// [0, maxDistance); a ray parallel to the plane and a degenerate triangle never meet it.
bool bvhIntersect(const Vec3& origin, const Vec3& direction, const Vec3& a, const Vec3& b, const Vec3& c,
                  float maxDistance, TrianglePick& hit) {
  const Vec3 edge1 = b - a;
  const Vec3 edge2 = c - a;
  const Vec3 p = direction.cross(edge2);
  const float det = edge1.dot(p);
  if (!(det * det > kBvhParallel * edge1.cross(edge2).squaredNorm())) return false;
  const float inverse = 1.0f / det;
  const Vec3 s = origin - a;
  const float u = s.dot(p) * inverse;
  if (!(u >= 0.0f && u <= 1.0f)) return false;
  const Vec3 q = s.cross(edge1);
  const float v = direction.dot(q) * inverse;
  if (!(v >= 0.0f && u + v <= 1.0f)) return false;
  const float distance = edge2.dot(q) * inverse;
  if (!(distance >= 0.0f && distance < maxDistance)) return false;
  hit.distance = distance;
  hit.u = u;
  hit.v = v;
  return true;
}

// Gives the unit direction of a ray; false when it has none (zero, NaN or infinite) or its origin is not
// finite.
bool bvhUnitDirection(const Ray& ray, Vec3& direction) {
  const float length = ray.direction.norm();
  if (!(length > 0.0f) || !std::isfinite(length) || !ray.origin.allFinite()) return false;
  direction = ray.direction / length;
  return true;
}

// The best split of the slots [begin, end) by binned SAH over all three axes in one pass.
BvhSplit bvhFindSplit(const std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                      const std::vector<Vec3>& centroids, const std::vector<BvhBox>& boxes,
                      const BvhBox& centroidBox) {
  std::array<BvhBinning, 3> binnings;
  std::array<std::array<BvhBox, kBvhBins>, 3> binBoxes;
  std::array<std::array<std::uint32_t, kBvhBins>, 3> binCounts{};
  std::array<bool, 3> usable{};
  for (int axis = 0; axis < 3; ++axis) {
    const float extent = centroidBox.upper()[axis] - centroidBox.lower()[axis];
    const float scale = static_cast<float>(kBvhBins) / extent;
    usable[axis] = extent > 0.0f && std::isfinite(scale);
    binnings[axis] = BvhBinning{centroidBox.lower()[axis], usable[axis] ? scale : 0.0f};
  }
  for (std::uint32_t slot = begin; slot < end; ++slot) {
    const std::uint32_t triangle = order[slot];
    for (int axis = 0; axis < 3; ++axis) {
      const int bin = binnings[axis].binOf(centroids[triangle][axis]);
      binBoxes[axis][bin].grow(boxes[triangle]);
      ++binCounts[axis][bin];
    }
  }
  BvhSplit best;
  for (int axis = 0; axis < 3; ++axis) {
    if (!usable[axis]) continue;
    std::array<float, kBvhBins> leftCost{};  // leftCost[k]: area × count of bins below k
    BvhBox left;
    std::uint32_t leftCount = 0;
    for (int k = 1; k < kBvhBins; ++k) {
      left.grow(binBoxes[axis][k - 1]);
      leftCount += binCounts[axis][k - 1];
      leftCost[k] = left.area() * static_cast<float>(leftCount);
    }
    BvhBox right;
    std::uint32_t rightCount = 0;
    for (int k = kBvhBins - 1; k >= 1; --k) {
      right.grow(binBoxes[axis][k]);
      rightCount += binCounts[axis][k];
      const std::uint32_t below = end - begin - rightCount;
      if (below == 0 || rightCount == 0) continue;
      const float cost = leftCost[k] + right.area() * static_cast<float>(rightCount);
      if (cost < best.cost) best = BvhSplit{axis, k, cost};
    }
  }
  return best;
}

}  // namespace

Result<TriangleBvh> TriangleBvh::build(std::span<const Vec3> positions,
                                       std::span<const std::uint32_t> indices) {
  for (size_t vertex = 0; vertex < positions.size(); ++vertex) {
    if (!positions[vertex].allFinite()) {
      return makeError(ErrorCode::kInvalidData,
                       "triangle bvh: expected finite vertex positions, found NaN or infinity at vertex " +
                           std::to_string(vertex));
    }
  }
  const size_t triangles = indices.size() / 3;
  for (size_t t = 0; t < triangles; ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t index = indices[3 * t + static_cast<size_t>(corner)];
      if (index >= positions.size()) {
        return makeError(ErrorCode::kInvalidData,
                         "triangle bvh: expected vertex indices below " + std::to_string(positions.size()) +
                             ", found " + std::to_string(index) + " in triangle " + std::to_string(t));
      }
    }
  }

  TriangleBvh bvh;
  bvh.positions_.assign(positions.begin(), positions.end());
  if (triangles == 0) return bvh;
  std::vector<Vec3> centroids(triangles);
  std::vector<BvhBox> boxes(triangles);
  bvh.order_.resize(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    BvhBox& box = boxes[t];
    for (size_t corner = 0; corner < 3; ++corner) {
      box.grow(positions[indices[3 * t + corner]]);
    }
    centroids[t] = 0.5f * (box.lower() + box.upper());
    bvh.order_[t] = static_cast<std::uint32_t>(t);
  }

  bvh.nodes_.reserve(2 * triangles - 1);
  bvh.nodes_.push_back(Node{});
  std::vector<BvhTask> tasks{{0, 0, static_cast<std::uint32_t>(triangles), 0}};
  while (!tasks.empty()) {
    const BvhTask task = tasks.back();
    tasks.pop_back();
    BvhBox bounds, centroidBox;
    for (std::uint32_t slot = task.begin; slot < task.end; ++slot) {
      bounds.grow(boxes[bvh.order_[slot]]);
      centroidBox.grow(centroids[bvh.order_[slot]]);
    }
    const std::uint32_t count = task.end - task.begin;
    Node& node = bvh.nodes_[task.node];
    node.lower = bounds.lower();
    node.upper = bounds.upper();
    node.first = task.begin;
    node.count = count;
    if (count <= 1) continue;

    auto* const first = bvh.order_.data() + task.begin;
    auto* const last = bvh.order_.data() + task.end;
    std::uint32_t* middle = nullptr;
    if (task.depth < kBvhMaxHeuristicDepth) {
      const BvhSplit split = bvhFindSplit(bvh.order_, task.begin, task.end, centroids, boxes, centroidBox);
      const float area = bounds.area();
      const bool worthIt = kBvhTraversalCost * area + split.cost < static_cast<float>(count) * area;
      if (count <= kBvhMaxLeaf && !worthIt) continue;
      if (split.axis >= 0) {
        const int axis = split.axis;
        const BvhBinning binning{
            centroidBox.lower()[axis],
            static_cast<float>(kBvhBins) / (centroidBox.upper()[axis] - centroidBox.lower()[axis])};
        middle = std::partition(first, last, [&](std::uint32_t triangle) {
          return binning.binOf(centroids[triangle][axis]) < split.bin;
        });
      }
    } else if (count <= kBvhMaxLeaf) {
      continue;
    }
    if (middle == nullptr || middle == first || middle == last) {
      // No split separates the centroids (or the tree is deep): halve along the longest centroid extent.
      int axis = 0;
      (centroidBox.upper() - centroidBox.lower()).maxCoeff(&axis);
      middle = first + count / 2;
      std::nth_element(first, middle, last, [&](std::uint32_t a, std::uint32_t b) {
        return centroids[a][axis] < centroids[b][axis];
      });
    }
    const auto split = static_cast<std::uint32_t>(middle - bvh.order_.data());
    const auto left = static_cast<std::uint32_t>(bvh.nodes_.size());
    bvh.nodes_[task.node].first = left;
    bvh.nodes_[task.node].count = 0;
    bvh.nodes_.push_back(Node{});
    bvh.nodes_.push_back(Node{});
    tasks.push_back({left + 1, split, task.end, task.depth + 1});
    tasks.push_back({left, task.begin, split, task.depth + 1});
  }

  bvh.corners_.resize(3 * triangles);
  for (size_t slot = 0; slot < triangles; ++slot) {
    for (size_t corner = 0; corner < 3; ++corner) {
      bvh.corners_[3 * slot + corner] = indices[3 * bvh.order_[slot] + corner];
    }
  }
  return bvh;
}

Status TriangleBvh::refit(std::span<const Vec3> positions) {
  if (positions.size() != positions_.size()) {
    return makeError(ErrorCode::kUsage, "triangle bvh: expected " + std::to_string(positions_.size()) +
                                            " vertex positions to refit, found " +
                                            std::to_string(positions.size()));
  }
  std::copy(positions.begin(), positions.end(), positions_.begin());
  refitBoxes();
  return {};
}

void TriangleBvh::refitBoxes() {
  for (size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    BvhBox box;
    if (node.count > 0) {
      const std::uint32_t* corner = corners_.data() + 3 * static_cast<size_t>(node.first);
      for (std::uint32_t k = 0; k < 3 * node.count; ++k) box.grow(positions_[corner[k]]);
    } else {
      const Node& left = nodes_[node.first];
      const Node& right = nodes_[node.first + 1];
      box.grow(left.lower, left.upper);
      box.grow(right.lower, right.upper);
    }
    node.lower = box.lower();
    node.upper = box.upper();
  }
}

TrianglePick TriangleBvh::pick(const Ray& ray) const {
  TrianglePick best;
  Vec3 direction;
  if (nodes_.empty() || !bvhUnitDirection(ray, direction)) return best;
  const Vec3 origin = ray.origin;
  Vec3 inverse;
  for (int axis = 0; axis < 3; ++axis) {
    const float d = direction[axis];
    inverse[axis] = 1.0f / (std::abs(d) < 1e-30f ? std::copysign(1e-30f, d) : d);
  }
  // Where the ray enters the node's box in front of its origin and before the best hit, or infinity.
  const auto enter = [&](const Node& node) {
    const Vec3 near = (node.lower - origin).cwiseProduct(inverse);
    const Vec3 far = (node.upper - origin).cwiseProduct(inverse);
    const float entry = std::max(near.cwiseMin(far).maxCoeff(), 0.0f);
    const float exit = near.cwiseMax(far).minCoeff() * kBvhFarWidening;
    return entry <= exit && entry < best.distance ? entry : std::numeric_limits<float>::infinity();
  };

  struct Pending {
    std::uint32_t node;
    float entry;
  };
  std::array<Pending, kBvhStackSize> stack;
  int size = 0;
  if (enter(nodes_[0]) < best.distance) stack[size++] = {0, 0.0f};
  while (size > 0) {
    const Pending pending = stack[--size];
    if (!(pending.entry < best.distance)) continue;
    const Node* node = &nodes_[pending.node];
    while (node->count == 0) {
      std::uint32_t near = node->first;
      std::uint32_t far = near + 1;
      float nearEntry = enter(nodes_[near]);
      float farEntry = enter(nodes_[far]);
      if (farEntry < nearEntry) {
        std::swap(near, far);
        std::swap(nearEntry, farEntry);
      }
      if (!(nearEntry < best.distance)) break;
      if (farEntry < best.distance && size < kBvhStackSize) stack[size++] = {far, farEntry};
      node = &nodes_[near];
    }
    if (node->count == 0) continue;
    for (std::uint32_t slot = node->first; slot < node->first + node->count; ++slot) {
      const std::uint32_t* corner = corners_.data() + 3 * static_cast<size_t>(slot);
      if (bvhIntersect(origin, direction, positions_[corner[0]], positions_[corner[1]], positions_[corner[2]],
                       best.distance, best)) {
        best.triangle = static_cast<int>(order_[slot]);
      }
    }
  }
  return best;
}

TrianglePick pickTriangles(const Ray& ray, std::span<const Vec3> positions,
                           std::span<const std::uint32_t> indices) {
  TrianglePick best;
  Vec3 direction;
  if (!bvhUnitDirection(ray, direction)) return best;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    if (indices[t] >= positions.size() || indices[t + 1] >= positions.size() ||
        indices[t + 2] >= positions.size()) {
      continue;
    }
    if (bvhIntersect(ray.origin, direction, positions[indices[t]], positions[indices[t + 1]],
                     positions[indices[t + 2]], best.distance, best)) {
      best.triangle = static_cast<int>(t / 3);
    }
  }
  return best;
}

int nearestVertexOfTriangle(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                            const TrianglePick& pick) {
  if (!pick.hit() || 3 * static_cast<size_t>(pick.triangle) + 2 >= indices.size()) return -1;
  const std::uint32_t* corners = indices.data() + 3 * static_cast<size_t>(pick.triangle);
  for (int k = 0; k < 3; ++k) {
    if (corners[k] >= positions.size()) return -1;
  }
  const Vec3 point = (1.0f - pick.u - pick.v) * positions[corners[0]] + pick.u * positions[corners[1]] +
                     pick.v * positions[corners[2]];
  int nearest = 0;
  for (int k = 1; k < 3; ++k) {
    if ((positions[corners[k]] - point).squaredNorm() < (positions[corners[nearest]] - point).squaredNorm()) {
      nearest = k;
    }
  }
  return static_cast<int>(corners[nearest]);
}

}  // namespace rigforge::editor
