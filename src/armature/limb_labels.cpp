#include "limb_labels.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "joint_index.hpp"

namespace rigforge {

namespace {

using armature_detail::at;

constexpr float kCentred = 0.05f;  // body heights: |lateral offset| below this is on the midline

// Geometry of one limb in normalized body space.
struct LimbShape {
  Vec3 start;      // first joint
  Vec3 end;        // effector, or tip, or the mean of the children's roots for a one-joint limb
  Vec3 mean;       // mean of the chain points
  Vec3 direction;  // unit start → end, zero when they coincide
};

std::vector<LimbShape> limbShapes(const std::vector<Vec3>& positions, const BodyFrame& frame,
                                  const LimbSet& set) {
  std::vector<LimbShape> shapes(set.limbs.size());
  std::vector<std::vector<int>> childRoots(set.limbs.size());
  for (const Limb& limb : set.limbs) {
    if (limb.parentLimb >= 0) childRoots[at(limb.parentLimb)].push_back(limb.root());
  }
  for (size_t i = 0; i < set.limbs.size(); ++i) {
    const Limb& limb = set.limbs[i];
    LimbShape& shape = shapes[i];
    shape.start = frame.toBody(positions[at(limb.root())]);
    shape.mean = Vec3::Zero();
    for (int joint : limb.joints) shape.mean += frame.toBody(positions[at(joint)]);
    shape.mean /= static_cast<float>(limb.jointCount());
    shape.end = frame.toBody(positions[at(limb.tip >= 0 ? limb.tip : limb.effector())]);
    if (limb.jointCount() == 1 && limb.tip < 0 && !childRoots[i].empty()) {
      Vec3 sum = Vec3::Zero();
      for (int joint : childRoots[i]) sum += frame.toBody(positions[at(joint)]);
      shape.end = sum / static_cast<float>(childRoots[i].size());
    }
    const Vec3 span = shape.end - shape.start;
    shape.direction = span.norm() > 1e-6f ? Vec3(span.normalized()) : Vec3(Vec3::Zero());
  }
  return shapes;
}

Side sideFromLateral(float x) {
  if (x > kCentred) return Side::kLeft;
  if (x < -kCentred) return Side::kRight;
  return Side::kCenter;
}

// The label the names give a limb: the most frequent limbLabelOf over its named joints, nullopt if none.
std::optional<LimbLabel> namedLabel(const Limb& limb,
                                    const std::vector<std::optional<CanonicalJoint>>& canonical) {
  std::array<int, static_cast<size_t>(LimbLabel::kOther) + 1> votes{};
  bool any = false;
  for (int joint : limb.joints) {
    if (at(joint) >= canonical.size() || !canonical[at(joint)]) continue;
    const CanonicalJoint c = *canonical[at(joint)];
    // The root says nothing; a palm (CMU's FingerBase) may start the fingers or end the arm.
    if (c == CanonicalJoint::kRoot || c == CanonicalJoint::kPalmL || c == CanonicalJoint::kPalmR) continue;
    ++votes[static_cast<size_t>(limbLabelOf(c))];
    any = true;
  }
  if (!any) return std::nullopt;
  return static_cast<LimbLabel>(std::max_element(votes.begin(), votes.end()) - votes.begin());
}

int fingerIndex(LimbLabel label) {
  const int value = static_cast<int>(label);
  return sideOf(label) == Side::kLeft ? value - static_cast<int>(LimbLabel::kThumbL)
                                      : value - static_cast<int>(LimbLabel::kThumbR);
}

class Labeller {
 public:
  Labeller(const std::vector<Vec3>& positions, const BodyFrame& frame, LimbSet& set)
      : frame_(frame), set_(set), shapes_(limbShapes(positions, frame, set)) {
    children_.resize(set.limbs.size());
    for (size_t i = 0; i < set.limbs.size(); ++i) {
      if (set.limbs[i].parentLimb >= 0) children_[at(set.limbs[i].parentLimb)].push_back(static_cast<int>(i));
    }
    kinds_.assign(set.limbs.size(), LimbKind::kOther);
    sides_.assign(set.limbs.size(), Side::kCenter);
    fingers_.assign(set.limbs.size(), 0);
    done_.assign(set.limbs.size(), false);
  }

