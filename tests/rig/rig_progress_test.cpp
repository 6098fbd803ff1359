#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights.hpp"

namespace rigforge {
namespace {

// A generated A-pose humanoid at 2 cm voxels, made once for the file.
const SyntheticHumanoid& progressHumanoid() {
  static const SyntheticHumanoid humanoid = [] {
    SyntheticHumanoidParams params = aPose();
    params.voxelSize = 0.02f;
    return generateHumanoid(params).value();
  }();
  return humanoid;
}

// The humanoid as a static character, its one mesh unskinned.
Character progressScan() {
  Character scan;
  Mesh mesh;
  mesh.primitives.push_back(progressHumanoid().mesh);
  scan.meshes.push_back(mesh);
  scan.source.file = "humanoid.obj";
  return scan;
}

// Every report a progress callback heard, and whether they rose.
struct RigProgressLog {
  std::vector<float> fractions;
  std::vector<std::string> stages;

  ProgressCallback callback() {
    return [this](float fraction, std::string_view stage) {
      fractions.push_back(fraction);
      stages.emplace_back(stage);
      return true;
    };
  }
  bool rising() const {
    for (size_t i = 1; i < fractions.size(); ++i)
      if (fractions[i] < fractions[i - 1]) return false;
    return true;
  }
};

TEST(RigProgress, RigCharacterRisesThroughItsStagesToOne) {
  NativeHumanoidRigger rigger;
  CharacterRigOptions options;
  RigProgressLog log;
  options.progress = log.callback();
  Result<CharacterRig> rig = rigCharacter(progressScan(), rigger, options);
  ASSERT_TRUE(rig.ok()) << rig.error().toString();
  ASSERT_FALSE(log.fractions.empty());
  EXPECT_TRUE(log.rising());
  EXPECT_FLOAT_EQ(log.fractions.front(), 0.0f);
  EXPECT_FLOAT_EQ(log.fractions.back(), 1.0f);
  EXPECT_LT(log.fractions.size(), 100u) << "a few reports a stage, not per vertex";
  const std::set<std::string> stages(log.stages.begin(), log.stages.end());
  for (const char* stage :
       {"preparing the mesh", "fitting the skeleton", "heat weights", "finishing weights", "writing the rig"})
    EXPECT_TRUE(stages.count(stage)) << stage;
}

TEST(RigProgress, CancellingDuringTheWeightsStopsTheRig) {
  NativeHumanoidRigger rigger;
  CharacterRigOptions options;
  int calls = 0;
  int callsWhenCancelled = 0;
  options.progress = [&](float, std::string_view stage) {
    ++calls;
    if (stage != "heat weights") return true;
    if (callsWhenCancelled == 0) callsWhenCancelled = calls;
    return false;
  };
  Result<CharacterRig> rig = rigCharacter(progressScan(), rigger, options);
  ASSERT_FALSE(rig.ok());
  EXPECT_EQ(rig.error().code, ErrorCode::kCancelled);
  EXPECT_NE(rig.error().message.find("heat weights"), std::string::npos) << rig.error().message;
  EXPECT_GT(callsWhenCancelled, 1) << "the mesh and the fit reported first";
  EXPECT_EQ(calls, callsWhenCancelled) << "the rig stops at the first false";
}

TEST(RigProgress, VoxelWeightsReportPerBoneAndCancelBetweenBones) {
  const SyntheticHumanoid& body = progressHumanoid();
  const WeightsMesh mesh{body.mesh.positions, body.mesh.indices};
  WeightsOptions options;
  options.method = WeightsMethod::kVoxel;
  options.voxel.resolution = 64;
  RigProgressLog log;
  options.progress = log.callback();
  Result<SkinWeights> weights = computeSkinWeights(mesh, body.skeleton, options);
  ASSERT_TRUE(weights.ok()) << weights.error().toString();
  EXPECT_TRUE(log.rising());
  EXPECT_FLOAT_EQ(log.fractions.back(), 1.0f);
  const long perBone = std::count(log.stages.begin(), log.stages.end(), "voxel weights");
  EXPECT_GE(perBone, body.skeleton.jointCount() - 1) << "a report per bone";

  int bones = 0;
  options.progress = [&](float, std::string_view stage) { return stage != "voxel weights" || ++bones < 5; };
  Result<SkinWeights> cancelled = computeSkinWeights(mesh, body.skeleton, options);
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error().code, ErrorCode::kCancelled);
  EXPECT_EQ(bones, 5);
}

}  // namespace
}  // namespace rigforge
