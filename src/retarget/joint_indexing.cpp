#include "rigforge/retarget/joint_indexing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rigforge {

const char* toString(JointIndexing indexing) {
  switch (indexing) {
    case JointIndexing::kByIndex:
      return "index";
    case JointIndexing::kArcLength:
      return "arc-length";
    case JointIndexing::kNearest:
      return "nearest";
  }
  return "arc-length";
}

std::optional<JointIndexing> parseJointIndexing(std::string_view name) {
  for (JointIndexing each : {JointIndexing::kByIndex, JointIndexing::kArcLength, JointIndexing::kNearest}) {
    if (name == toString(each)) return each;
  }
  return std::nullopt;
}

namespace {

Vec3 jointPosition(const ChainGeometry& chain, int position) {
  return chain.restPositions[static_cast<size_t>(chain.limb->joints[static_cast<size_t>(position)])];
}

// Cumulative rest length from limb position `from` to each position up to `to`, metres.
std::vector<float> cumulativeLengths(const ChainGeometry& chain, int from, int to) {
  std::vector<float> lengths(static_cast<size_t>(to - from + 1), 0.0f);
  for (int i = from + 1; i <= to; ++i) {
    lengths[static_cast<size_t>(i - from)] = lengths[static_cast<size_t>(i - from - 1)] +
                                             (jointPosition(chain, i) - jointPosition(chain, i - 1)).norm();
  }
  return lengths;
}

// The fraction of a segment at which target position `i` lies: by rest arc length, or by index when the
// segment has no length.
float segmentFraction(const std::vector<float>& lengths, int offset) {
  const float total = lengths.back();
  if (total > 1e-8f) return lengths[static_cast<size_t>(offset)] / total;
  return static_cast<float>(offset) / static_cast<float>(lengths.size() - 1);
}

JointSample sampleAtFraction(const ChainGeometry& source, int s0, int s1, float fraction) {
  const std::vector<float> lengths = cumulativeLengths(source, s0, s1);
  const float total = lengths.back();
  const std::vector<int>& joints = source.limb->joints;
  const float count = static_cast<float>(s1 - s0);
  for (int k = 0; k < s1 - s0; ++k) {
    const float start =
        total > 1e-8f ? lengths[static_cast<size_t>(k)] / total : static_cast<float>(k) / count;
    const float end =
        total > 1e-8f ? lengths[static_cast<size_t>(k + 1)] / total : static_cast<float>(k + 1) / count;
    if (fraction <= end || k == s1 - s0 - 1) {
      const float span = end - start;
      const float t = span > 1e-8f ? std::clamp((fraction - start) / span, 0.0f, 1.0f) : 0.0f;
      const int a = joints[static_cast<size_t>(s0 + k)];
      const int b = joints[static_cast<size_t>(s0 + k + 1)];
      if (t < 1e-4f) return {a, a, 0.0f};
      if (t > 1.0f - 1e-4f) return {b, b, 0.0f};
      return {a, b, t};
    }
  }
  return {joints[static_cast<size_t>(s0)], joints[static_cast<size_t>(s0)], 0.0f};
}

JointSample nearestSample(const ChainGeometry& source, const ChainGeometry& target, int s0, int s1, int i) {
  const Vec3 aim = target.frame->toBody(jointPosition(target, i));
  int best = s0;
  float bestDistance = std::numeric_limits<float>::max();
  for (int k = s0; k <= s1; ++k) {
    const float distance = (source.frame->toBody(jointPosition(source, k)) - aim).squaredNorm();
    if (distance < bestDistance) {
      bestDistance = distance;
      best = k;
    }
  }
  const int joint = source.limb->joints[static_cast<size_t>(best)];
  return {joint, joint, 0.0f};
}

// The given anchors in increasing order (conflicting ones dropped), then the chain ends where no given
// anchor already claims that end on either side.
std::vector<std::pair<int, int>> completeAnchors(std::vector<std::pair<int, int>> anchors, int ns, int nt) {
  std::sort(anchors.begin(), anchors.end(), [](const auto& x, const auto& y) {
    return x.second < y.second || (x.second == y.second && x.first < y.first);
  });
  std::vector<std::pair<int, int>> kept;
  for (const auto& anchor : anchors) {
    if (anchor.first < 0 || anchor.first >= ns || anchor.second < 0 || anchor.second >= nt) continue;
    if (!kept.empty() && (anchor.second <= kept.back().second || anchor.first < kept.back().first)) continue;
    kept.push_back(anchor);
  }
  if (kept.empty() || (kept.front().first > 0 && kept.front().second > 0)) kept.insert(kept.begin(), {0, 0});
  if (kept.back().first < ns - 1 && kept.back().second < nt - 1) kept.emplace_back(ns - 1, nt - 1);
  return kept;
}

}  // namespace