  void run() {
    markPair(frame_.legs, LimbKind::kLeg);
    markPair(frame_.arms, LimbKind::kArm);
    markTrunk();
    markLoneLimbs();
    for (size_t i = 0; i < set_.limbs.size(); ++i) {
      if (kinds_[i] == LimbKind::kArm) markFingers(static_cast<int>(i));
    }
    markTails();
    for (size_t i = 0; i < set_.limbs.size(); ++i) {
      set_.limbs[i].label = makeLabel(kinds_[i], sides_[i], fingers_[i]);
    }
  }

 private:
  void mark(int limb, LimbKind kind, Side side, int finger = 0) {
    kinds_[at(limb)] = kind;
    sides_[at(limb)] = side;
    fingers_[at(limb)] = finger;
    done_[at(limb)] = true;
  }

  void markPair(const int* pair, LimbKind kind) {
    if (pair[0] < 0) return;
    mark(pair[0], kind, Side::kLeft);
    mark(pair[1], kind, Side::kRight);
  }

  bool isRoot(int limb) const { return set_.limbs[at(limb)].parentLimb < 0; }

  // The main root: the root limb with the largest subtree (other roots are props or mesh nodes).
  int mainRoot() const {
    int best = -1;
    for (size_t i = 0; i < set_.limbs.size(); ++i) {
      if (!isRoot(static_cast<int>(i))) continue;
      if (best < 0 || subtreeSize(static_cast<int>(i)) > subtreeSize(best)) best = static_cast<int>(i);
    }
    return best;
  }

  bool centredUpward(int limb) const {
    const LimbShape& s = shapes_[at(limb)];
    return std::abs(s.start.x()) < 2.0f * kCentred && std::abs(s.end.x()) < 2.0f * kCentred &&
           s.direction.y() > 0.3f;
  }

  int subtreeSize(int limb) const {
    int size = 1;
    for (int child : children_[at(limb)]) size += subtreeSize(child);
    return size;
  }

  // Spine: from the pelvis, the centred upward child with the largest subtree, repeatedly; the last limb of
  // that path is the neck/head when something below it carries the arms.
  void markTrunk() {
    const int root = mainRoot();
    if (root < 0) return;
    std::vector<int> path = {root};
    for (int current = root;;) {
      int next = -1;
      for (int child : children_[at(current)]) {
        if (done_[at(child)] || !centredUpward(child)) continue;
        if (next < 0 || subtreeSize(child) > subtreeSize(next)) next = child;
      }
      if (next < 0) break;
      path.push_back(next);
      current = next;
    }
    for (int limb : path) mark(limb, LimbKind::kSpine, Side::kCenter);
    const int last = path.back();
    const bool carriesArms = frame_.arms[0] >= 0 && set_.limbs[at(frame_.arms[0])].parentLimb == last;
    if (path.size() >= 2 && !carriesArms) mark(last, LimbKind::kNeck, Side::kCenter);
    // Centred connectors that carry the legs (a pelvis joint between the root and the hips) are spine too.
    for (const int* pair : {frame_.legs, frame_.arms}) {
      if (pair[0] < 0) continue;
      const int parent = set_.limbs[at(pair[0])].parentLimb;
      if (parent >= 0 && !done_[at(parent)]) mark(parent, LimbKind::kSpine, Side::kCenter);
    }
  }

