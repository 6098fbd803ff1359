#include "rigforge/armature/body_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "joint_index.hpp"

namespace rigforge {

namespace {

using armature_detail::at;

// Forward extent of the legs' last two segments, × skeleton extent, above which the toes decide the facing
// over the names (clear), and above which they decide it when there are no names (faint).
constexpr float kClearToes = 0.03f;
constexpr float kFaintToes = 0.01f;

// Shape and size of the subtree of limbs below (and including) each limb.
struct SubtreeStats {
  std::vector<int> limbCount;   // limbs in the subtree
  std::vector<int> jointCount;  // chain joints in the subtree
  std::vector<float> length;    // metres: summed bone lengths in the subtree, incoming bones included
};

SubtreeStats subtreeStats(const Skeleton& skeleton, const std::vector<Vec3>& positions, const LimbSet& set) {
  const size_t n = set.limbs.size();
  SubtreeStats stats{std::vector<int>(n, 1), std::vector<int>(n, 0), std::vector<float>(n, 0.0f)};
  for (size_t i = 0; i < n; ++i) {
    const Limb& limb = set.limbs[i];
    stats.jointCount[i] = limb.jointCount();
    for (int joint : limb.joints) {
      const int parent = skeleton.parents[at(joint)];
      if (parent != kNoParent) stats.length[i] += (positions[at(joint)] - positions[at(parent)]).norm();
    }
    if (limb.tip >= 0) stats.length[i] += (positions[at(limb.tip)] - positions[at(limb.effector())]).norm();
  }
  // Limbs are ordered by first joint, so children come after parents: accumulate backwards.
  for (size_t i = n; i-- > 0;) {
    const int parent = set.limbs[i].parentLimb;
    if (parent < 0) continue;
    stats.limbCount[at(parent)] += stats.limbCount[i];
    stats.jointCount[at(parent)] += stats.jointCount[i];
    stats.length[at(parent)] += stats.length[i];
  }
  return stats;
}

struct LimbPair {
  int a = -1;
  int b = -1;
  float size = 0.0f;  // metres: mean subtree length
};

// Sibling limbs whose subtrees have the same shape and similar size, largest first.
std::vector<LimbPair> findPairs(const LimbSet& set, const SubtreeStats& stats, float minLength) {
  std::vector<LimbPair> candidates;
  for (size_t i = 0; i < set.limbs.size(); ++i) {
    for (size_t j = i + 1; j < set.limbs.size(); ++j) {
      if (set.limbs[i].parentLimb != set.limbs[j].parentLimb || set.limbs[i].parentLimb < 0) continue;
      if (stats.limbCount[i] != stats.limbCount[j]) continue;
      if (std::abs(stats.jointCount[i] - stats.jointCount[j]) > 1) continue;
      const float shorter = std::min(stats.length[i], stats.length[j]);
      const float longer = std::max(stats.length[i], stats.length[j]);
      if (longer < minLength || shorter < 0.75f * longer) continue;
      candidates.push_back({static_cast<int>(i), static_cast<int>(j), 0.5f * (shorter + longer)});
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const LimbPair& x, const LimbPair& y) { return x.size > y.size; });
  std::vector<LimbPair> pairs;
  std::vector<bool> used(set.limbs.size(), false);
  for (const LimbPair& pair : candidates) {
    if (used[at(pair.a)] || used[at(pair.b)]) continue;
    used[at(pair.a)] = used[at(pair.b)] = true;
    pairs.push_back(pair);
  }
  return pairs;
}

Vec3 rootPosition(const LimbSet& set, const std::vector<Vec3>& positions, int limb) {
  return positions[at(set.limbs[at(limb)].root())];
}

Vec3 pairMid(const LimbSet& set, const std::vector<Vec3>& positions, const LimbPair& pair) {
  return 0.5f * (rootPosition(set, positions, pair.a) + rootPosition(set, positions, pair.b));
}

// Every point of limb `limb`'s chain (joints, then the tip).
std::vector<Vec3> chainPoints(const LimbSet& set, const std::vector<Vec3>& positions, int limb) {
  std::vector<Vec3> points;
  for (int joint : set.limbs[at(limb)].joints) points.push_back(positions[at(joint)]);
  if (set.limbs[at(limb)].tip >= 0) points.push_back(positions[at(set.limbs[at(limb)].tip)]);
  return points;
}

bool inSubtree(const LimbSet& set, int limb, int ancestor) {
  for (int l = limb; l >= 0; l = set.limbs[at(l)].parentLimb) {
    if (l == ancestor) return true;
  }
  return false;
}

// The root limb with the largest subtree: the body (other roots are props or mesh nodes).
int mainRootLimb(const LimbSet& set, const SubtreeStats& stats) {
  int best = -1;
  for (size_t i = 0; i < set.limbs.size(); ++i) {
    if (set.limbs[i].parentLimb >= 0) continue;
    if (best < 0 || stats.length[i] > stats.length[at(best)]) best = static_cast<int>(i);
  }
  return best;
}

// Without arms: the largest limb that leaves the legs' ancestry (the spine), searched upwards from the legs.
int trunkLimb(const LimbSet& set, const SubtreeStats& stats, const LimbPair& legs) {
  for (int p = set.limbs[at(legs.a)].parentLimb; p >= 0; p = set.limbs[at(p)].parentLimb) {
    int best = -1;
    for (size_t i = 0; i < set.limbs.size(); ++i) {
      const int limb = static_cast<int>(i);
      if (set.limbs[i].parentLimb != p || inSubtree(set, legs.a, limb) || limb == legs.b) continue;
      if (best < 0 || stats.length[i] > stats.length[at(best)]) best = limb;
    }
    if (best >= 0) return best;
  }
  return -1;
}

}  // namespace

Vec3 BodyFrame::toBody(const Vec3& point) const { return directionToBody(point - origin) / height; }

Vec3 BodyFrame::directionToBody(const Vec3& direction) const { return directionToCanonical(direction); }

BodyFrame detectBodyFrame(const Skeleton& skeleton, const std::vector<Vec3>& positions, const LimbSet& set,
                          const std::vector<int>& leftHint) {
  BodyFrame frame;
  if (set.limbs.empty() || positions.size() != at(skeleton.jointCount())) return frame;
  const SubtreeStats stats = subtreeStats(skeleton, positions, set);
  const int root = mainRootLimb(set, stats);
  frame.origin = positions[at(set.limbs[at(root)].effector())];

  Eigen::AlignedBox3f box;
  for (const Limb& limb : set.limbs) {
    for (int joint : limb.joints) box.extend(positions[at(joint)]);
  }
  const float extent = std::max(box.sizes().maxCoeff(), 1e-6f);
  std::vector<LimbPair> pairs = findPairs(set, stats, 0.15f * extent);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                             [&](const LimbPair& p) { return !inSubtree(set, p.a, root); }),
              pairs.end());
  if (pairs.size() > 2) pairs.resize(2);
  // The legs are the pair nearest the pelvis.
  std::sort(pairs.begin(), pairs.end(), [&](const LimbPair& x, const LimbPair& y) {
    return (pairMid(set, positions, x) - frame.origin).norm() <
           (pairMid(set, positions, y) - frame.origin).norm();
  });
  const LimbPair* legs = nullptr;
  const LimbPair* arms = nullptr;
  if (pairs.size() == 2) {
    legs = &pairs[0];
    arms = &pairs[1];
  } else if (pairs.size() == 1) {
    // A lone pair near the pelvis is the legs, else the arms.
    const float distance = (pairMid(set, positions, pairs[0]) - frame.origin).norm();
    (distance < 0.25f * extent ? legs : arms) = &pairs[0];
  }

  Vec3 up = Vec3::UnitY();
  if (legs || arms) {
    // Up: leg roots → arm roots, or pair roots → centroid of everything outside the pair.
    Vec3 centroid = Vec3::Zero();
    int counted = 0;
    const LimbPair* pair = legs ? legs : arms;
    for (size_t i = 0; i < set.limbs.size(); ++i) {
      if (inSubtree(set, static_cast<int>(i), pair->a) || inSubtree(set, static_cast<int>(i), pair->b))
        continue;
      for (int joint : set.limbs[i].joints) {
        centroid += positions[at(joint)];
        ++counted;
      }
    }
    Vec3 direction = Vec3::Zero();
    const int trunk = legs && !arms ? trunkLimb(set, stats, *legs) : -1;
    if (legs && arms) {
      direction = pairMid(set, positions, *arms) - pairMid(set, positions, *legs);
    } else if (trunk >= 0) {
      direction = positions[at(set.limbs[at(trunk)].effector())] - pairMid(set, positions, *legs);
    } else if (counted > 0) {
      centroid /= static_cast<float>(counted);
      direction =
          legs ? centroid - pairMid(set, positions, *legs) : pairMid(set, positions, *arms) - centroid;
    }
    if (direction.norm() > 1e-6f * extent) {
      up = direction.normalized();
      frame.upDetected = true;
    }
  }

  // Lateral axis from the pairs (sign arbitrary until the facing is known).
  Vec3 lateral = Vec3::Zero();
  for (const LimbPair* pair : {legs, arms}) {
    if (!pair) continue;
    Vec3 axis = rootPosition(set, positions, pair->a) - rootPosition(set, positions, pair->b);
    // Roots may coincide (CMU's hip joints start at the pelvis): use the chains' mean points then.
    if (axis.norm() < 0.02f * extent) {
      Vec3 ma = Vec3::Zero(), mb = Vec3::Zero();
      for (const Vec3& p : chainPoints(set, positions, pair->a)) ma += p;
      for (const Vec3& p : chainPoints(set, positions, pair->b)) mb += p;
      axis = ma / static_cast<float>(chainPoints(set, positions, pair->a).size()) -
             mb / static_cast<float>(chainPoints(set, positions, pair->b).size());
    }
    axis -= up * up.dot(axis);
    if (lateral.dot(axis) < 0.0f) axis = -axis;
    lateral += axis;
  }
  if (lateral.norm() < 1e-6f * extent) lateral = Vec3::UnitX() - up * up.x();
  if (lateral.norm() < 1e-6f) lateral = up.unitOrthogonal();
  lateral.normalize();
  Vec3 forward = lateral.cross(up).normalized();

  // Facing: the toes point forward (last two segments of each leg, horizontal part).
  float toes = 0.0f;
  if (legs) {
    for (int limb : {legs->a, legs->b}) {
      const std::vector<Vec3> points = chainPoints(set, positions, limb);
      for (size_t k = points.size() >= 3 ? points.size() - 3 : 0; k + 1 < points.size(); ++k) {
        toes += forward.dot(points[k + 1] - points[k]);
      }
    }
  }
  // Names: the joints called left should be on the +left side.
  float named = 0.0f;
  for (int j = 0; j < skeleton.jointCount() && at(j) < leftHint.size(); ++j) {
    named += static_cast<float>(leftHint[at(j)]) * up.cross(forward).dot(positions[at(j)] - frame.origin);
  }
  const float namedSign = std::abs(named) > 1e-6f * extent ? (named > 0.0f ? 1.0f : -1.0f) : 0.0f;
  // Clear toes decide; faint ones (a fitted rig on a mesh without feet, shins leaning back) only when the
  // names say nothing.
  float sign = 0.0f;
  if (std::abs(toes) > kClearToes * extent || (namedSign == 0.0f && std::abs(toes) > kFaintToes * extent)) {
    sign = toes > 0.0f ? 1.0f : -1.0f;
    frame.facingDetected = true;
  } else {
    sign = namedSign;
  }
  if (sign == 0.0f) sign = forward.z() >= 0.0f ? 1.0f : -1.0f;
  frame.up = up;
  frame.facing = sign * forward;
  frame.left = frame.up.cross(frame.facing).normalized();

  float low = std::numeric_limits<float>::max(), high = -std::numeric_limits<float>::max();
  for (const Limb& limb : set.limbs) {
    for (int joint : limb.joints) {
      low = std::min(low, frame.up.dot(positions[at(joint)]));
      high = std::max(high, frame.up.dot(positions[at(joint)]));
    }
    if (limb.tip >= 0) high = std::max(high, frame.up.dot(positions[at(limb.tip)]));
  }
  frame.height = std::max(high - low, 1e-6f);

  const auto leftFirst = [&](const LimbPair* pair, int* out) {
    if (!pair) return;
    Vec3 ma = Vec3::Zero(), mb = Vec3::Zero();
    for (const Vec3& p : chainPoints(set, positions, pair->a)) ma += p;
    for (const Vec3& p : chainPoints(set, positions, pair->b)) mb += p;
    const bool aLeft = frame.left.dot(ma / static_cast<float>(chainPoints(set, positions, pair->a).size())) >
                       frame.left.dot(mb / static_cast<float>(chainPoints(set, positions, pair->b).size()));
    out[0] = aLeft ? pair->a : pair->b;
    out[1] = aLeft ? pair->b : pair->a;
  };
  leftFirst(legs, frame.legs);
  leftFirst(arms, frame.arms);
  return frame;
}

}  // namespace rigforge
