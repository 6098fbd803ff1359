#include "rigforge/rig/synthetic_humanoid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "marching_cubes.hpp"
#include "rigforge/rig/weights_skin.hpp"
#include "synthetic_body_part.hpp"
#include "synthetic_hand.hpp"

namespace rigforge {

namespace {

// The foot's lengths (heel, ball, tip) relative to a human foot's.
float footScale(const SyntheticHumanoidParams& p) { return p.footLength / 0.165f; }

constexpr float kDegrees = 3.14159265358979323846f / 180.0f;

// Width of the reference skin's blends between parts and across joints, as a fraction of the height (5 cm at
// 1.75 m, as an artist blends an elbow or a hip).
constexpr float kReferenceSkinBlend = 0.03f;

// The coarsest voxel size that meshes fingers apart (metres).
constexpr float kSeparateFingersVoxel = 0.005f;

using J = HumanoidJoint;

int idx(J joint) { return static_cast<int>(joint); }

// Polynomial smooth minimum: equals min(a, b) when they differ by more than k, blends within k.
float smoothMin(float a, float b, float k) {
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}

Vec3 limbDirection(float side, float angleFromDown) {
  return Vec3(side * std::sin(angleFromDown), -std::cos(angleFromDown), 0.0f);
}

// Rotation whose +Y is `along` and whose +Z is as close as possible to `reference`.
Quat frameRotation(const Vec3& along, const Vec3& reference) {
  const Vec3 y = along.normalized();
  Vec3 z = reference - reference.dot(y) * y;
  if (z.norm() < 1e-4f) z = Vec3::UnitY() - Vec3::UnitY().dot(y) * y;
  z.normalize();
  Mat3 m;
  m.col(0) = y.cross(z);
  m.col(1) = y;
  m.col(2) = z;
  return Quat(m).normalized();
}

Status checkParams(const SyntheticHumanoidParams& p) {
  const auto bad = [](const std::string& field, float value, const std::string& expected) {
    return makeError(ErrorCode::kUsage, "expected " + expected + ", found " + std::to_string(value), {},
                     "SyntheticHumanoidParams." + field);
  };
  const std::array<std::pair<const char*, float>, 12> all{{{"height", p.height},
                                                           {"legRatio", p.legRatio},
                                                           {"armRatio", p.armRatio},
                                                           {"headSize", p.headSize},
                                                           {"shoulderWidth", p.shoulderWidth},
                                                           {"girth", p.girth},
                                                           {"armAngle", p.armAngle},
                                                           {"elbowBend", p.elbowBend},
                                                           {"legSpread", p.legSpread},
                                                           {"kneeBend", p.kneeBend},
                                                           {"footLength", p.footLength},
                                                           {"voxelSize", p.voxelSize}}};
  for (const auto& [field, value] : all) {
    if (!std::isfinite(value)) return bad(field, value, "a finite value");
  }
  if (p.height < 1.4f || p.height > 2.1f) return bad("height", p.height, "a height of 1.4–2.1 m");
  if (p.legRatio < 0.4f || p.legRatio > 0.6f) return bad("legRatio", p.legRatio, "a leg ratio of 0.4–0.6");
  if (p.armRatio < 0.25f || p.armRatio > 0.4f) return bad("armRatio", p.armRatio, "an arm ratio of 0.25–0.4");
  if (p.headSize < 0.1f || p.headSize > 0.16f) return bad("headSize", p.headSize, "a head size of 0.1–0.16");
  if (p.shoulderWidth < 0.18f || p.shoulderWidth > 0.28f) {
    return bad("shoulderWidth", p.shoulderWidth, "a shoulder width of 0.18–0.28");
  }
  if (p.girth < 0.7f || p.girth > 1.5f) return bad("girth", p.girth, "a girth of 0.7–1.5");
  if (p.armAngle < 0.0f || p.armAngle > 135.0f) return bad("armAngle", p.armAngle, "an arm angle of 0–135°");
  if (p.elbowBend < 0.0f || p.elbowBend > 120.0f)
    return bad("elbowBend", p.elbowBend, "an elbow bend of 0–120°");
  if (p.legSpread < 0.0f || p.legSpread > 30.0f)
    return bad("legSpread", p.legSpread, "a leg spread of 0–30°");
  if (p.kneeBend < 0.0f || p.kneeBend > 60.0f) return bad("kneeBend", p.kneeBend, "a knee bend of 0–60°");
  if (p.footLength < 0.06f || p.footLength > 0.2f)
    return bad("footLength", p.footLength, "a foot length of 0.06–0.2");
  if (p.voxelSize <= 0.0f) return bad("voxelSize", p.voxelSize, "a positive voxel size");
  const bool separateFingers =
      p.fingers == SyntheticFingers::kSpread || p.fingers == SyntheticFingers::kTogether;
  if (separateFingers && p.voxelSize > kSeparateFingersVoxel) {
    return bad("voxelSize", p.voxelSize, "a voxel size of at most 0.005 m for separate fingers");
  }
  return {};
}

// Joint positions in metres, before the body is dropped onto the floor.
std::vector<Vec3> placeJoints(const SyntheticHumanoidParams& p, Vec3& leftHandEnd, Vec3& rightHandEnd) {
  const float H = p.height;
  std::vector<Vec3> j(kHumanoidJointCount, Vec3::Zero());
  const float ankleY = 0.045f * H;
  const float hipY = p.legRatio * H;
  const float neckY = H * (1.0f - p.headSize) - 0.02f * H;
  j[idx(J::kHips)] = Vec3(0, hipY + 0.02f * H, 0);
  j[idx(J::kNeck)] = Vec3(0, neckY, 0);
  const Vec3 hipsToNeck = j[idx(J::kNeck)] - j[idx(J::kHips)];
  j[idx(J::kSpine)] = j[idx(J::kHips)] + 0.2f * hipsToNeck;
  j[idx(J::kSpine1)] = j[idx(J::kHips)] + 0.45f * hipsToNeck;
  j[idx(J::kSpine2)] = j[idx(J::kHips)] + 0.7f * hipsToNeck;
  j[idx(J::kHead)] = Vec3(0, neckY + 0.045f * H * p.headSize / 0.13f, 0);
  j[idx(J::kHeadTop)] = Vec3(0, H, 0);
  const float upperArm = 0.56f * p.armRatio * H;
  const float forearm = 0.44f * p.armRatio * H;
  const float legLength = 0.5f * (hipY - ankleY);
  for (int s = 0; s < 2; ++s) {
    const float side = s == 0 ? 1.0f : -1.0f;
    const int o = s == 0 ? 0 : idx(J::kRightShoulder) - idx(J::kLeftShoulder);
    const int l = s == 0 ? 0 : idx(J::kRightUpLeg) - idx(J::kLeftUpLeg);
    j[idx(J::kLeftShoulder) + o] = Vec3(side * 0.02f * H, neckY - 0.025f * H, 0);
    j[idx(J::kLeftArm) + o] = Vec3(side * 0.5f * p.shoulderWidth * H, neckY - 0.035f * H, 0);
    const Vec3 armDir = limbDirection(side, p.armAngle * kDegrees);
    const Vec3 foreDir =
        std::cos(p.elbowBend * kDegrees) * armDir + std::sin(p.elbowBend * kDegrees) * Vec3::UnitZ();
    j[idx(J::kLeftForeArm) + o] = j[idx(J::kLeftArm) + o] + upperArm * armDir;
    j[idx(J::kLeftHand) + o] = j[idx(J::kLeftForeArm) + o] + forearm * foreDir;
    (s == 0 ? leftHandEnd : rightHandEnd) = j[idx(J::kLeftHand) + o] + 0.095f * H * foreDir;
    const Vec3 thighDir = limbDirection(side, p.legSpread * kDegrees);
    const Vec3 shinDir =
        std::cos(p.kneeBend * kDegrees) * thighDir - std::sin(p.kneeBend * kDegrees) * Vec3::UnitZ();
    j[idx(J::kLeftUpLeg) + l] = Vec3(side * 0.05f * H, hipY, 0);
    j[idx(J::kLeftLeg) + l] = j[idx(J::kLeftUpLeg) + l] + legLength * thighDir;
    j[idx(J::kLeftFoot) + l] = j[idx(J::kLeftLeg) + l] + legLength * shinDir;
    j[idx(J::kLeftToeBase) + l] = j[idx(J::kLeftFoot) + l] + Vec3(0, -0.03f * H, 0.1f * footScale(p) * H);
  }
  return j;
}

// The implicit body's parts; with fingers, the hands' parts come from syntheticHand and their finger joints
// go to `fingerJoints` (fingerJointIndex order).
std::vector<BodyPart> bodyParts(const SyntheticHumanoidParams& p, const std::vector<Vec3>& j,
                                const Vec3& leftHandEnd, const Vec3& rightHandEnd,
                                std::vector<Vec3>& fingerJoints) {
  const float H = p.height;
  const float g = p.girth * H;
  std::vector<BodyPart> parts;
  const auto capsule = [&parts](J joint, Vec3 a, Vec3 b, float ra, float rb, Vec3 axis = Vec3::UnitZ(),
                                float flat = 1.0f) {
    BodyPart part;
    part.joint = idx(joint);
    part.a = a;
    part.b = b;
    part.ra = ra;
    part.rb = rb;
    part.flatAxis = axis.normalized();
    part.flatten = flat;
    parts.push_back(part);
  };
  const auto ellipsoid = [&parts](J joint, Vec3 centre, Vec3 radii) {
    BodyPart part;
    part.joint = idx(joint);
    part.ellipsoid = true;
    part.a = centre;
    part.radii = radii;
    parts.push_back(part);
  };
  const auto spanning = [&parts, &j](J next) {
    parts.back().nextJoint = idx(next);
    parts.back().split = j[idx(next)];
  };
  const Vec3 pelvisLow = j[idx(J::kHips)] - Vec3(0, 0.03f * H, 0);
  capsule(J::kHips, pelvisLow, j[idx(J::kSpine1)], 0.095f * g, 0.083f * g, Vec3::UnitZ(), 0.68f);
  spanning(J::kSpine);
  capsule(J::kSpine1, j[idx(J::kSpine1)], j[idx(J::kSpine2)] + Vec3(0, 0.035f * H, 0), 0.085f * g, 0.1f * g,
          Vec3::UnitZ(), 0.62f);
  spanning(J::kSpine2);
  capsule(J::kNeck, j[idx(J::kNeck)] - Vec3(0, 0.02f * H, 0), j[idx(J::kHead)], 0.034f * g, 0.03f * g);
  const float headScale = p.headSize / 0.13f * H;
  const Vec3 headCentre(0, H - 0.065f * headScale, 0.01f * headScale);
  ellipsoid(J::kHead, headCentre, Vec3(0.05f, 0.066f, 0.058f) * headScale);
  ellipsoid(J::kHead, headCentre + Vec3(0, -0.012f * headScale, 0.056f * headScale),
            Vec3::Constant(0.012f * headScale));
  for (int s = 0; s < 2; ++s) {
    const float side = s == 0 ? 1.0f : -1.0f;
    const int o = s == 0 ? 0 : idx(J::kRightShoulder) - idx(J::kLeftShoulder);
    const int l = s == 0 ? 0 : idx(J::kRightUpLeg) - idx(J::kLeftUpLeg);
    const Vec3 arm = j[idx(J::kLeftArm) + o], elbow = j[idx(J::kLeftForeArm) + o];
    const Vec3 wrist = j[idx(J::kLeftHand) + o], handEnd = s == 0 ? leftHandEnd : rightHandEnd;
    const auto sided = [o, l](J left) {
      const bool leg = idx(left) >= idx(J::kLeftUpLeg);
      return J(idx(left) + (leg ? l : o));
    };
    capsule(sided(J::kLeftShoulder), j[idx(J::kLeftShoulder) + o], arm, 0.036f * g, 0.036f * g);
    capsule(sided(J::kLeftArm), arm, elbow, 0.033f * g, 0.024f * g);
    capsule(sided(J::kLeftForeArm), elbow, wrist, 0.024f * g, 0.017f * g);
    if (p.fingers == SyntheticFingers::kNone) {
      const Vec3 palmNormal = (handEnd - wrist).cross(Vec3::UnitZ());
      capsule(sided(J::kLeftHand), wrist, handEnd, 0.02f * g, 0.015f * g,
              palmNormal.norm() > 1e-6f ? palmNormal : Vec3::UnitX(), 0.45f);
    } else {
      const SyntheticHand hand =
          syntheticHand(p, wrist, (handEnd - wrist).normalized(), idx(sided(J::kLeftHand)),
                        kHumanoidJointCount + fingerJointIndex(s == 0, 0, 0));
      parts.insert(parts.end(), hand.parts.begin(), hand.parts.end());
      fingerJoints.insert(fingerJoints.end(), hand.joints.begin(), hand.joints.end());
    }
    const Vec3 hip = j[idx(J::kLeftUpLeg) + l], knee = j[idx(J::kLeftLeg) + l];
    const Vec3 ankle = j[idx(J::kLeftFoot) + l], toe = j[idx(J::kLeftToeBase) + l];
    capsule(sided(J::kLeftUpLeg), hip + Vec3(0, 0.02f * H, 0), knee, 0.05f * g, 0.032f * g);
    capsule(sided(J::kLeftLeg), knee, ankle, 0.034f * g, 0.021f * g);
    capsule(sided(J::kLeftFoot), ankle + Vec3(0, -0.02f * H, -0.03f * footScale(p) * H),
            toe + Vec3(0, -0.003f * H, 0.035f * footScale(p) * H), 0.024f * g, 0.018f * g, Vec3::UnitY(),
            0.6f);
    spanning(sided(J::kLeftToeBase));
    ellipsoid(J::kHips, Vec3(side * 0.042f * H, j[idx(J::kLeftUpLeg)].y(), -0.035f * g),
              Vec3(0.05f, 0.055f, 0.045f) * g);
  }
  return parts;
}

// Whether two skeleton joints (`parents` gives each one's parent, kNoParent for the root) are the same,
// parent and child, or children of one parent other than fingers: the parts an artist blends where they meet
// (a forearm resting against the hip is not blended with it, nor one finger with the next).
bool adjacentJoints(int a, int b, const std::vector<int>& parents) {
  const int parentA = parents[static_cast<size_t>(a)];
  const int parentB = parents[static_cast<size_t>(b)];
  const bool siblings =
      parentA == parentB && parentA != kNoParent && a < kHumanoidJointCount && b < kHumanoidJointCount;
  return a == b || parentA == b || parentB == a || siblings;
}

// Whether the joints of two parts (each part's joint and the one it passes to) include adjacent ones.
bool adjacentParts(const BodyPart& a, const BodyPart& b, const std::vector<int>& parents) {
  for (int x : {a.joint, a.nextJoint}) {
    for (int y : {b.joint, b.nextJoint}) {
      if (x >= 0 && y >= 0 && adjacentJoints(x, y, parents)) return true;
    }
  }
  return false;
}

// The reference skin the generator designs, as an artist weights a body by its parts: each vertex belongs to
// the part whose surface it lies on, shared with a part of an adjacent joint whose distance is within `blend`
// of the nearest's (falling off quadratically; the shorter of the two parts' own blends where they have one,
// as on the fingers), and a part spanning two bones passes from one to the other over `blend` around the
// joint between them. The four largest joint weights are kept, normalized, as skeleton joint indices
// (`parents` gives each joint's parent).
VertexInfluences designedSkin(const std::vector<Vec3>& positions, const std::vector<BodyPart>& parts,
                              float blend, const std::vector<int>& parents) {
  constexpr int kInfluences = 4;
  VertexInfluences skin;
  skin.perVertex = kInfluences;
  skin.joints.assign(positions.size() * kInfluences, 0);
  skin.weights.assign(positions.size() * kInfluences, 0.0f);
  std::vector<float> distance(parts.size());
  const size_t jointCount = parents.size();
  std::vector<float> joint(jointCount);
  std::vector<int> order(jointCount);
  const auto blendOf = [blend](const BodyPart& part) {
    return part.skinBlend > 0.0f ? part.skinBlend : blend;
  };
  for (size_t v = 0; v < positions.size(); ++v) {
    const Vec3& x = positions[v];
    size_t nearest = 0;
    for (size_t p = 0; p < parts.size(); ++p) {
      distance[p] = parts[p].skinDistance(x);
      if (distance[p] < distance[nearest]) nearest = p;
    }
    std::fill(joint.begin(), joint.end(), 0.0f);
    for (size_t p = 0; p < parts.size(); ++p) {
      if (!adjacentParts(parts[p], parts[nearest], parents)) continue;
      const float width = std::min(blendOf(parts[p]), blendOf(parts[nearest]));
      const float share = 1.0f - std::clamp((distance[p] - distance[nearest]) / width, 0.0f, 1.0f);
      if (share <= 0.0f) continue;
      const BodyPart& part = parts[p];
      float beyond = 0.0f;
      if (part.nextJoint >= 0) {
        const Vec3 axis = (part.b - part.a).normalized();
        beyond = std::clamp(0.5f + axis.dot(x - part.split) / blendOf(part), 0.0f, 1.0f);
        joint[static_cast<size_t>(part.nextJoint)] += share * share * beyond;
      }
      joint[static_cast<size_t>(part.joint)] += share * share * (1.0f - beyond);
    }
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + kInfluences, order.end(), [&joint](int a, int b) {
      return joint[a] > joint[b] || (joint[a] == joint[b] && a < b);
    });
    float total = 0.0f;
    for (int k = 0; k < kInfluences; ++k) total += joint[static_cast<size_t>(order[k])];
    for (int k = 0; k < kInfluences; ++k) {
      skin.joints[v * kInfluences + k] = static_cast<std::uint16_t>(order[k]);
      skin.weights[v * kInfluences + k] = joint[static_cast<size_t>(order[k])] / total;
    }
  }
  return skin;
}

// The generated skeleton's joints: names, parents (kNoParent for the root) and the child each joint's +Y
// points at (-1: it keeps its parent's orientation).
struct SkeletonPlan {
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<int> mainChild;
};

SkeletonPlan skeletonPlan(bool fingers) {
  SkeletonPlan plan;
  const std::array<J, kHumanoidJointCount> mainChild{
      J::kSpine,        J::kSpine1,    J::kSpine2,      J::kNeck,         J::kHead,     J::kHeadTop,
      J::kCount,        J::kLeftArm,   J::kLeftForeArm, J::kLeftHand,     J::kCount,    J::kRightArm,
      J::kRightForeArm, J::kRightHand, J::kCount,       J::kLeftLeg,      J::kLeftFoot, J::kLeftToeBase,
      J::kCount,        J::kRightLeg,  J::kRightFoot,   J::kRightToeBase, J::kCount};
  for (int i = 0; i < kHumanoidJointCount; ++i) {
    const J parent = humanoidJointParent(J(i));
    plan.names.emplace_back(humanoidJointName(J(i)));
    plan.parents.push_back(parent == J::kCount ? kNoParent : idx(parent));
    plan.mainChild.push_back(
        mainChild[static_cast<size_t>(i)] == J::kCount ? -1 : idx(mainChild[static_cast<size_t>(i)]));
  }
  if (!fingers) return plan;
  plan.mainChild[static_cast<size_t>(idx(J::kLeftHand))] = handMainFingerJoint(true);
  plan.mainChild[static_cast<size_t>(idx(J::kRightHand))] = handMainFingerJoint(false);
  for (int f = 0; f < 2 * kHandFingerJointCount; ++f) {
    const bool left = f < kHandFingerJointCount;
    const int inHand = f % kHandFingerJointCount;
    const int joint = inHand % kJointsPerFinger;
    plan.names.push_back(humanoidFingerJointName(left, inHand / kJointsPerFinger, joint));
    plan.parents.push_back(fingerJointParent(f));
    plan.mainChild.push_back(joint + 1 < kJointsPerFinger ? kHumanoidJointCount + f + 1 : -1);
  }
  return plan;
}

// The skeleton of a plan at model-space `positions` (metres): world orientations with +Y towards the main
// child, then local TRS.
Skeleton buildSkeleton(const SkeletonPlan& plan, const std::vector<Vec3>& positions) {
  const size_t count = plan.names.size();
  std::vector<Quat> world(count, Quat::Identity());
  for (size_t i = 0; i < count; ++i) {
    const int child = plan.mainChild[i];
    if (child < 0) {
      world[i] = world[static_cast<size_t>(plan.parents[i])];
      continue;
    }
    const Vec3 along = positions[static_cast<size_t>(child)] - positions[i];
    const Vec3 reference = std::abs(along.normalized().z()) > 0.7f ? Vec3::UnitY() : Vec3::UnitZ();
    world[i] = frameRotation(along, reference);
  }
  Skeleton skeleton;
  skeleton.name = "SyntheticHumanoid";
  for (size_t i = 0; i < count; ++i) {
    const int parent = plan.parents[i];
    Transform local;
    if (parent == kNoParent) {
      local.translation = positions[i];
      local.rotation = world[i];
    } else {
      const Quat inverse = world[static_cast<size_t>(parent)].conjugate();
      local.translation = inverse * (positions[i] - positions[static_cast<size_t>(parent)]);
      local.rotation = (inverse * world[i]).normalized();
    }
    skeleton.addJoint(plan.names[i], parent, local);
  }
  return skeleton;
}

// Meshes the implicit surface of `parts` (smooth-min blended; fingers over their own short blend) by
// marching cubes on one grid around them. Errors: a voxel size needing more than 400 million samples.
Result<IsoSurface> meshParts(const SyntheticHumanoidParams& params, const std::vector<BodyPart>& parts) {
  const float blend = 0.015f * params.height;
  const float fingerBlend = fingerSurfaceBlend(params);
  const float margin = blend + 2.0f * params.voxelSize;
  Vec3 lo = Vec3::Constant(1e9f), hi = Vec3::Constant(-1e9f);
  for (const BodyPart& part : parts) {
    const auto [a, b] = part.bounds();
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
  }
  lo -= Vec3::Constant(margin);
  hi += Vec3::Constant(margin);
  ScalarGrid grid;
  grid.voxelSize = params.voxelSize;
  grid.origin = lo;
  const Vec3 extent = (hi - lo) / params.voxelSize;
  const double samples = (double(extent.x()) + 2) * (double(extent.y()) + 2) * (double(extent.z()) + 2);
  if (samples > 4e8) {
    return makeError(ErrorCode::kUsage,
                     "expected a voxel size needing at most 400 million samples, found " +
                         std::to_string(samples) + " samples at " + std::to_string(params.voxelSize) + " m",
                     {}, "SyntheticHumanoidParams.voxelSize");
  }
  grid.nx = static_cast<int>(std::ceil(extent.x())) + 2;
  grid.ny = static_cast<int>(std::ceil(extent.y())) + 2;
  grid.nz = static_cast<int>(std::ceil(extent.z())) + 2;
  grid.values.assign(size_t(grid.nx) * grid.ny * grid.nz, 1e3f);
  for (const BodyPart& part : parts) {
    auto [a, b] = part.bounds();
    a -= Vec3::Constant(margin);
    b += Vec3::Constant(margin);
    const auto cell = [&grid](float x, float o, int n) {
      return std::clamp(static_cast<int>(std::floor((x - o) / grid.voxelSize)), 0, n - 1);
    };
    // Border samples stay outside so the surface closes.
    const int i0 = std::max(cell(a.x(), lo.x(), grid.nx), 1),
              i1 = std::min(cell(b.x(), lo.x(), grid.nx) + 1, grid.nx - 2);
    const int j0 = std::max(cell(a.y(), lo.y(), grid.ny), 1),
              j1 = std::min(cell(b.y(), lo.y(), grid.ny) + 1, grid.ny - 2);
    const int k0 = std::max(cell(a.z(), lo.z(), grid.nz), 1),
              k1 = std::min(cell(b.z(), lo.z(), grid.nz) + 1, grid.nz - 2);
    for (int k = k0; k <= k1; ++k) {
      for (int jj = j0; jj <= j1; ++jj) {
        for (int i = i0; i <= i1; ++i) {
          float& v = grid.at(i, jj, k);
          v = smoothMin(v, part.distance(grid.position(i, jj, k)), part.finger ? fingerBlend : blend);
        }
      }
    }
  }
  return marchingCubes(grid);
}

// The piece of a body built of separate pieces a part belongs to: its own joint's, a finger's hand's.
int pieceOf(const BodyPart& part, const std::vector<int>& parents) {
  int joint = part.joint;
  while (joint >= kHumanoidJointCount) joint = parents[static_cast<size_t>(joint)];
  return joint;
}

// Meshes each piece (the parts moved by one joint: head, chest, pelvis, every limb segment, each hand with
// its fingers) as its own closed surface, overlapping its neighbours, and joins them into one mesh.
Result<IsoSurface> meshPiecesApart(const SyntheticHumanoidParams& params,
                                   const std::vector<BodyPart>& parts) {
  const SkeletonPlan plan = skeletonPlan(true);
  std::vector<std::vector<BodyPart>> pieces(kHumanoidJointCount);
  for (const BodyPart& part : parts) pieces[static_cast<size_t>(pieceOf(part, plan.parents))].push_back(part);
  IsoSurface joined;
  for (const std::vector<BodyPart>& piece : pieces) {
    if (piece.empty()) continue;
    Result<IsoSurface> surface = meshParts(params, piece);
    if (!surface) return surface.error();
    const auto offset = static_cast<std::uint32_t>(joined.positions.size());
    joined.positions.insert(joined.positions.end(), surface->positions.begin(), surface->positions.end());
    for (const std::uint32_t index : surface->indices) joined.indices.push_back(offset + index);
  }
  return joined;
}

}  // namespace