  // A side limb hanging from the spine without a mirror partner: an arm above the pelvis, a leg below.
  void markLoneLimbs() {
    for (size_t i = 0; i < set_.limbs.size(); ++i) {
      const Limb& limb = set_.limbs[i];
      if (done_[i] || limb.parentLimb < 0 || kinds_[at(limb.parentLimb)] != LimbKind::kSpine) continue;
      const LimbShape& s = shapes_[i];
      const Side side = sideFromLateral(s.mean.x());
      if (side == Side::kCenter) continue;
      const float length = (s.end - s.start).norm();
      if (length < 0.15f) continue;
      if (s.start.y() > 0.15f && s.end.y() > 0.0f) {
        mark(static_cast<int>(i), LimbKind::kArm, side);
      } else if (s.end.y() < -0.25f) {
        mark(static_cast<int>(i), LimbKind::kLeg, side);
      }
    }
  }

  // Children of an arm are fingers, thumb the most forward; their descendants follow them.
  void markFingers(int arm) {
    std::vector<int> hand;
    for (int child : children_[at(arm)]) {
      if (!done_[at(child)]) hand.push_back(child);
    }
    std::sort(hand.begin(), hand.end(),
              [&](int a, int b) { return shapes_[at(a)].mean.z() > shapes_[at(b)].mean.z(); });
    for (size_t k = 0; k < hand.size(); ++k) {
      markSubtree(hand[k], LimbKind::kFinger, sides_[at(arm)], std::min<int>(static_cast<int>(k), 4));
    }
  }

  void markSubtree(int limb, LimbKind kind, Side side, int finger) {
    mark(limb, kind, side, finger);
    for (int child : children_[at(limb)]) {
      if (!done_[at(child)]) markSubtree(child, kind, side, finger);
    }
  }

  // A centred limb leaving the pelvis (a spine limb below the chest) backwards or downwards.
  void markTails() {
    for (size_t i = 0; i < set_.limbs.size(); ++i) {
      const Limb& limb = set_.limbs[i];
      if (done_[i] || limb.parentLimb < 0 || kinds_[at(limb.parentLimb)] != LimbKind::kSpine) continue;
      const LimbShape& s = shapes_[i];
      if (std::abs(s.mean.x()) > 2.0f * kCentred || s.start.y() > 0.2f) continue;
      if (s.direction.z() < -0.3f || s.direction.y() < -0.3f)
        markSubtree(static_cast<int>(i), LimbKind::kTail, Side::kCenter, 0);
    }
  }

  const BodyFrame& frame_;
  LimbSet& set_;
  std::vector<LimbShape> shapes_;
  std::vector<std::vector<int>> children_;
  std::vector<LimbKind> kinds_;
  std::vector<Side> sides_;
  std::vector<int> fingers_;
  std::vector<bool> done_;
};

}  // namespace

void labelLimbs(const Skeleton& skeleton, const std::vector<Vec3>& positions, const BodyFrame& frame,
                LimbSet& set, const std::vector<std::optional<CanonicalJoint>>& canonical) {
  if (positions.size() != at(skeleton.jointCount())) return;
  Labeller(positions, frame, set).run();
  if (canonical.empty()) return;
  const std::vector<LimbShape> shapes = limbShapes(positions, frame, set);
  for (size_t i = 0; i < set.limbs.size(); ++i) {
    Limb& limb = set.limbs[i];
    const std::optional<LimbLabel> named = namedLabel(limb, canonical);
    if (!named) continue;
    const LimbKind kind = kindOf(*named);
    Side side = sideOf(*named);
    if (side != Side::kCenter) {
      // Geometry wins on the side: the side the limb hangs on, or for fingers the side of their hand.
      const Side geometric = kindOf(limb.label) == kind && sideOf(limb.label) != Side::kCenter
                                 ? sideOf(limb.label)
                                 : sideFromLateral(shapes[i].mean.x());
      if (geometric != Side::kCenter) side = geometric;
    }
    limb.label = makeLabel(kind, side, kind == LimbKind::kFinger ? fingerIndex(*named) : 0);
  }
}

}  // namespace rigforge
