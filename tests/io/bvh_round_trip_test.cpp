#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "../../src/io/bvh_euler.hpp"
#include "bvh_test_util.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/bvh.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::maxPositionError;

// Reads a file we wrote in metres (unitsPerMetre 1) without guessing its unit.
Result<Character> readBack(const std::string& text, const std::string& name) {
  return parseBvh(text, name, testing::asWritten());
}

TEST(BvhEuler, DecomposesEveryOrderIncludingGimbalLock) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
  for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    bvh::AxisOrder order{};
    ASSERT_TRUE(bvh::parseAxisOrder(name, &order));
    for (int trial = 0; trial < 400; ++trial) {
      std::array<float, 3> input = {angle(rng), angle(rng) * 0.5f, angle(rng)};
      if (trial % 4 == 0) input[1] = trial % 8 == 0 ? 90.0f : -90.0f;  // gimbal lock
      if (trial % 4 == 1) input[1] = 89.9999f;
      const Quat q = bvh::eulerToQuat(order, input);
      const std::array<float, 3> out = bvh::quatToEuler(order, q);
      for (const float a : out) ASSERT_TRUE(std::isfinite(a));
      EXPECT_LE(std::abs(out[1]), 90.0f + 1e-3f);
      const Quat back = bvh::eulerToQuat(order, out);
      EXPECT_GT(std::abs(back.dot(q)), 1.0f - 1e-6f)
          << name << " " << input[0] << " " << input[1] << " " << input[2];
    }
  }
  bvh::AxisOrder order{};
  EXPECT_FALSE(bvh::parseAxisOrder("XXY", &order));
  EXPECT_FALSE(bvh::parseAxisOrder("XY", &order));
  const std::array<float, 3> fromNan = bvh::quatToEuler({0, 1, 2}, Quat(std::nanf(""), 0, 0, 0));
  for (const float a : fromNan) EXPECT_TRUE(std::isfinite(a));
}

TEST(BvhEuler, UnwrapsNearThePreviousFrame) {
  const bvh::AxisOrder order = {2, 0, 1};
  const std::array<float, 3> previous = {179.0f, 10.0f, -179.0f};
  const Quat q = bvh::eulerToQuat(order, {-179.0f, 10.0f, 179.0f});
  const std::array<float, 3> out = bvh::quatToEuler(order, q, &previous);
  EXPECT_NEAR(out[0], 181.0f, 1e-3f);
  EXPECT_NEAR(out[2], -181.0f, 1e-3f);
}

struct RoundTripCase {
  const char* path;
  const char* order;
  float unitsPerMetre;
};

class BvhRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(BvhRoundTrip, RealFileKeepsJointWorldPositions) {
  const RoundTripCase& c = GetParam();
  const Result<Character> original = loadBvh(testing::modelPath(c.path));
  ASSERT_TRUE(original.ok()) << original.error().toString();
  const std::string dir = testing::outputDir(std::string("bvh_round_trip_") + c.order);
  const std::string out = dir + "/" + std::filesystem::path(c.path).filename().string();
  BvhWriteOptions options;
  options.rotationOrder = c.order;
  options.unitsPerMetre = c.unitsPerMetre;
  ASSERT_TRUE(saveBvh(*original, out, options).ok());
  ImportOptions import;
  import.metresPerUnit = 1.0f / c.unitsPerMetre;
  import.up = UpAxis::kY;
  const Result<Character> back = loadBvh(out, import);
  ASSERT_TRUE(back.ok()) << back.error().toString();

