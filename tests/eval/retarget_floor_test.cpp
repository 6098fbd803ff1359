#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/pose_clip.hpp"
#include "rigforge/kinematics/skinning.hpp"
#include "rigforge/retarget/retarget_side.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "support/skinned_humanoid.hpp"
#include "support/test_paths.hpp"

// The floor as a user sees it: the target posed by its own skin, its lowest vertices against its floor (the
// lowest vertex at rest).
namespace rigforge {
namespace {

Character loadFile(const std::string& relative) {
  Result<Character> character = loadCharacter(testing::modelPath(relative));
  EXPECT_TRUE(character.ok()) << character.error().toString();
  return *character;
}

// The first `frames` keys of every track.
Character firstFrames(Character character, int frames) {
  for (JointTracks& tracks : character.clips[0].tracks) {
    for (auto* times : {&tracks.translation.times, &tracks.rotation.times}) {
      if (static_cast<int>(times->size()) > frames) times->resize(static_cast<size_t>(frames));
    }
    if (static_cast<int>(tracks.translation.values.size()) > frames)
      tracks.translation.values.resize(static_cast<size_t>(frames));
    if (static_cast<int>(tracks.rotation.values.size()) > frames)
      tracks.rotation.values.resize(static_cast<size_t>(frames));
  }
  return character;
}

// A generated humanoid with nearest-bone weights, feet on y = 0.
Character skinnedHumanoid(float armRatio) {
  SyntheticHumanoidParams params = aPose();
  params.armRatio = armRatio;
  params.voxelSize = 0.02f;
  return testing::skinnedSyntheticHumanoid(params);
}

// Lowest skinned vertex height (+Y) of `character` posed by `pose`: over every vertex, and over those whose
// strongest joint is in `joints` (when not empty).
float lowestVertex(const Character& character, int skeleton, std::span<const Transform> pose,
                   const std::set<int>& joints = {}) {
  const Skeleton& bones = character.skeletons[static_cast<size_t>(skeleton)];
  const std::vector<Mat4> model = computeModelMatrices(bones, Pose{{pose.begin(), pose.end()}});
  float lowest = std::numeric_limits<float>::max();
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0 || instance.skeleton != skeleton) continue;
    const Skin& skin = character.skins[static_cast<size_t>(instance.skin)];
    std::vector<Mat4> skinMatrices(skin.joints.size());
    computeSkinMatrices(skin, model, skinMatrices);
    for (const Primitive& primitive : character.meshes[static_cast<size_t>(instance.mesh)].primitives) {
      Primitive posed;
      EXPECT_TRUE(skinPrimitive(primitive, skinMatrices, posed).ok());
      for (int v = 0; v < primitive.vertexCount(); ++v) {
        const int strongest =
            skin.joints[primitive.influences.joints[static_cast<size_t>(v * primitive.influences.perVertex)]];
        if (!joints.empty() && !joints.count(strongest)) continue;
        lowest = std::min(lowest, posed.positions[static_cast<size_t>(v)].y());
      }
    }
  }
  return lowest;
}

struct FloorRun {
  Retargeter retargeter;
  RetargetResult result;
  int skeleton = 0;
};

// The baked local poses are kept in the record (frameOf reads them).
FloorRun retargetOnto(const Character& source, const Character& target, RetargetOptions options = {}) {
  options.bake.recordPoses = true;
  Result<RetargetSide> sourceSide = prepareRetargetSide(source, 0, &source.clips[0], {}, "source");
  EXPECT_TRUE(sourceSide.ok()) << sourceSide.error().toString();
  Result<RetargetSide> targetSide = prepareRetargetSide(target, -1, nullptr, {}, "target");
  EXPECT_TRUE(targetSide.ok()) << targetSide.error().toString();
  Result<Retargeter> retargeter =
      Retargeter::create(sourceSide->reference, targetSide->reference,
                         matchSkeletons(sourceSide->reference.analysis, targetSide->reference.analysis),
                         options, targetSide->hull);
  EXPECT_TRUE(retargeter.ok()) << retargeter.error().toString();
  Result<RetargetResult> result = retargeter->run(source.clips[0], targetSide->skeleton);
  EXPECT_TRUE(result.ok()) << result.error().toString();
  return {*retargeter, *result, targetSide->skeleton};
}