const char* toString(SyntheticFingers fingers) {
  switch (fingers) {
    case SyntheticFingers::kSpread:
      return "spread";
    case SyntheticFingers::kTogether:
      return "together";
    case SyntheticFingers::kFused:
      return "fused";
    case SyntheticFingers::kNone:
      break;
  }
  return "none";
}

std::optional<SyntheticFingers> parseSyntheticFingers(std::string_view text) {
  for (const SyntheticFingers fingers : {SyntheticFingers::kNone, SyntheticFingers::kSpread,
                                         SyntheticFingers::kTogether, SyntheticFingers::kFused}) {
    if (text == toString(fingers)) return fingers;
  }
  return std::nullopt;
}

SyntheticHumanoidParams tPose() {
  SyntheticHumanoidParams params;
  params.armAngle = 90.0f;
  return params;
}

SyntheticHumanoidParams aPose() { return SyntheticHumanoidParams{}; }

SyntheticHumanoidParams randomHumanoidParams(std::uint32_t seed, float voxelSize) {
  std::mt19937 rng(seed);
  const auto uniform = [&rng](float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(rng() / 4294967296.0);
  };
  SyntheticHumanoidParams p;
  p.height = uniform(1.5f, 2.0f);
  p.legRatio = uniform(0.48f, 0.55f);
  p.armRatio = uniform(0.29f, 0.33f);
  p.headSize = uniform(0.115f, 0.145f);
  p.shoulderWidth = uniform(0.19f, 0.22f);
  p.girth = uniform(0.85f, 1.3f);
  p.armAngle = uniform(30.0f, 95.0f);
  p.elbowBend = uniform(0.0f, 30.0f);
  p.legSpread = uniform(0.0f, 12.0f);
  p.kneeBend = uniform(0.0f, 15.0f);
  p.voxelSize = voxelSize;
  return p;
}

