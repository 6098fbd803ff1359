#include <gtest/gtest.h>

#include <map>

#include "retarget/maya_style_bvh.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/bvh.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/retarget_side.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::MayaStyle;

constexpr int kFrames = 360;

const Character& cmuWalk() {
  static const Character walk = [] {
    Result<Character> loaded = loadBvh(testing::modelPath("BVH/01_01.bvh"));
    EXPECT_TRUE(loaded.ok()) << loaded.error().toString();
    return *loaded;
  }();
  return walk;
}

struct Variant {
  const char* name;
  MayaStyle style;
};

std::vector<Variant> variants() {
  std::vector<Variant> list = {
      {"bone axes", {.boneAxes = true}},
      {"root above the hips", {.rootAboveHips = true}},
      {"positions on every joint", {.positionsEverywhere = true}},
      {"Z-up", {.zUp = true}},
      {"root offset", {.rootOffset = true}},
      {"all at once",
       {.boneAxes = true,
        .rootAboveHips = true,
        .positionsEverywhere = true,
        .zUp = true,
        .rootOffset = true}},
  };
  for (Variant& variant : list) variant.style.frames = kFrames;
  return list;
}

Character readVariant(const Variant& variant) {
  Result<Character> loaded = parseBvh(testing::mayaStyleBvh(cmuWalk(), variant.style), "maya.bvh");
  EXPECT_TRUE(loaded.ok()) << variant.name << ": " << loaded.error().toString();
  return loaded.ok() ? *loaded : Character{};
}

// Per frame, the world position of every joint of `character` by name.
std::vector<std::map<std::string, Vec3>> worldMotion(const Character& character, int frames) {
  const Skeleton& skeleton = character.skeletons[0];
  const std::vector<float> times = retargetFrameTimes(character.clips[0], 0.0f);
  std::vector<std::map<std::string, Vec3>> motion;
  for (int f = 0; f < frames; ++f) {
    const std::vector<Vec3> positions = computeJointPositions(
        skeleton, samplePose(skeleton, character.clips[0], times[static_cast<size_t>(f)]));
    std::map<std::string, Vec3>& named = motion.emplace_back();
    for (int j = 0; j < skeleton.jointCount(); ++j)
      named[skeleton.jointNames[static_cast<size_t>(j)]] = positions[static_cast<size_t>(j)];
  }
  return motion;
}

TEST(MayaStyleSources, ImportWithTheOriginalsWorldMotion) {
  const std::vector<std::map<std::string, Vec3>> original = worldMotion(cmuWalk(), kFrames);
  for (const Variant& variant : variants()) {
    const Character character = readVariant(variant);
    ASSERT_FALSE(character.skeletons.empty()) << variant.name;
    const std::vector<std::map<std::string, Vec3>> motion = worldMotion(character, kFrames);
    float worst = 0.0f;
    for (int f = 0; f < kFrames; ++f) {
      for (const auto& [name, position] : original[static_cast<size_t>(f)]) {
        ASSERT_TRUE(motion[static_cast<size_t>(f)].count(name)) << variant.name << ": no joint " << name;
        worst = std::max(worst, (motion[static_cast<size_t>(f)].at(name) - position).norm());
      }
    }
    EXPECT_LT(worst, 1e-4f) << variant.name;
  }
}

Character mixamoCharacter(unsigned seed, float scale) {
  testing::HumanoidSpec spec;
  spec.seed = seed;
  spec.scale = scale;
  Character character;
  character.skeletons.push_back(testing::HumanoidBuilder(spec).build());
  return character;
}

Retargeter makeRetargeter(const Character& source, const Character& target, ReferencePoseChoice pose = {}) {
  Result<RetargetSide> sourceSide = prepareRetargetSide(source, 0, &source.clips[0], pose, "source");
  EXPECT_TRUE(sourceSide.ok()) << sourceSide.error().toString();
  Result<RetargetSide> targetSide = prepareRetargetSide(target, 0, nullptr, {}, "target");
  EXPECT_TRUE(targetSide.ok()) << targetSide.error().toString();
  RetargetOptions options;
  options.bake.recordPoses = true;  // the baked positions are compared
  Result<Retargeter> retargeter = Retargeter::create(
      sourceSide->reference, targetSide->reference,
      matchSkeletons(sourceSide->reference.analysis, targetSide->reference.analysis), options);
  EXPECT_TRUE(retargeter.ok()) << retargeter.error().toString();
  return *retargeter;
}

RetargetResult retargetOnto(const Character& source, const Character& target, ReferencePoseChoice pose = {}) {
  Result<RetargetResult> result = makeRetargeter(source, target, pose).run(source.clips[0]);
  EXPECT_TRUE(result.ok()) << result.error().toString();
  return *result;
}

// Every (frame, joint) distance between two runs' baked target positions, sorted.
std::vector<float> differences(const RetargetRecord& a, const RetargetRecord& b) {
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_FALSE(a.finalPositions.empty());
  std::vector<float> distances;
  for (size_t i = 0; i < std::min(a.finalPositions.size(), b.finalPositions.size()); ++i)
    distances.push_back((a.finalPositions[i] - b.finalPositions[i]).norm());
  std::sort(distances.begin(), distances.end());
  return distances;
}