std::span<const Transform> frameOf(const RetargetRecord& record, int frame) {
  return {record.finalLocal.data() + static_cast<size_t>(frame * record.joints),
          static_cast<size_t>(record.joints)};
}

// On every third contact frame of every foot, lowest vertex of that foot − floor, sorted, metres.
std::vector<float> plantedFootGaps(const Character& target, const FloorRun& run) {
  const Skeleton& skeleton = target.skeletons[static_cast<size_t>(run.skeleton)];
  const float floor = lowestVertex(target, run.skeleton, skeleton.restPose);
  std::vector<float> gaps;
  const RetargetRecord& record = run.result.record;
  for (size_t k = 0; k < run.retargeter.feet().size(); ++k) {
    const std::vector<int>& joints = run.retargeter.feet()[k].targetJoints;
    const std::set<int> foot(joints.begin(), joints.end());
    for (int f = 0; f < record.frames; f += 3) {
      if (record.feet[k].contact[static_cast<size_t>(f)])
        gaps.push_back(lowestVertex(target, run.skeleton, frameOf(record, f), foot) - floor);
    }
  }
  std::sort(gaps.begin(), gaps.end());
  return gaps;
}

float quantile(const std::vector<float>& sorted, double q) {
  return sorted[static_cast<size_t>(q * static_cast<double>(sorted.size() - 1))];
}

// The IK cleanup turned off keeps the imitated limbs, but the legs still put the body on the target's floor
// (BCN's feet stand a metre below its origin): before, no chain meant no feet and the body floated there.
TEST(RetargetFloor, WithoutIkTheBodyStillStandsOnTheTargetsFloor) {
  const Character walk = firstFrames(loadFile("BVH/01_01.bvh"), 900);
  const Character bcn = loadFile("X/BCN_Epileptic.X");
  RetargetOptions options;
  options.ik.enabled = false;
  const FloorRun run = retargetOnto(walk, bcn, options);
  EXPECT_EQ(run.retargeter.feet().size(), 2u);
  const std::vector<float> gaps = plantedFootGaps(bcn, run);
  ASSERT_GT(gaps.size(), 100u);
  // Measured: 3.0 cm (the imitated legs are not bent onto the floor; BCN's are longer than CMU's scaled
  // ones), 103 cm before.
  EXPECT_LT(std::abs(quantile(gaps, 0.5)), 0.05f) << "median planted-foot gap";
  const RetargetRecord& record = run.result.record;
  for (size_t i = 0; i < record.goals.size(); ++i) EXPECT_TRUE(record.goals[i].allFinite());
}

// CMU's walk onto the artist-skinned BCN_Epileptic (its origin at the hips, its feet a metre below) and onto
// a generated humanoid standing on y = 0: on contact frames the planted foot's lowest vertex is on the floor.
TEST(RetargetFloor, PlantedFeetStandOnTheTargetsFloor) {
  const Character walk = firstFrames(loadFile("BVH/01_01.bvh"), 900);
  const Character bcn = loadFile("X/BCN_Epileptic.X");
  const FloorRun onBcn = retargetOnto(walk, bcn);
  const std::vector<float> bcnGaps = plantedFootGaps(bcn, onBcn);
  ASSERT_GT(bcnGaps.size(), 100u);
  // Measured: median 0.0, 90 % within 0.9 cm, worst 1.5 cm (the artist's blend of shin and foot weights
  // lifts the sole's lowest vertex where the hull's 52 points per joint do not see it); 1.2 and 3.8 cm before
  // the pelvis carried the upper body.
  EXPECT_LT(std::abs(quantile(bcnGaps, 0.5)), 0.01f);
  EXPECT_LT(quantile(bcnGaps, 0.9), 0.015f);
  EXPECT_GT(bcnGaps.front(), -0.01f) << "no planted foot under the floor";
  EXPECT_LT(bcnGaps.back(), 0.05f);

  const Character humanoid = skinnedHumanoid(0.31f);
  const std::vector<float> gaps = plantedFootGaps(humanoid, retargetOnto(walk, humanoid));
  ASSERT_GT(gaps.size(), 100u);
  EXPECT_LT(std::abs(gaps.front()), 0.01f);  // measured: every contact frame within 0.001 mm
  EXPECT_LT(std::abs(gaps.back()), 0.01f);
}