Result<SyntheticHumanoid> generateHumanoid(const SyntheticHumanoidParams& params) {
  if (Status status = checkParams(params); !status) return status.error();
  Vec3 leftHandEnd, rightHandEnd;
  std::vector<Vec3> joints = placeJoints(params, leftHandEnd, rightHandEnd);
  std::vector<Vec3> fingerJoints;
  std::vector<BodyPart> parts = bodyParts(params, joints, leftHandEnd, rightHandEnd, fingerJoints);
  // The fingers join the body last, over their own short blend, so fingers apart stay apart.
  std::stable_partition(parts.begin(), parts.end(), [](const BodyPart& part) { return !part.finger; });
  const SkeletonPlan plan = skeletonPlan(!fingerJoints.empty());
  Result<IsoSurface> surface =
      params.separateParts ? meshPiecesApart(params, parts) : meshParts(params, parts);
  if (!surface) return surface.error();
  SyntheticHumanoid humanoid;
  humanoid.referenceSkin =
      designedSkin(surface->positions, parts, kReferenceSkinBlend * params.height, plan.parents);
  humanoid.mesh.positions = std::move(surface->positions);
  humanoid.mesh.indices = std::move(surface->indices);
  float floor = 1e9f, top = -1e9f;
  for (const Vec3& p : humanoid.mesh.positions) {
    floor = std::min(floor, p.y());
    top = std::max(top, p.y());
  }
  const Vec3 drop(0, -floor, 0);
  for (Vec3& p : humanoid.mesh.positions) p += drop;
  for (Vec3& p : joints) p += drop;
  for (Vec3& p : fingerJoints) p += drop;
  humanoid.height = top - floor;
  humanoid.mesh.normals = computeVertexNormals(humanoid.mesh.positions, humanoid.mesh.indices);
  std::vector<Vec3> positions = joints;
  positions.insert(positions.end(), fingerJoints.begin(), fingerJoints.end());
  humanoid.skeleton = buildSkeleton(plan, positions);
  humanoid.jointPositions = std::move(joints);
  humanoid.fingerJoints = std::move(fingerJoints);
  return humanoid;
}

Character toCharacter(const SyntheticHumanoid& humanoid) {
  Character character;
  character.name = "SyntheticHumanoid";
  character.skeletons.push_back(humanoid.skeleton);
  Mesh mesh;
  mesh.name = "SyntheticHumanoid";
  mesh.primitives.push_back(humanoid.mesh);
  character.meshes.push_back(std::move(mesh));
  character.instances.push_back(MeshInstance{0, 0, -1, -1});
  character.source.format = "synthetic";
  return character;
}

Result<Character> toCharacterWithReferenceSkin(const SyntheticHumanoid& humanoid) {
  Character character = toCharacter(humanoid);
  std::vector<int> joints(static_cast<size_t>(humanoid.skeleton.jointCount()));
  std::iota(joints.begin(), joints.end(), 0);
  Result<Skin> skin = makeRestPoseSkin(humanoid.skeleton, 0, joints, "reference");
  if (!skin) return skin.error();
  VertexInfluences influences = humanoid.referenceSkin;
  if (Status status = remapInfluencesToSkin(influences, *skin); !status) return status.error();
  if (Status status = attachSkin(character, 0, std::move(*skin), {std::move(influences)}); !status)
    return status.error();
  return character;
}

}  // namespace rigforge