namespace {

// Which of upper/lower/end a canonical joint is for arms (0..2) and legs (3..5), -1 for anything else.
int coreSlot(CanonicalJoint joint) {
  switch (joint) {
    case CanonicalJoint::kUpperArmL:
    case CanonicalJoint::kUpperArmR:
      return 0;
    case CanonicalJoint::kLowerArmL:
    case CanonicalJoint::kLowerArmR:
      return 1;
    case CanonicalJoint::kHandL:
    case CanonicalJoint::kHandR:
      return 2;
    case CanonicalJoint::kUpperLegL:
    case CanonicalJoint::kUpperLegR:
      return 3;
    case CanonicalJoint::kLowerLegL:
    case CanonicalJoint::kLowerLegR:
      return 4;
    case CanonicalJoint::kFootL:
    case CanonicalJoint::kFootR:
      return 5;
    default:
      return -1;
  }
}

std::optional<std::array<int, 3>> coreFromNames(const Limb& limb,
                                                const std::vector<std::optional<CanonicalJoint>>& canonical) {
  if (canonical.empty()) return std::nullopt;
  std::array<int, 6> found = {-1, -1, -1, -1, -1, -1};
  for (int i = 0; i < limb.jointCount(); ++i) {
    const std::optional<CanonicalJoint>& joint =
        canonical[static_cast<size_t>(limb.joints[static_cast<size_t>(i)])];
    if (!joint) continue;
    const int slot = coreSlot(*joint);
    if (slot >= 0 && found[static_cast<size_t>(slot)] < 0) found[static_cast<size_t>(slot)] = i;
  }
  for (int base : {0, 3}) {
    const std::array<int, 3> core = {found[static_cast<size_t>(base)], found[static_cast<size_t>(base + 1)],
                                     found[static_cast<size_t>(base + 2)]};
    if (core[0] >= 0 && core[0] < core[1] && core[1] < core[2]) return core;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::array<int, 3>> findTwoBoneCore(
    const Limb& limb, std::span<const Vec3> restPositions,
    const std::vector<std::optional<CanonicalJoint>>& canonical) {
  const int n = limb.jointCount();
  if (n < 3) return std::nullopt;
  if (std::optional<std::array<int, 3>> named = coreFromNames(limb, canonical)) return named;
  const auto at = [&](int joint) { return restPositions[static_cast<size_t>(joint)]; };
  if (kindOf(limb.label) == LimbKind::kArm) {
    // Shoulder after the clavicle (when there is one), hand last, elbow nearest the middle of the arc.
    const int root = n >= 4 ? 1 : 0;
    std::vector<float> arc(static_cast<size_t>(n), 0.0f);
    for (int i = root + 1; i < n; ++i)
      arc[static_cast<size_t>(i)] =
          arc[static_cast<size_t>(i - 1)] +
          (at(limb.joints[static_cast<size_t>(i)]) - at(limb.joints[static_cast<size_t>(i - 1)])).norm();
    int middle = root + 1;
    for (int i = root + 1; i < n - 1; ++i) {
      if (std::abs(arc[static_cast<size_t>(i)] - 0.5f * arc.back()) <
          std::abs(arc[static_cast<size_t>(middle)] - 0.5f * arc.back()))
        middle = i;
    }
    return std::array<int, 3>{root, middle, n - 1};
  }
  std::vector<float> bones(static_cast<size_t>(n), 0.0f);
  for (int i = 0; i + 1 < n; ++i)
    bones[static_cast<size_t>(i)] =
        (at(limb.joints[static_cast<size_t>(i + 1)]) - at(limb.joints[static_cast<size_t>(i)])).norm();
  if (limb.tip >= 0) bones[static_cast<size_t>(n - 1)] = (at(limb.tip) - at(limb.effector())).norm();
  int best = 0;
  float bestLength = -1.0f;
  for (int i = 0; i + 2 < n; ++i) {
    const float length = bones[static_cast<size_t>(i)] + bones[static_cast<size_t>(i + 1)];
    if (length > bestLength + 1e-6f) {
      bestLength = length;
      best = i;
    }
  }
  return std::array<int, 3>{best, best + 1, best + 2};
}

std::vector<JointSample> mapChainJoints(const ChainGeometry& source, const ChainGeometry& target,
                                        JointIndexing indexing, std::vector<std::pair<int, int>> anchors) {
  const int ns = source.limb->jointCount();
  const int nt = target.limb->jointCount();
  std::vector<JointSample> samples(static_cast<size_t>(nt));
  if (ns == 0 || nt == 0) return samples;
  const std::vector<int>& sourceJoints = source.limb->joints;
  const std::vector<std::pair<int, int>> kept = completeAnchors(std::move(anchors), ns, nt);
  for (const auto& [s, t] : kept) {
    const int joint = sourceJoints[static_cast<size_t>(s)];
    samples[static_cast<size_t>(t)] = {joint, joint, 0.0f};
  }
  for (size_t k = 0; k + 1 < kept.size(); ++k) {
    const auto [s0, t0] = kept[k];
    const auto [s1, t1] = kept[k + 1];
    if (t1 - t0 < 2 || s0 == s1) continue;
    const std::vector<float> targetLengths = cumulativeLengths(target, t0, t1);
    for (int i = t0 + 1; i < t1; ++i) {
      const float fraction = segmentFraction(targetLengths, i - t0);
      JointSample& sample = samples[static_cast<size_t>(i)];
      switch (indexing) {
        case JointIndexing::kArcLength:
          sample = sampleAtFraction(source, s0, s1, fraction);
          break;
        case JointIndexing::kByIndex: {
          const float f = static_cast<float>(i - t0) / static_cast<float>(t1 - t0);
          const int joint = sourceJoints[static_cast<size_t>(
              s0 + static_cast<int>(std::lround(f * static_cast<float>(s1 - s0))))];
          sample = {joint, joint, 0.0f};
          break;
        }
        case JointIndexing::kNearest:
          sample = nearestSample(source, target, s0, s1, i);
          break;
      }
    }
  }
  return samples;
}

}  // namespace rigforge
