#include "rigforge/armature/skeleton_matching.hpp"

#include <algorithm>
#include <cmath>

#include "hungarian.hpp"
#include "joint_index.hpp"

namespace rigforge {

namespace {

using armature_detail::at;

// A limb's ends and size in normalized body space.
struct ChainGeometry {
  Vec3 root;       // first joint
  Vec3 effector;   // last joint
  Vec3 direction;  // unit root → effector (tip, or children for one-joint chains), zero when undefined
  Vec3 mean;       // mean joint position
  float length;    // summed segment lengths root → effector (→ tip), in heights
};

ChainGeometry geometryOf(const ArmatureAnalysis& analysis, int limbIndex) {
  const Limb& limb = analysis.limbs.limbs[at(limbIndex)];
  const BodyFrame& frame = analysis.frame;
  const auto body = [&](int joint) { return frame.toBody(analysis.restPositions[at(joint)]); };
  ChainGeometry g;
  g.root = body(limb.root());
  g.effector = body(limb.effector());
  g.mean = Vec3::Zero();
  g.length = 0.0f;
  for (size_t k = 0; k < limb.joints.size(); ++k) {
    g.mean += body(limb.joints[k]);
    if (k > 0) g.length += (body(limb.joints[k]) - body(limb.joints[k - 1])).norm();
  }
  g.mean /= static_cast<float>(limb.jointCount());
  Vec3 end = g.effector;
  if (limb.tip >= 0) {
    end = body(limb.tip);
    g.length += (end - g.effector).norm();
  } else if (limb.jointCount() == 1) {
    Vec3 sum = Vec3::Zero();
    int children = 0;
    for (const Limb& other : analysis.limbs.limbs) {
      if (other.parentLimb == limbIndex) {
        sum += body(other.root());
        ++children;
      }
    }
    if (children > 0) end = sum / static_cast<float>(children);
  }
  const Vec3 span = end - g.root;
  g.direction = span.norm() > 1e-6f ? Vec3(span.normalized()) : Vec3(Vec3::Zero());
  return g;
}

Side lateralSide(const Vec3& mean) {
  if (mean.x() > 0.05f) return Side::kLeft;
  if (mean.x() < -0.05f) return Side::kRight;
  return Side::kCenter;
}

float labelAgreement(LimbLabel a, LimbLabel b) {
  if (a == b) return a == LimbLabel::kOther ? 0.25f : 1.0f;
  if (a == LimbLabel::kOther || b == LimbLabel::kOther) return 0.25f;
  if (kindOf(a) != kindOf(b)) return 0.0f;
  return sideOf(a) == sideOf(b) ? 0.5f : 0.25f;
}

float sideAgreement(Side a, Side b) {
  if (a == b) return 1.0f;
  if (a == Side::kCenter || b == Side::kCenter) return 0.5f;
  return 0.0f;
}

float closeness(const Vec3& a, const Vec3& b, float scale) { return 1.0f / (1.0f + (a - b).norm() / scale); }

// Canonical joints named in a limb, sorted and unique; empty without a matched profile.
std::vector<CanonicalJoint> canonicalSet(const ArmatureAnalysis& analysis, int limbIndex) {
  std::vector<CanonicalJoint> joints;
  if (!analysis.profile.profile) return joints;
  for (int joint : analysis.limbs.limbs[at(limbIndex)].joints) {
    if (at(joint) < analysis.profile.canonical.size() && analysis.profile.canonical[at(joint)]) {
      joints.push_back(*analysis.profile.canonical[at(joint)]);
    }
  }
  std::sort(joints.begin(), joints.end());
  joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
  return joints;
}

// Per-limb data computed once per skeleton, so scoring a pair is a few vector operations.
struct PreparedArmature {
  const ArmatureAnalysis* analysis;
  std::vector<ChainGeometry> geometry;             // per limb
  std::vector<std::vector<CanonicalJoint>> names;  // per limb
};

PreparedArmature prepare(const ArmatureAnalysis& analysis) {
  PreparedArmature prepared{&analysis, {}, {}};
  for (size_t i = 0; i < analysis.limbs.limbs.size(); ++i) {
    prepared.geometry.push_back(geometryOf(analysis, static_cast<int>(i)));
    prepared.names.push_back(canonicalSet(analysis, static_cast<int>(i)));
  }
  return prepared;
}

MatchTerms scorePrepared(const PreparedArmature& source, int sourceLimb, const PreparedArmature& target,
                         int targetLimb, const MatchOptions& options) {
  const ChainGeometry& s = source.geometry[at(sourceLimb)];
  const ChainGeometry& t = target.geometry[at(targetLimb)];
  const Limb& sl = source.analysis->limbs.limbs[at(sourceLimb)];
  const Limb& tl = target.analysis->limbs.limbs[at(targetLimb)];
  const float scale = std::max(options.distanceScale, 1e-6f);
  MatchTerms terms;
  terms.effector = closeness(s.effector, t.effector, scale);
  terms.root = closeness(s.root, t.root, scale);
  terms.direction =
      s.direction.isZero() || t.direction.isZero() ? 0.5f : 0.5f * s.direction.dot(t.direction) + 0.5f;
  const float longer = std::max(s.length, t.length);
  terms.length = longer < 1e-6f ? 1.0f : std::min(s.length, t.length) / longer;
  if (sl.parentLimb < 0 || tl.parentLimb < 0) {
    terms.connectivity = sl.parentLimb < 0 && tl.parentLimb < 0 ? 1.0f : 0.0f;
  } else {
    const ChainGeometry& sp = source.geometry[at(sl.parentLimb)];
    const ChainGeometry& tp = target.geometry[at(tl.parentLimb)];
    terms.connectivity = 0.5f * labelAgreement(source.analysis->limbs.limbs[at(sl.parentLimb)].label,
                                               target.analysis->limbs.limbs[at(tl.parentLimb)].label) +
                         0.5f * closeness(sp.effector, tp.effector, scale);
  }
  const Side sourceSide = sideOf(sl.label) != Side::kCenter ? sideOf(sl.label) : lateralSide(s.mean);
  const Side targetSide = sideOf(tl.label) != Side::kCenter ? sideOf(tl.label) : lateralSide(t.mean);
  terms.symmetry = sideAgreement(sourceSide, targetSide);
  terms.label = labelAgreement(sl.label, tl.label);
  if (source.analysis->profile.profile && target.analysis->profile.profile) {
    const std::vector<CanonicalJoint>& a = source.names[at(sourceLimb)];
    const std::vector<CanonicalJoint>& b = target.names[at(targetLimb)];
    size_t common = 0;
    for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
      if (a[i] == b[j]) {
        ++common;
        ++i;
        ++j;
      } else if (a[i] < b[j]) {
        ++i;
      } else {
        ++j;
      }
    }
    const size_t unionSize = a.size() + b.size() - common;
    terms.name = unionSize == 0 ? 0.0f : static_cast<float>(common) / static_cast<float>(unionSize);
  }
  return terms;
}

ChainEnds endsOf(const ArmatureAnalysis& analysis, int limbIndex) {
  const Limb& limb = analysis.limbs.limbs[at(limbIndex)];
  return {analysis.jointNames[at(limb.root())], analysis.jointNames[at(limb.effector())]};
}

}  // namespace