// The joints the retargeter lowers onto the floor while the body rests: the pelvis and what hangs from it but
// the arms and the feet (a leg's effector and below).
std::set<int> bodyJoints(const Retargeter& retargeter) {
  const Skeleton& skeleton = retargeter.target();
  const size_t n = skeleton.parents.size();
  std::vector<bool> cut(n, false);
  for (const RetargetChain& chain : retargeter.chains()) {
    const LimbKind kind = kindOf(chain.label);
    if (kind == LimbKind::kArm) cut[static_cast<size_t>(chain.targetJoints.front())] = true;
    if (kind == LimbKind::kLeg) cut[static_cast<size_t>(chain.targetJoints.back())] = true;
  }
  std::vector<bool> body(n, false);
  std::set<int> joints;
  for (size_t j = 0; j < n; ++j) {  // parents before children
    const int parent = skeleton.parents[j];
    const bool below = static_cast<int>(j) == retargeter.targetPelvis() ||
                       (parent != kNoParent && body[static_cast<size_t>(parent)]);
    body[j] = below && !cut[j];
    if (body[j]) joints.insert(static_cast<int>(j));
  }
  return joints;
}

// The boxer falls, sits on the floor and gets up: hands and body reach the floor. On targets with longer and
// shorter arms than the source's the hands are held on the floor, the body rests on it (lowered onto it as
// well as raised off it), and the arms and legs turn about their root-to-effector lines where they would go
// through it. Measured (every 5th frame, skinned): the whole body at worst 0.89 and 1.03 cm under the floor
// (before the limbs were guarded: 4.6 and 5.0 cm); on the 372 frames the body rests, its lowest vertex (arms
// and feet aside) median −0.1 cm, 90 % below −0.04 cm, at worst 2.3 cm above (the leg's IK lifting a shin the
// lowering had put down). Before, the sitting boxer's seat stayed 5.2 cm (median) above the floor on the
// long-armed target, whose imitated forearms, under the floor, raised the body.
TEST(RetargetFloor, AFallSitsOnTheFloorAndKeepsTheBodyAboveIt) {
  const Character boxer = loadFile("BVH/Boxing_Toes.bvh");
  for (float arms : {0.35f, 0.28f}) {
    const Character target = skinnedHumanoid(arms);
    const FloorRun run = retargetOnto(boxer, target);
    const RetargetRecord& record = run.result.record;
    const RetargetMetrics metrics = computeRetargetMetrics(run.retargeter, record);
    EXPECT_GT(metrics.handContactFrames, 100) << "arm ratio " << arms;
    EXPECT_GT(metrics.liftMax, 0.0) << "arm ratio " << arms;
    EXPECT_GT(metrics.bodyRestFrames, 300) << "arm ratio " << arms;
    EXPECT_LT(metrics.bodyRestFrames, 500) << "arm ratio " << arms;
    EXPECT_GT(metrics.limbSwivelFrames, 0) << "arm ratio " << arms;
    const float floor = lowestVertex(target, run.skeleton, target.skeletons[0].restPose);
    const std::set<int> body = bodyJoints(run.retargeter);
    float deepest = 0.0f;
    std::vector<float> seated;
    for (int f = 0; f < record.frames; f += 5) {
      deepest = std::max(deepest, floor - lowestVertex(target, run.skeleton, frameOf(record, f)));
      if (record.body.contact[static_cast<size_t>(f)])
        seated.push_back(lowestVertex(target, run.skeleton, frameOf(record, f), body) - floor);
    }
    EXPECT_LT(deepest, 0.012f) << "arm ratio " << arms;
    ASSERT_GT(seated.size(), 50u) << "arm ratio " << arms;
    std::sort(seated.begin(), seated.end());
    EXPECT_LT(std::abs(quantile(seated, 0.5)), 0.005f) << "arm ratio " << arms;
    EXPECT_LT(quantile(seated, 0.9), 0.01f) << "arm ratio " << arms;
    EXPECT_GT(seated.front(), -0.012f) << "arm ratio " << arms;
    EXPECT_LT(seated.back(), 0.03f) << "arm ratio " << arms;
  }
}

