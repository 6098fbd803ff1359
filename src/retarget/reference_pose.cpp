#include "rigforge/retarget/reference_pose.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/clip_bake.hpp"
#include "rigforge/retarget/joint_indexing.hpp"

namespace rigforge {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kStandingUpright = 0.819f;  // cos 35°: spine and reversed legs at most this far apart
constexpr float kStandingLegs = 0.85f;      // mean |hip → ankle| / leg length of a standing pose
constexpr float kSameUp = 0.866f;           // cos 30°: the rest pose's up agrees with the frames'
constexpr int kSampledFrames = 120;         // frames of a clip kAuto considers besides the first

float degrees(float cosine) { return std::acos(std::clamp(cosine, -1.0f, 1.0f)) * 180.0f / kPi; }

std::string fixed(float value, int digits) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(digits);
  text << value;
  return text.str();
}

// Upper, middle and end joint (skeleton indices) of a limb: its two-bone core, else its first, middle and
// last joints.
std::optional<std::array<int, 3>> limbCore(const Limb& limb, const std::vector<Vec3>& positions,
                                           const std::vector<std::optional<CanonicalJoint>>& names) {
  if (limb.jointCount() < 3) return std::nullopt;
  const std::optional<std::array<int, 3>> core = findTwoBoneCore(limb, positions, names);
  std::array<int, 3> at = core ? *core : std::array<int, 3>{0, limb.jointCount() / 2, limb.jointCount() - 1};
  for (int& index : at) index = limb.joints[static_cast<size_t>(index)];
  return at;
}

float straightness(const std::array<int, 3>& core, const std::vector<Vec3>& positions) {
  const Vec3& a = positions[static_cast<size_t>(core[0])];
  const Vec3& b = positions[static_cast<size_t>(core[1])];
  const Vec3& c = positions[static_cast<size_t>(core[2])];
  const float path = (b - a).norm() + (c - b).norm();
  return path > 1e-9f ? (c - a).norm() / path : 0.0f;
}

// The principal axis nearest `direction` (unit), signed.
Vec3 nearestAxis(const Vec3& direction) {
  int largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  Vec3 axis = Vec3::Zero();
  axis[largest] = direction[largest] < 0.0f ? -1.0f : 1.0f;
  return axis;
}

// Signed angle (radians, about `up`) that turns `lateral` (orthogonal to up) onto the nearest horizontal
// principal axis; the horizontal axes are the principal axes orthogonal to the principal axis nearest up.
float squaringAngle(const Vec3& lateral, const Vec3& up) {
  const Vec3 vertical = nearestAxis(up);
  float best = kPi;
  for (int axis = 0; axis < 3; ++axis) {
    if (vertical[axis] != 0.0f) continue;
    for (float sign : {1.0f, -1.0f}) {
      Vec3 target = Vec3::Zero();
      target[axis] = sign;
      target = (target - target.dot(up) * up).normalized();
      const float angle = std::atan2(lateral.cross(target).dot(up), lateral.dot(target));
      if (std::abs(angle) < std::abs(best)) best = angle;
    }
  }
  return best;
}

// Pelvis → shoulders (or the spine's end) of a pose; nullopt without a pelvis or anything above it.
std::optional<Vec3> spineVector(const ArmatureAnalysis& analysis, const std::vector<Vec3>& positions,
                                const Vec3& pelvis) {
  const int armL = analysis.limbs.find(LimbLabel::kArmL);
  const int armR = analysis.limbs.find(LimbLabel::kArmR);
  if (armL >= 0 && armR >= 0) {
    const Vec3 shoulders = 0.5f * (positions[static_cast<size_t>(analysis.limbs.limbs[armL].root())] +
                                   positions[static_cast<size_t>(analysis.limbs.limbs[armR].root())]);
    return shoulders - pelvis;
  }
  const int spine = analysis.limbs.find(LimbLabel::kSpine);
  if (spine < 0) return std::nullopt;
  return positions[static_cast<size_t>(analysis.limbs.limbs[static_cast<size_t>(spine)].effector())] - pelvis;
}

// The two-bone cores of the left and right legs; fewer than two entries when a leg is missing.
std::vector<std::array<int, 3>> legCores(const ArmatureAnalysis& analysis, const std::vector<Vec3>& positions,
                                         const std::vector<std::optional<CanonicalJoint>>& names) {
  std::vector<std::array<int, 3>> legs;
  for (LimbLabel label : {LimbLabel::kLegL, LimbLabel::kLegR}) {
    const int limb = analysis.limbs.find(label);
    if (limb < 0) continue;
    if (auto core = limbCore(analysis.limbs.limbs[static_cast<size_t>(limb)], positions, names))
      legs.push_back(*core);
  }
  return legs;
}

// The skeleton posed by clip frame `time` as its rest pose.
Skeleton posedSkeleton(const Skeleton& skeleton, const AnimationClip& clip, float time) {
  Skeleton posed = skeleton;
  posed.restPose = samplePose(skeleton, clip, time).local;
  return posed;
}