const ChainPair* ChainMap::find(LimbLabel label) const {
  for (const ChainPair& pair : pairs) {
    if (pair.label == label) return &pair;
  }
  return nullptr;
}

MatchTerms scoreChains(const ArmatureAnalysis& source, int sourceLimb, const ArmatureAnalysis& target,
                       int targetLimb, const MatchOptions& options) {
  return scorePrepared(prepare(source), sourceLimb, prepare(target), targetLimb, options);
}

float totalScore(const MatchTerms& terms, const MatchWeights& weights) {
  float sum = weights.effector * terms.effector + weights.root * terms.root +
              weights.direction * terms.direction + weights.length * terms.length +
              weights.connectivity * terms.connectivity + weights.symmetry * terms.symmetry +
              weights.label * terms.label;
  float total = weights.effector + weights.root + weights.direction + weights.length + weights.connectivity +
                weights.symmetry + weights.label;
  if (terms.name >= 0.0f) {
    sum += weights.name * terms.name;
    total += weights.name;
  }
  if (!(total > 0.0f)) return 0.0f;
  return std::clamp(sum / total, 0.0f, 1.0f);
}

ChainMap matchSkeletons(const ArmatureAnalysis& source, const ArmatureAnalysis& target,
                        const MatchOptions& options) {
  ChainMap map;
  map.source = source.skeletonName;
  map.target = target.skeletonName;
  const int rows = static_cast<int>(source.limbs.limbs.size());
  const int cols = static_cast<int>(target.limbs.limbs.size());
  std::vector<MatchTerms> terms(at(rows) * at(cols));
  std::vector<float> scores(terms.size());
  // Pairs below the threshold cost as much as leaving both chains unmatched, so they are never preferred.
  std::vector<double> cost(terms.size());
  const PreparedArmature preparedSource = prepare(source);
  const PreparedArmature preparedTarget = prepare(target);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const size_t k = at(i) * at(cols) + at(j);
      terms[k] = scorePrepared(preparedSource, i, preparedTarget, j, options);
      scores[k] = totalScore(terms[k], options.weights);
      cost[k] = scores[k] >= options.threshold ? 1.0 - scores[k] : 1.0 - options.threshold;
    }
  }
  const std::vector<int> assignment = solveAssignment(cost, rows, cols);
  std::vector<int> sourceOfTarget(at(cols), -1);
  for (int i = 0; i < rows; ++i) {
    const int j = assignment[at(i)];
    if (j >= 0 && scores[at(i) * at(cols) + at(j)] >= options.threshold) sourceOfTarget[at(j)] = i;
  }
  std::vector<bool> sourceMatched(at(rows), false);
  for (int j = 0; j < cols; ++j) {
    const int i = sourceOfTarget[at(j)];
    if (i < 0) {
      map.unmatchedTarget.push_back(endsOf(target, j));
      continue;
    }
    sourceMatched[at(i)] = true;
    const Limb& sl = source.limbs.limbs[at(i)];
    const Limb& tl = target.limbs.limbs[at(j)];
    ChainPair pair;
    pair.label = tl.label != LimbLabel::kOther ? tl.label : sl.label;
    const ChainEnds sourceEnds = endsOf(source, i);
    const ChainEnds targetEnds = endsOf(target, j);
    pair.sourceRoot = sourceEnds.root;
    pair.sourceEffector = sourceEnds.effector;
    pair.targetRoot = targetEnds.root;
    pair.targetEffector = targetEnds.effector;
    pair.sourceJoints = sl.joints;
    pair.targetJoints = tl.joints;
    pair.sourceLimb = i;
    pair.targetLimb = j;
    const size_t k = at(i) * at(cols) + at(j);
    pair.score = scores[k];
    pair.terms = terms[k];
    map.pairs.push_back(std::move(pair));
  }
  for (int i = 0; i < rows; ++i) {
    if (!sourceMatched[at(i)]) map.unmatchedSource.push_back(endsOf(source, i));
  }
  return map;
}

}  // namespace rigforge