// HUMAN.blend rigged by RigForge walks CMU 01_03 with its planted feet out of reach of its legs at the
// height the root motion gives its pelvis: the pelvis is lowered there. Measured: planted feet's lowest
// vertex median 0.05 cm off the floor (2.7 cm when the pelvis is not lowered, when the pins give way along
// the legs instead).
TEST(RetargetFloor, ThePelvisIsLoweredWherePlantedFeetAreOutOfTheLegsReach) {
  const Character walk = firstFrames(loadFile("BVH/01_03.bvh"), 900);
  Result<Character> human = loadCharacter(testing::modelPath("BLEND/HUMAN.blend"));
  ASSERT_TRUE(human.ok()) << human.error().toString();
  NativeHumanoidRigger rigger;
  Result<CharacterRig> rigged = rigCharacter(*human, rigger, {});
  ASSERT_TRUE(rigged.ok()) << rigged.error().toString();
  const Character& target = rigged->character;
  const FloorRun lowered = retargetOnto(walk, target);
  const std::vector<float> gaps = plantedFootGaps(target, lowered);
  ASSERT_GT(gaps.size(), 100u);
  EXPECT_LT(std::abs(quantile(gaps, 0.5)), 0.01f);
  EXPECT_GT(gaps.front(), -0.01f) << "no planted foot under the floor";
  float lowest = 0.0f;
  for (float lift : lowered.result.record.lifts) lowest = std::min(lowest, lift);
  EXPECT_LT(lowest, -0.01f) << "the pelvis was lowered";

  RetargetOptions options;
  options.contacts.lowerToReach = false;
  const std::vector<float> given = plantedFootGaps(target, retargetOnto(walk, target, options));
  ASSERT_GT(given.size(), 100u);
  EXPECT_GT(quantile(given, 0.5), 0.015f) << "without lowering the pins give way";
}