const std::vector<Character>& mixamoTargets() {
  static const std::vector<Character> targets = {mixamoCharacter(1, 1.0f), mixamoCharacter(7, 0.8f)};
  return targets;
}

TEST(MayaStyleSources, TakeAStandingFrameWhenTheRestPoseLiesDown) {
  const Retargeter plain = makeRetargeter(readVariant({"plain", {.frames = kFrames}}), mixamoTargets()[0]);
  EXPECT_TRUE(plain.sourceReference().isRest()) << plain.sourceReference().reason;
  const Retargeter maya = makeRetargeter(readVariant(variants().back()), mixamoTargets()[0]);
  EXPECT_FALSE(maya.sourceReference().isRest());
  EXPECT_TRUE(maya.sourceReference().measure.standing);
  EXPECT_NE(maya.sourceReference().reason.find("does not stand"), std::string::npos)
      << maya.sourceReference().reason;
}

// Joint frames, a root above the hips, position channels, Z-up and a root offset change nothing: with the
// same reference frame the result is the original's to rounding, whatever the source's joint axes.
TEST(MayaStyleSources, RetargetLikeTheOriginalFromTheSameFrame) {
  const Character original = readVariant({"plain", {.frames = kFrames}});
  for (const Character& target : mixamoTargets()) {
    for (const Variant& variant : variants()) {
      const Character source = readVariant(variant);
      const ReferencePoseChoice first{ReferencePoseRule::kFirst, 0};
      const std::vector<float> distances = differences(retargetOnto(source, target, first).record,
                                                       retargetOnto(original, target, first).record);
      EXPECT_LT(distances.back(), 1e-3f) << variant.name;  // measured: at most 0.1 mm
    }
  }
}

// With the automatic choice the original stands in its rest pose and a Maya file in one of its frames:
// the two references differ in knee bend and foot twist, which moves a few joints of a few frames.
TEST(MayaStyleSources, RetargetLikeTheOriginalFromTheirOwnReferences) {
  const Character original = readVariant({"plain", {.frames = kFrames}});
  for (const Character& target : mixamoTargets()) {
    const RetargetRecord expected = retargetOnto(original, target).record;
    for (const Variant& variant : variants()) {
      const std::vector<float> distances =
          differences(retargetOnto(readVariant(variant), target).record, expected);
      // Measured: worst 2.0 cm (the left foot in frame 0, where the references' foot twists differ most).
      EXPECT_LT(distances.back(), 0.025f) << variant.name;
      EXPECT_LT(distances[distances.size() * 999 / 1000], 0.01f) << variant.name;
    }
  }
}

// `character` with every joint's frame turned by a seeded rotation (rest pose and clip re-expressed), so its
// joint axes are anybody's while its world motion stays the same.
Character withTurnedJointFrames(Character character, unsigned seed) {
  Skeleton& skeleton = character.skeletons[0];
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<Quat> turns(static_cast<size_t>(skeleton.jointCount()));
  for (Quat& turn : turns) turn = Quat(unit(random), unit(random), unit(random), unit(random)).normalized();
  const auto parentTurn = [&](int joint) {
    const int parent = skeleton.parents[static_cast<size_t>(joint)];
    return parent == kNoParent ? Quat::Identity() : turns[static_cast<size_t>(parent)];
  };
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    Transform& rest = skeleton.restPose[static_cast<size_t>(j)];
    rest.translation = parentTurn(j).conjugate() * rest.translation;
    rest.rotation = (parentTurn(j).conjugate() * rest.rotation * turns[static_cast<size_t>(j)]).normalized();
  }
  for (JointTracks& tracks : character.clips[0].tracks) {
    const Quat parent = parentTurn(tracks.joint);
    for (Vec3& value : tracks.translation.values) value = parent.conjugate() * value;
    for (Quat& value : tracks.rotation.values)
      value = (parent.conjugate() * value * turns[static_cast<size_t>(tracks.joint)]).normalized();
  }
  return character;
}

// A glTF character with `mixamorig:` names playing its own clip as the source: turning its joint frames
// (glTF keeps rest rotations, so its rest pose still stands) changes nothing of what its motion retargets to.
TEST(MayaStyleSources, AGltfSourcesJointAxesChangeNothing) {
  Character source = mixamoCharacter(3, 1.05f);
  const AnimationClip clip = retargetOnto(readVariant({"plain", {.frames = kFrames}}), source).clip;
  source.clips = {clip};
  const std::string dir = testing::outputDir("mixamo_gltf_source");
  ASSERT_TRUE(saveCharacter(source, dir + "/plain.glb").ok());
  ASSERT_TRUE(saveCharacter(withTurnedJointFrames(source, 11), dir + "/turned.glb").ok());
  Result<Character> plain = loadCharacter(dir + "/plain.glb");
  Result<Character> turned = loadCharacter(dir + "/turned.glb");
  ASSERT_TRUE(plain.ok() && turned.ok());
  for (const Character& target : mixamoTargets()) {
    const std::vector<float> distances =
        differences(retargetOnto(*turned, target).record, retargetOnto(*plain, target).record);
    EXPECT_LT(distances.back(), 1e-3f);
  }
}

}  // namespace
}  // namespace rigforge