// Turns every root of `skeleton`'s rest pose by `angle` radians about `up` through `pivot` (model space).
void turnRestPose(Skeleton& skeleton, const Vec3& up, const Vec3& pivot, float angle) {
  const Quat turn(Eigen::AngleAxisf(angle, up));
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (skeleton.parents[static_cast<size_t>(j)] != kNoParent) continue;
    Transform& root = skeleton.restPose[static_cast<size_t>(j)];
    root.rotation = (turn * root.rotation).normalized();
    root.translation = pivot + turn * (root.translation - pivot);
  }
}

}  // namespace

std::optional<ReferencePoseChoice> parseReferencePoseChoice(std::string_view text) {
  if (text == "auto") return ReferencePoseChoice{ReferencePoseRule::kAuto, 0};
  if (text == "rest") return ReferencePoseChoice{ReferencePoseRule::kRest, 0};
  if (text == "first") return ReferencePoseChoice{ReferencePoseRule::kFirst, 0};
  int frame = -1;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), frame);
  if (error != std::errc() || end != text.data() + text.size() || frame < 0) return std::nullopt;
  return ReferencePoseChoice{ReferencePoseRule::kFrame, frame};
}

StandingMeasure measureStanding(const ArmatureAnalysis& analysis, const std::vector<Vec3>& positions) {
  StandingMeasure measure;
  const std::vector<std::optional<CanonicalJoint>> names = canonicalJointNames(analysis);
  const std::vector<std::array<int, 3>> legs = legCores(analysis, positions, names);
  if (legs.size() < 2) {
    measure.problem = "expected two legs, found " + std::to_string(legs.size());
    return measure;
  }
  Vec3 down = Vec3::Zero();
  Vec3 hips = Vec3::Zero();
  for (const std::array<int, 3>& leg : legs) {
    const Vec3 hip = positions[static_cast<size_t>(leg[0])];
    const Vec3 vector = positions[static_cast<size_t>(leg[2])] - hip;
    if (vector.squaredNorm() > 1e-12f) down += vector.normalized();
    hips += 0.5f * hip;
    measure.legStraight += 0.5f * straightness(leg, positions);
  }
  const std::optional<Vec3> spine = spineVector(analysis, positions, hips);
  if (!spine || spine->squaredNorm() < 1e-12f || down.squaredNorm() < 1e-12f) {
    measure.problem = "expected a spine above the legs, found none";
    return measure;
  }
  const Vec3 spineUp = spine->normalized();
  down.normalize();
  measure.upright = spineUp.dot(-down);
  const Vec3 up = spineUp - down;
  measure.up = up.squaredNorm() > 1e-12f ? Vec3(up.normalized()) : spineUp;

  int arms = 0;
  for (LimbLabel label : {LimbLabel::kArmL, LimbLabel::kArmR}) {
    const int limb = analysis.limbs.find(label);
    if (limb < 0) continue;
    const std::optional<std::array<int, 3>> core =
        limbCore(analysis.limbs.limbs[static_cast<size_t>(limb)], positions, names);
    if (!core) continue;
    const Vec3 arm = positions[static_cast<size_t>((*core)[2])] - positions[static_cast<size_t>((*core)[0])];
    if (arm.squaredNorm() < 1e-12f) continue;
    const float fromDown = degrees(arm.normalized().dot(-measure.up));
    measure.armSpread += straightness(*core, positions) * std::min(1.0f, fromDown / 45.0f);
    ++arms;
  }
  if (arms > 0) measure.armSpread /= static_cast<float>(arms);

  Vec3 lateral = positions[static_cast<size_t>(legs[0][0])] - positions[static_cast<size_t>(legs[1][0])];
  lateral -= lateral.dot(measure.up) * measure.up;
  if (lateral.squaredNorm() > 1e-12f)
    measure.square = std::max(0.0f, std::cos(2.0f * squaringAngle(lateral.normalized(), measure.up)));

  if (measure.upright < kStandingUpright) {
    measure.problem =
        "legs and spine " + fixed(180.0f - degrees(measure.upright), 0) + "° apart, expected about 180°";
  } else if (measure.legStraight < kStandingLegs) {
    measure.problem = "legs bent (straightness " + fixed(measure.legStraight, 2) + ", expected " +
                      fixed(kStandingLegs, 2) + " or more)";
  }
  measure.standing = measure.problem.empty();
  return measure;
}

