#include "rigforge/retarget/retargeter.hpp"

#include <gtest/gtest.h>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/synthetic_motion.hpp"

namespace rigforge {
namespace {

using testing::humanoidJoint;
using testing::HumanoidSpec;
using testing::makeHumanoid;
using testing::makeMotion;

// The humanoid of these tests: exact proportions, no fingers, and names no profile knows, so that limbs are
// found and labelled from geometry alone.
HumanoidSpec plain(float scale = 1.0f) {
  HumanoidSpec spec;
  spec.jitter = 0.0f;
  spec.fingers = false;
  spec.scale = scale;
  spec.naming = testing::Naming::kMeaningless;
  return spec;
}

struct Pairing {
  Skeleton source;
  Skeleton target;
  ArmatureAnalysis sourceAnalysis;
  ArmatureAnalysis targetAnalysis;
};

Pairing analyse(Skeleton source, Skeleton target) {
  Pairing setup{std::move(source), std::move(target), {}, {}};
  Result<ArmatureAnalysis> a = analyzeSkeleton(setup.source);
  Result<ArmatureAnalysis> b = analyzeSkeleton(setup.target);
  EXPECT_TRUE(a.ok() && b.ok());
  setup.sourceAnalysis = *a;
  setup.targetAnalysis = *b;
  return setup;
}

RetargetResult retarget(const Pairing& setup, const AnimationClip& clip, RetargetOptions options = {},
                        Retargeter* out = nullptr) {
  options.bake.recordPoses = true;  // the tests read the baked positions
  Result<Retargeter> retargeter =
      Retargeter::create(setup.source, setup.sourceAnalysis, setup.target, setup.targetAnalysis,
                         matchSkeletons(setup.sourceAnalysis, setup.targetAnalysis), options);
  EXPECT_TRUE(retargeter.ok()) << retargeter.error().toString();
  Result<RetargetResult> result = retargeter->run(clip);
  EXPECT_TRUE(result.ok()) << result.error().toString();
  if (out) *out = *retargeter;
  return *result;
}

RetargetOptions transferOnly() {
  RetargetOptions options;
  options.contacts.enabled = false;
  options.contacts.mapFloor = false;
  return options;
}

// Largest distance between the target's joints (as baked) and `map` applied to the source's joints of the
// same name, over every frame.
template <typename Map>
float worstJointError(const Pairing& setup, const AnimationClip& clip, const RetargetResult& result,
                      Map map) {
  float worst = 0.0f;
  const RetargetRecord& record = result.record;
  for (int f = 0; f < record.frames; ++f) {
    const std::vector<Vec3> source = computeJointPositions(
        setup.source, samplePose(setup.source, clip, record.times[static_cast<size_t>(f)]));
    for (int j = 0; j < setup.target.jointCount(); ++j) {
      const int s = setup.source.findJoint(setup.target.jointNames[static_cast<size_t>(j)]);
      if (s < 0) continue;
      const Vec3& baked = record.finalPositions[static_cast<size_t>(f * record.joints + j)];
      worst = std::max(worst, (baked - map(source[static_cast<size_t>(s)])).norm());
    }
  }
  return worst;
}

TEST(Retargeter, OntoItselfReproducesTheMotion) {
  const Skeleton skeleton = makeHumanoid(plain());
  const Pairing setup = analyse(skeleton, skeleton);
  const AnimationClip clip = makeMotion(skeleton, 120, 7);
  const RetargetResult result = retarget(setup, clip, transferOnly());
  EXPECT_LT(worstJointError(setup, clip, result, [](const Vec3& p) { return p; }), 1e-4f);
}

TEST(Retargeter, OntoAScaledCopyReproducesTheScaledMotion) {
  const Skeleton skeleton = makeHumanoid(plain());
  HumanoidSpec small = plain();
  small.scale = 0.6f;
  const Pairing setup = analyse(skeleton, makeHumanoid(small));
  const AnimationClip clip = makeMotion(skeleton, 120, 11);
  Retargeter retargeter =
      *Retargeter::create(setup.source, setup.sourceAnalysis, setup.target, setup.targetAnalysis, {}, {});
  const RetargetResult result = retarget(setup, clip, transferOnly(), &retargeter);
  EXPECT_NEAR(retargeter.rootScale(), 0.6f, 1e-5f);
  const float height = setup.targetAnalysis.frame.height;
  EXPECT_LT(worstJointError(setup, clip, result, [](const Vec3& p) { return Vec3(0.6f * p); }),
            1e-3f * height);
}

TEST(Retargeter, OntoItselfInAnAPoseRestReproducesTheWorldMotion) {
  const Skeleton skeleton = makeHumanoid(plain());
  Skeleton aPose = skeleton;
  for (const char* arm : {"LeftArm", "RightArm"}) {
    const int joint = humanoidJoint(plain(), arm);
    const float sign = arm[0] == 'L' ? -1.0f : 1.0f;
    aPose.restPose[static_cast<size_t>(joint)].rotation = Quat(Eigen::AngleAxisf(sign * 0.8f, Vec3::UnitZ()));
  }
  const Pairing setup = analyse(skeleton, aPose);
  const AnimationClip clip = makeMotion(skeleton, 120, 13);
  const RetargetResult result = retarget(setup, clip, transferOnly());
  EXPECT_LT(worstJointError(setup, clip, result, [](const Vec3& p) { return p; }),
            1e-3f * setup.targetAnalysis.frame.height);
}

TEST(Retargeter, OntoAZUpCopyRotatesTheMotion) {
  const Skeleton skeleton = makeHumanoid(plain());
  Skeleton zUp = skeleton;
  const Quat yToZ(Eigen::AngleAxisf(1.5707963f, Vec3::UnitX()));  // +Y up → +Z up, +Z forward → −Y
  zUp.restPose[0].rotation = yToZ;
  zUp.restPose[0].translation = yToZ * zUp.restPose[0].translation;
  const Pairing setup = analyse(skeleton, zUp);
  EXPECT_GT(std::abs(setup.targetAnalysis.frame.up.z()), 0.9f);
  const AnimationClip clip = makeMotion(skeleton, 90, 17);
  const RetargetResult result = retarget(setup, clip, transferOnly());
  EXPECT_LT(worstJointError(setup, clip, result, [&](const Vec3& p) { return Vec3(yToZ * p); }), 1e-3f);
}

TEST(Retargeter, DifferentJointCountsKeepTheEffectorsOnTheirTargets) {
  HumanoidSpec many = plain();
  many.spineJoints = 5;
  many.armTwistJoints = 2;
  many.hipJoints = true;
  HumanoidSpec few = plain();
  few.spineJoints = 2;
  few.legLength = 1.2f;
  for (const auto& [from, to] : {std::pair{many, few}, std::pair{few, many}}) {
    const Pairing setup = analyse(makeHumanoid(from), makeHumanoid(to));
    const AnimationClip clip = makeMotion(setup.source, 90, 19);
    Retargeter retargeter =
        *Retargeter::create(setup.source, setup.sourceAnalysis, setup.target, setup.targetAnalysis, {}, {});
    const RetargetResult result = retarget(setup, clip, transferOnly(), &retargeter);
    ASSERT_GE(retargeter.chains().size(), 5u);  // spine, two arms, two legs
    const RetargetRecord& record = result.record;
    for (size_t c = 0; c < retargeter.chains().size(); ++c) {
      if (kindOf(retargeter.chains()[c].label) == LimbKind::kSpine) continue;
      for (int f = 0; f < record.frames; ++f) {
        const size_t i = static_cast<size_t>(f) * retargeter.chains().size() + c;
        ASSERT_LT((record.effectors[i] - record.goals[i]).norm(), 0.01f)
            << "chain " << c << " ("
            << setup.target.jointNames[static_cast<size_t>(retargeter.chains()[c].targetJoints.back())]
            << ", " << toString(retargeter.chains()[c].solver) << ") frame " << f;
      }
    }
  }
}

// A chain map pairing limbs of equal labels only (independent of the matcher's scores).
ChainMap pairsByLabel(const ArmatureAnalysis& source, const ArmatureAnalysis& target) {
  ChainMap map;
  std::vector<bool> used(source.limbs.limbs.size(), false);
  for (size_t t = 0; t < target.limbs.limbs.size(); ++t) {
    const LimbLabel label = target.limbs.limbs[t].label;
    for (size_t s = 0; s < source.limbs.limbs.size() && label != LimbLabel::kOther; ++s) {
      if (used[s] || source.limbs.limbs[s].label != label) continue;
      used[s] = true;
      ChainPair pair;
      pair.label = label;
      pair.sourceLimb = static_cast<int>(s);
      pair.targetLimb = static_cast<int>(t);
      map.pairs.push_back(pair);
      break;
    }
  }
  return map;
}

TEST(Retargeter, MissingArmAndTailLeaveTheirJointsAtRest) {
  HumanoidSpec oneArm = plain();
  oneArm.leftArm = false;
  HumanoidSpec withTail = plain();
  withTail.tail = true;
  const Pairing setup = analyse(makeHumanoid(oneArm), makeHumanoid(withTail));
  const AnimationClip clip = makeMotion(setup.source, 60, 23);
  RetargetOptions options = transferOnly();
  options.bake.recordPoses = true;
  const RetargetResult result =
      *Retargeter::create(setup.source, setup.sourceAnalysis, setup.target, setup.targetAnalysis,
                          pairsByLabel(setup.sourceAnalysis, setup.targetAnalysis), options)
           ->run(clip);
  ASSERT_EQ(result.record.finalLocal.size(), static_cast<size_t>(60 * result.record.joints));
  for (const char* name : {"Tail1", "Tail3", "LeftArm", "LeftForeArm"}) {
    const int joint = humanoidJoint(withTail, name);
    ASSERT_GE(joint, 0) << name;
    for (int f = 0; f < result.record.frames; ++f) {
      const Transform& local =
          result.record.finalLocal[static_cast<size_t>(f * result.record.joints + joint)];
      EXPECT_GT(std::abs(local.rotation.dot(setup.target.restPose[static_cast<size_t>(joint)].rotation)),
                1.0f - 1e-6f)
          << name;
    }
  }
  // The legs, which both have, move.
  const int right = humanoidJoint(withTail, "RightLeg");
  EXPECT_NE(result.clip.findTracks(right), nullptr);
}

TEST(Retargeter, IsDeterministic) {
  const Pairing setup = analyse(makeHumanoid(plain()), makeHumanoid(plain(0.8f)));
  const AnimationClip clip = makeMotion(setup.source, 60, 29);
  const RetargetResult a = retarget(setup, clip);
  const RetargetResult b = retarget(setup, clip);
  ASSERT_EQ(a.clip.tracks.size(), b.clip.tracks.size());
  ASSERT_FALSE(a.clip.tracks.empty());
  for (size_t t = 0; t < a.clip.tracks.size(); ++t) {
    ASSERT_EQ(a.clip.tracks[t].rotation.values.size(), b.clip.tracks[t].rotation.values.size());
    for (size_t k = 0; k < a.clip.tracks[t].rotation.values.size(); ++k)
      EXPECT_EQ(a.clip.tracks[t].rotation.values[k].coeffs(), b.clip.tracks[t].rotation.values[k].coeffs());
    EXPECT_EQ(a.clip.tracks[t].translation.values, b.clip.tracks[t].translation.values);
  }
}

TEST(Retargeter, RejectsAPairNamingNoLimb) {
  const Pairing setup = analyse(makeHumanoid(plain()), makeHumanoid(plain()));
  ChainMap map;
  map.pairs.emplace_back();
  map.pairs.back().sourceLimb = 0;
  map.pairs.back().targetLimb = 99;
  Result<Retargeter> retargeter =
      Retargeter::create(setup.source, setup.sourceAnalysis, setup.target, setup.targetAnalysis, map);
  ASSERT_FALSE(retargeter.ok());
  EXPECT_NE(retargeter.error().message.find("found 99"), std::string::npos) << retargeter.error().toString();
  map.pairs.back().targetLimb = -1;  // not a limb and no resolved joints
  EXPECT_FALSE(
      Retargeter::create(setup.source, setup.sourceAnalysis, setup.target, setup.targetAnalysis, map).ok());
}

}  // namespace
}  // namespace rigforge