// A generated humanoid that kneels and gets up again (30 fps, 3 s): from standing it lowers its hips, turns
// each shin back onto the floor about the knee and each foot back along it, holds the kneel from 1.0 to 1.5 s
// and rises. The turns are world rotations about +X (the body's left), eased in and out.
Character kneelingHumanoid() {
  Character character = skinnedHumanoid(0.31f);
  const Skeleton& skeleton = character.skeletons[0];
  const size_t joints = skeleton.parents.size();
  std::vector<Quat> restWorld(joints);
  for (size_t j = 0; j < joints; ++j) {
    const int parent = skeleton.parents[j];
    restWorld[j] = parent == kNoParent
                       ? skeleton.restPose[j].rotation
                       : restWorld[static_cast<size_t>(parent)] * skeleton.restPose[j].rotation;
  }
  std::vector<bool> turns(joints, false);
  for (const char* name : {"LeftLeg", "RightLeg", "LeftFoot", "RightFoot"})
    turns[static_cast<size_t>(skeleton.findJoint(name))] = true;
  const int knee = skeleton.findJoint("LeftLeg"), hip = skeleton.findJoint("LeftUpLeg");
  const float thigh = skeleton.restPose[static_cast<size_t>(knee)].translation.norm();
  const float hipsDrop = skeleton.restPose[0].translation.y() -
                         (0.055f + thigh - skeleton.restPose[static_cast<size_t>(hip)].translation.y());
  std::vector<float> times;
  std::vector<Transform> locals;
  std::vector<Quat> turned(joints);
  for (int f = 0; f <= 90; ++f) {
    const float t = static_cast<float>(f) / 30.0f;
    const float phase = t < 1.5f ? std::clamp(t, 0.0f, 1.0f) : std::clamp(2.5f - t, 0.0f, 1.0f);
    const float ease = 0.5f - 0.5f * std::cos(static_cast<float>(M_PI) * phase);
    const Quat turn(Eigen::AngleAxisf(0.5f * static_cast<float>(M_PI) * ease, Vec3::UnitX()));
    times.push_back(t);
    for (size_t j = 0; j < joints; ++j) {
      const int parent = skeleton.parents[j];
      const Quat above = parent == kNoParent ? Quat::Identity() : turned[static_cast<size_t>(parent)];
      turned[j] = turns[j] ? turn * above : above;  // the world turn this joint and its children take
      const Quat world = turned[j] * restWorld[j];
      const Quat parentWorld =
          parent == kNoParent ? Quat::Identity()
                              : turned[static_cast<size_t>(parent)] * restWorld[static_cast<size_t>(parent)];
      Transform local = skeleton.restPose[j];
      local.rotation = (parentWorld.conjugate() * world).normalized();
      if (j == 0) local.translation.y() -= ease * hipsDrop;
      locals.push_back(local);
    }
  }
  character.clips.push_back(bakeClip(skeleton, locals, times, "kneel", 0));
  return character;
}

// Kneeling, the knees and shins rest on the floor: the resting body is lowered onto it, and the legs' IK,
// solving for feet pinned flat behind, lifts the knees a little. Measured (skinned, on the held frames): the
// lowest shin vertex 1.3 cm above the floor on a target with the source's proportions and on one with
// shorter legs (resting 28 and 30 frames); no vertex more than 0.01 cm under it.
TEST(RetargetFloor, AKneelingBodyRestsItsKneesOnTheFloor) {
  const Character kneel = kneelingHumanoid();
  SyntheticHumanoidParams shortLegs = aPose();
  shortLegs.legRatio = 0.46f;
  shortLegs.voxelSize = 0.02f;
  for (const Character& target : {skinnedHumanoid(0.31f), testing::skinnedSyntheticHumanoid(shortLegs)}) {
    const FloorRun run = retargetOnto(kneel, target);
    const RetargetRecord& record = run.result.record;
    const float floor = lowestVertex(target, run.skeleton, target.skeletons[0].restPose);
    std::set<int> shins;
    for (const char* name : {"LeftLeg", "RightLeg"}) shins.insert(run.retargeter.target().findJoint(name));
    EXPECT_GT(record.body.contactFrames(), 10);
    float deepest = 0.0f, shinLowest = std::numeric_limits<float>::max();
    for (int f = 0; f < record.frames; ++f) {
      deepest = std::max(deepest, floor - lowestVertex(target, run.skeleton, frameOf(record, f)));
      if (record.times[static_cast<size_t>(f)] >= 1.0f && record.times[static_cast<size_t>(f)] <= 1.5f)
        shinLowest =
            std::min(shinLowest, lowestVertex(target, run.skeleton, frameOf(record, f), shins) - floor);
    }
    EXPECT_LT(deepest, 0.01f) << "no vertex under the floor";
    EXPECT_GT(shinLowest, -0.01f);
    EXPECT_LT(shinLowest, 0.025f) << "the knees on the floor";
  }
}

}  // namespace
}  // namespace rigforge