  EXPECT_EQ(back->skeletons[0].jointNames.size(), original->skeletons[0].jointNames.size());
  for (const std::string& name : original->skeletons[0].jointNames) {
    EXPECT_GE(back->skeletons[0].findJoint(name), 0) << name;
  }
  const int frames = original->clips[0].maxKeyCount();
  EXPECT_EQ(back->clips[0].maxKeyCount(), frames);
  const float frameTime = back->clips[0].endTime() / static_cast<float>(frames - 1);
  EXPECT_NEAR(frameTime, original->clips[0].endTime() / static_cast<float>(frames - 1), 1e-6f);
  EXPECT_LT(maxPositionError(*original, *back, frames, frameTime), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(Assimp, BvhRoundTrip,
                         ::testing::Values(RoundTripCase{"BVH/01_01.bvh", "ZXY", 1.0f},
                                           RoundTripCase{"BVH/01_01.bvh", "XYZ", 100.0f},
                                           RoundTripCase{"BVH/01_01.bvh", "YZX", 1.0f},
                                           RoundTripCase{"BVH/01_03.bvh", "ZYX", 1.0f},
                                           RoundTripCase{"BVH/Boxing_Toes.bvh", "XZY", 100.0f},
                                           RoundTripCase{"BVH/Boxing_Toes.bvh", "YXZ", 1.0f}));

TEST(BvhRoundTrip, ReadingTheWrittenFileTwiceGivesTheSameText) {
  const Result<Character> original = loadBvh(testing::modelPath("BVH/Boxing_Toes.bvh"));
  ASSERT_TRUE(original.ok());
  const Result<std::string> firstWritten = bvhToText(*original);
  ASSERT_TRUE(firstWritten.ok()) << firstWritten.error().toString();
  const std::string& first = *firstWritten;
  const Result<Character> back = readBack(first, "first.bvh");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  const Result<std::string> secondWritten = bvhToText(*back);
  ASSERT_TRUE(secondWritten.ok());
  const std::string& second = *secondWritten;
  // Same hierarchy text; numbers agree to float precision.
  EXPECT_EQ(first.substr(0, first.find("MOTION")), second.substr(0, second.find("MOTION")));
  EXPECT_NE(first.find("End Site"), std::string::npos);
  EXPECT_NE(first.find("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"),
            std::string::npos);
}

// A random skeleton with non-identity rest rotations, an animated translation on a non-root joint, an
// End joint and random rotation keys: BVH cannot store rest rotations, so the writer bakes them.
Character randomCharacter(std::mt19937& rng, int jointCount) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const auto randomQuat = [&] {
    return Quat(
        Eigen::AngleAxisf(3.0f * unit(rng), Vec3(unit(rng), unit(rng), unit(rng) + 2.0f).normalized()));
  };
  Character character;
  character.name = "random";
  Skeleton skeleton;
  for (int j = 0; j < jointCount; ++j) {
    const int parent = j == 0 ? kNoParent : static_cast<int>(rng() % j);
    Transform rest;
    rest.translation = Vec3(unit(rng), unit(rng), unit(rng)) * 0.3f;
    rest.rotation = randomQuat();
    skeleton.addJoint("joint_" + std::to_string(j), parent, rest);
  }
  const int endParent = jointCount - 1;
  skeleton.addJoint("joint_" + std::to_string(endParent) + "_End", endParent, Transform{Vec3(0, 0.1f, 0)});
  AnimationClip clip;
  clip.name = "random";
  const int keys = 12;
  for (int j = 0; j < jointCount; ++j) {
    JointTracks& tracks = clip.tracksFor(j);
    for (int k = 0; k < keys; ++k) {
      tracks.rotation.times.push_back(k / 24.0f);
      tracks.rotation.values.push_back(randomQuat());
    }
    if (j == 0 || j == 1) {
      for (int k = 0; k < keys; ++k) {
        tracks.translation.times.push_back(k / 24.0f);
        tracks.translation.values.push_back(skeleton.restPose[j].translation +
                                            Vec3(unit(rng), unit(rng), unit(rng)) * 0.1f);
      }
    }
  }
  character.skeletons.push_back(skeleton);
  character.clips.push_back(clip);
  return character;
}

TEST(BvhRoundTrip, RandomSkeletonsWithRestRotationsKeepJointPositions) {
  std::mt19937 rng(99);
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  for (int trial = 0; trial < 24; ++trial) {
    const Character character = randomCharacter(rng, 2 + trial % 9);
    ASSERT_TRUE(character.validate().ok());
    BvhWriteOptions options;
    options.rotationOrder = orders[trial % 6];
    const Result<std::string> written = bvhToText(character, options);
    ASSERT_TRUE(written.ok()) << written.error().toString();
    const std::string& text = *written;
    const Result<Character> back = readBack(text, "random.bvh");
    ASSERT_TRUE(back.ok()) << back.error().toString() << "\n" << text;
    EXPECT_EQ(back->skeletons[0].jointCount(), character.skeletons[0].jointCount());
    EXPECT_LT(maxPositionError(character, *back, 12, 1.0f / 24.0f), 1e-4f) << "trial " << trial;
    // Only the root and joint 1 are translated: 6 + 6 + 3 × the rest.
    const int joints = character.skeletons[0].jointCount() - 1;
    const std::string header = "Frame Time: ";
    const size_t firstFrame = text.find('\n', text.find(header)) + 1;
    const std::string line = text.substr(firstFrame, text.find('\n', firstFrame) - firstFrame);
    const int values = static_cast<int>(std::count(line.begin(), line.end(), ' ')) + 1;
    EXPECT_EQ(values, 12 + 3 * (joints - 2));
    EXPECT_NE(text.find("End Site"), std::string::npos);
  }
}

TEST(BvhRoundTrip, UniformScaleIsBakedIntoTranslations) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 6; ++trial) {
    Character character = randomCharacter(rng, 5);
    Skeleton& skeleton = character.skeletons[0];
    skeleton.restPose[0].scale = Vec3::Constant(0.01f);  // an armature in centimetres, as FBX files have
    for (int j = 1; j < skeleton.jointCount(); ++j) skeleton.restPose[j].translation *= 100.0f;
    for (JointTracks& tracks : character.clips[0].tracks) {
      if (tracks.joint != 0) {
        for (Vec3& t : tracks.translation.values) t *= 100.0f;
      }
    }
    skeleton.restPose[1].scale = Vec3::Constant(2.0f);
    JointTracks& scaled = character.clips[0].tracksFor(2);
    scaled.scale.times = {0.0f, 0.25f};
    scaled.scale.values = {Vec3::Constant(1.0f), Vec3::Constant(1.5f)};
    ASSERT_TRUE(character.validate().ok());
    const Result<std::string> written = bvhToText(character);
    ASSERT_TRUE(written.ok()) << written.error().toString();
    const std::string& text = *written;
    const Result<Character> back = readBack(text, "scaled.bvh");
    ASSERT_TRUE(back.ok()) << back.error().toString();
    EXPECT_LT(maxPositionError(character, *back, 12, 1.0f / 24.0f), 1e-4f) << "trial " << trial;
  }
}