Result<ReferencePose> chooseReferencePose(const Skeleton& skeleton, const AnimationClip* clip,
                                          const ReferencePoseChoice& choice, const JointUsage& usage,
                                          const ArmatureOptions& options) {
  Result<ArmatureAnalysis> restAnalysis = analyzeSkeleton(skeleton, usage, options);
  if (!restAnalysis) return restAnalysis.error();
  ReferencePose rest;
  rest.skeleton = skeleton;
  rest.ownRest = skeleton.restPose;
  rest.info.measure = measureStanding(*restAnalysis, restAnalysis->restPositions);
  rest.analysis = std::move(*restAnalysis);
  if (choice.rule == ReferencePoseRule::kRest) {
    rest.info.reason = "the rest pose, as asked";
    return rest;
  }

  const std::vector<float> times = clip ? retargetFrameTimes(*clip, 0.0f) : std::vector<float>{};
  // The pose of frame `frame`, turned square to the axes, analysed.
  const auto fromFrame = [&](int frame) -> Result<ReferencePose> {
    ReferencePose pose;
    pose.ownRest = skeleton.restPose;
    pose.info.frame = frame;
    pose.info.time = times[static_cast<size_t>(frame)];
    pose.skeleton = posedSkeleton(skeleton, *clip, pose.info.time);
    Result<ArmatureAnalysis> analysis = analyzeSkeleton(pose.skeleton, usage, options);
    if (!analysis) return analysis.error();
    const StandingMeasure measure = measureStanding(*analysis, analysis->restPositions);
    const std::vector<Vec3>& positions = analysis->restPositions;
    const std::vector<std::array<int, 3>> legs =
        legCores(*analysis, positions, canonicalJointNames(*analysis));
    if (legs.size() == 2) {
      const Vec3 hipL = positions[static_cast<size_t>(legs[0][0])];
      const Vec3 hipR = positions[static_cast<size_t>(legs[1][0])];
      Vec3 lateral = hipL - hipR;
      lateral -= lateral.dot(measure.up) * measure.up;
      if (lateral.squaredNorm() > 1e-12f) {
        const float angle = squaringAngle(lateral.normalized(), measure.up);
        turnRestPose(pose.skeleton, measure.up, 0.5f * (hipL + hipR), angle);
        pose.info.turn = angle * 180.0f / kPi;
        analysis = analyzeSkeleton(pose.skeleton, usage, options);
        if (!analysis) return analysis.error();
      }
    }
    pose.info.measure = measureStanding(*analysis, analysis->restPositions);
    pose.analysis = std::move(*analysis);
    return pose;
  };
  const auto frameName = [&](int frame) {
    return "frame " + std::to_string(frame) + " (" + fixed(times[static_cast<size_t>(frame)], 2) + " s)";
  };

  if (choice.rule == ReferencePoseRule::kFirst || choice.rule == ReferencePoseRule::kFrame) {
    const int frame = choice.rule == ReferencePoseRule::kFirst ? 0 : choice.frame;
    if (!clip)
      return makeError(ErrorCode::kInvalidData,
                       "expected a clip to take the reference pose from, found none");
    if (frame >= static_cast<int>(times.size())) {
      return makeError(ErrorCode::kUsage, "expected a reference frame below " + std::to_string(times.size()) +
                                              ", found " + std::to_string(frame));
    }
    Result<ReferencePose> pose = fromFrame(frame);
    if (!pose) return pose.error();
    pose->info.reason = frameName(frame) + ", as asked";
    return pose;
  }

  // kAuto: the best standing frame among the first and up to kSampledFrames spread over the clip.
  std::optional<int> best;
  StandingMeasure bestMeasure;
  int sampled = 0;
  if (clip && !times.empty()) {
    const int count = static_cast<int>(times.size());
    const int step = std::max(1, count / kSampledFrames);
    for (int frame = 0; frame < count; frame += step) {
      ++sampled;
      Result<ArmatureAnalysis> analysis =
          analyzeSkeleton(posedSkeleton(skeleton, *clip, times[static_cast<size_t>(frame)]), usage, options);
      if (!analysis) return analysis.error();
      const StandingMeasure measure = measureStanding(*analysis, analysis->restPositions);
      if (measure.standing && (!best || measure.score() > bestMeasure.score())) {
        best = frame;
        bestMeasure = measure;
      }
    }
  }
  if (rest.info.measure.standing && (!best || rest.info.measure.up.dot(bestMeasure.up) >= kSameUp)) {
    rest.info.reason = "the rest pose stands (spine " + fixed(degrees(rest.info.measure.upright), 0) +
                       "° off the line of the legs)";
    return rest;
  }
  if (!best) {
    // Nothing stands (a creature, a crouching clip): the rest pose as it is, as before there was a choice.
    rest.info.reason = "no pose stands (rest pose: " + rest.info.measure.problem + "; " +
                       std::to_string(sampled) + " frames sampled): the rest pose as it is";
    return rest;
  }
  Result<ReferencePose> pose = fromFrame(*best);
  if (!pose) return pose.error();
  const std::string why = rest.info.measure.standing
                              ? "its up is " + fixed(degrees(rest.info.measure.up.dot(bestMeasure.up)), 0) +
                                    "° from the standing frames'"
                              : rest.info.measure.problem;
  pose->info.reason =
      "the rest pose does not stand (" + why + "); " + frameName(*best) +
      " is the most T- or A-like standing frame of " + std::to_string(sampled) + " sampled" +
      (std::abs(pose->info.turn) > 0.05f ? ", turned " + fixed(pose->info.turn, 1) + "° square to the axes"
                                         : std::string());
  return pose;
}

}  // namespace rigforge
