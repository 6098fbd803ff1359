#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"
#include "rigforge/retarget/retarget_side.hpp"
#include "rigforge/retarget/retargeter.hpp"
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

// The boxer falls and gets up: hands and body reach the floor. On targets with longer and shorter arms than
// the source's the hands are held on the floor and the body is raised off it. Measured: 4.6 cm (long arms)
// and 5.0 cm (short arms) at worst, a kneeling knee the IK bends below the floor after the body was raised;
// 99 % of frames within 4 cm (before: hands and fingers 22–26 cm under the floor).
TEST(RetargetFloor, AFallKeepsTheBodyAboveTheFloor) {
  const Character boxer = loadFile("BVH/Boxing_Toes.bvh");
  for (float arms : {0.35f, 0.28f}) {
    const Character target = skinnedHumanoid(arms);
    const FloorRun run = retargetOnto(boxer, target);
    const RetargetMetrics metrics = computeRetargetMetrics(run.retargeter, run.result.record);
    EXPECT_GT(metrics.handContactFrames, 100) << "arm ratio " << arms;
    EXPECT_GT(metrics.liftMax, 0.0) << "arm ratio " << arms;
    const float floor = lowestVertex(target, run.skeleton, target.skeletons[0].restPose);
    std::vector<float> depths;
    for (int f = 0; f < run.result.record.frames; f += 5)
      depths.push_back(
          std::max(0.0f, floor - lowestVertex(target, run.skeleton, frameOf(run.result.record, f))));
    std::sort(depths.begin(), depths.end());
    EXPECT_LT(quantile(depths, 0.99), 0.045f) << "arm ratio " << arms;
    EXPECT_LT(depths.back(), 0.06f) << "arm ratio " << arms;
  }
}

}  // namespace
}  // namespace rigforge