TEST(BvhWriter, ResamplesToTheRequestedFps) {
  std::mt19937 rng(5);
  const Character character = randomCharacter(rng, 4);  // keys at 24 fps over 11/24 s
  BvhWriteOptions options;
  options.fps = 48.0f;
  const Result<std::string> written = bvhToText(character, options);
  ASSERT_TRUE(written.ok());
  const std::string& text = *written;
  EXPECT_NE(text.find("Frames: 23\nFrame Time: 0.0208333333\n"), std::string::npos);
  const Result<Character> back = readBack(text, "resampled.bvh");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_LT(maxPositionError(character, *back, 23, 1.0f / 48.0f), 1e-4f);
}

TEST(BvhWriter, RestPoseOnlyAndBadOptions) {
  std::mt19937 rng(6);
  const Character character = randomCharacter(rng, 3);
  BvhWriteOptions rest;
  rest.clip = -1;
  const Result<std::string> written = bvhToText(character, rest);
  ASSERT_TRUE(written.ok());
  const std::string& text = *written;
  EXPECT_NE(text.find("Frames: 1\nFrame Time: 0.0333333333\n"), std::string::npos);
  const Result<Character> back = readBack(text, "rest.bvh");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  Character restOnly = character;
  restOnly.clips.clear();
  EXPECT_LT(maxPositionError(restOnly, *back, 1, 0.0f), 1e-5f);

  for (const char* order : {"XXY", "ZX", "abc"}) {
    BvhWriteOptions bad;
    bad.rotationOrder = order;
    const Result<std::string> badWritten = bvhToText(character, bad);
    ASSERT_FALSE(badWritten.ok());
    EXPECT_EQ(badWritten.error().code, ErrorCode::kUsage);
  }
  BvhWriteOptions badClip;
  badClip.clip = 3;
  EXPECT_FALSE(bvhToText(character, badClip).ok());
  BvhWriteOptions badSkeleton;
  badSkeleton.skeleton = 1;
  EXPECT_FALSE(bvhToText(character, badSkeleton).ok());
  BvhWriteOptions badUnits;
  badUnits.unitsPerMetre = 0.0f;
  EXPECT_FALSE(bvhToText(character, badUnits).ok());
}

TEST(BvhWriter, WritesAtomicallyAndLeavesTheOldFileOnFailure) {
  const std::string dir = testing::outputDir("bvh_writer_atomic");
  const std::string path = dir + "/out.bvh";
  ASSERT_TRUE(writeFileAtomically(path, "old").ok());
  Character empty;
  EXPECT_FALSE(saveBvh(empty, path).ok());
  Result<std::string> kept = readFileText(path);
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(*kept, "old");
  std::mt19937 rng(8);
  ASSERT_TRUE(saveBvh(randomCharacter(rng, 3), path).ok());
  const Result<Character> back = loadBvh(path, testing::asWritten());
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_EQ(back->clips[0].name, "out");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);  // no temporary left behind
}

TEST(BvhWriter, AssimpReadsTheWrittenFile) {
  const Result<Character> original = loadBvh(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(original.ok());
  const std::string path = testing::outputDir("bvh_writer_assimp") + "/01_01.bvh";
  BvhWriteOptions options;
  options.unitsPerMetre = 100.0f;
  ASSERT_TRUE(saveBvh(*original, path, options).ok());
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumAnimations, 1u);
  EXPECT_EQ(scene->mAnimations[0]->mNumChannels, 31u);  // one per ROOT/JOINT, as for the original file
  EXPECT_EQ(scene->mAnimations[0]->mChannels[0]->mNumRotationKeys, 2752u);
  EXPECT_NE(scene->mRootNode->FindNode("LeftToeBase"), nullptr);
}

}  // namespace
}  // namespace rigforge
