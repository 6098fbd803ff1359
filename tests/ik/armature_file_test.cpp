#include "rigforge/ik/armature_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "multi_test_rigs.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::chainOf;
using testing::multiTestSkeleton;

IkArmature sampleArmature(const Skeleton& skeleton) {
  IkArmature armature;
  armature.name = "upper body";
  armature.mode = ArmatureMode::kPriority;
  armature.settings.passes = 6;
  armature.settings.nullSpaceGain = 0.25;
  armature.chains.push_back(
      {chainOf(skeleton, "hips", "chest", "spine", SolverKind::kDampedLeastSquares), 0});
  armature.chains.push_back(
      {chainOf(skeleton, "leftShoulder", "leftHand", "leftArm", SolverKind::kHybrid), 1});
  armature.chains.push_back(
      {chainOf(skeleton, "rightArm", "rightHand", "rightArm", SolverKind::kTwoBone), 1});
  IkChain& left = armature.chains[1].chain;
  left.weight = 0.5f;
  EXPECT_TRUE(setSolverParameter(left.settings, "damping", "0.2").ok());
  EXPECT_TRUE(setSolverParameter(left.settings, "hybridFirst", "ccd-forward").ok());
  EXPECT_TRUE(setSolverParameter(left.settings, "adaptiveDamping", "true").ok());
  EXPECT_TRUE(setSolverParameter(armature.chains[2].chain.settings, "poleVector", "0,0.5,1").ok());
  JointConstraint elbow;
  elbow.joint = skeleton.findJoint("leftForeArm");
  elbow.kind = ConstraintKind::kHinge;
  elbow.axis = Vec3::UnitY();
  elbow.minAngle = -2.5f;
  elbow.maxAngle = 0.0f;
  JointConstraint cone;
  cone.joint = skeleton.findJoint("leftArm");
  cone.coneAngle = std::numbers::pi_v<float> / 3;
  JointConstraint twist;
  twist.joint = skeleton.findJoint("leftArm");
  twist.kind = ConstraintKind::kTwist;
  twist.minAngle = -0.5f;
  twist.maxAngle = 0.5f;
  left.constraints = {elbow, cone, twist};
  armature.order = {0, 2, 1};
  return armature;
}

std::string withBody(const std::string& chains, const std::string& extra = "") {
  return R"({"rigforge": "ik-armature", "version": 1, )" + extra + R"("chains": )" + chains + "}";
}

TEST(ArmatureFile, RoundTripKeepsEverything) {
  const Skeleton skeleton = multiTestSkeleton();
  const IkArmature original = sampleArmature(skeleton);
  Result<std::string> text = armatureToText(original, skeleton);
  ASSERT_TRUE(text.ok()) << text.error().toString();
  Result<ArmatureFile> loaded = parseArmature(*text, "sample.json", skeleton);
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  EXPECT_TRUE(loaded->warnings.empty());
  const IkArmature& back = loaded->armature;
  EXPECT_EQ(back.name, original.name);
  EXPECT_EQ(back.mode, ArmatureMode::kPriority);
  EXPECT_EQ(back.settings.passes, 6);
  EXPECT_DOUBLE_EQ(back.settings.nullSpaceGain, 0.25);
  EXPECT_EQ(back.order, original.order);
  ASSERT_EQ(back.chains.size(), 3u);
  for (size_t c = 0; c < 3; ++c) {
    const IkChain& a = original.chains[c].chain;
    const IkChain& b = back.chains[c].chain;
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.joints, b.joints);
    EXPECT_EQ(a.solver, b.solver);
    EXPECT_EQ(a.weight, b.weight);
    EXPECT_EQ(original.chains[c].priority, back.chains[c].priority);
    for (const SolverParameterInfo& info : solverParameters()) {
      EXPECT_EQ(getSolverParameter(a.settings, info.name), getSolverParameter(b.settings, info.name))
          << a.name << " " << info.name;
    }
    ASSERT_EQ(a.constraints.size(), b.constraints.size());
    for (size_t k = 0; k < a.constraints.size(); ++k) {
      EXPECT_EQ(a.constraints[k].joint, b.constraints[k].joint);
      EXPECT_EQ(a.constraints[k].kind, b.constraints[k].kind);
      EXPECT_TRUE(a.constraints[k].axis.isApprox(b.constraints[k].axis) || a.constraints[k].axis.isZero());
      EXPECT_NEAR(a.constraints[k].coneAngle, b.constraints[k].coneAngle, 1e-6);
      EXPECT_NEAR(a.constraints[k].minAngle, b.constraints[k].minAngle, 1e-6);
      EXPECT_NEAR(a.constraints[k].maxAngle, b.constraints[k].maxAngle, 1e-6);
    }
  }
  Result<std::string> again = armatureToText(back, skeleton);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, *text);
  // Names and degrees in the file, not indices and radians.
  EXPECT_NE(text->find("\"leftForeArm\""), std::string::npos);
  EXPECT_NE(text->find("\"cone\": 60"), std::string::npos) << *text;
}

TEST(ArmatureFile, SaveAndLoadThroughAFile) {
  const Skeleton skeleton = multiTestSkeleton();
  const std::string path = testing::outputDir("armature_file") + "/upper.json";
  ASSERT_TRUE(saveArmature(sampleArmature(skeleton), path, skeleton).ok());
  Result<ArmatureFile> loaded = loadArmature(path, skeleton);
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  EXPECT_EQ(loaded->armature.chains.size(), 3u);
  Result<ArmatureFile> missing = loadArmature(path + ".missing", skeleton);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
}

void expectError(const std::string& text, const std::string& location, const std::string& fragment) {
  const Skeleton skeleton = multiTestSkeleton();
  Result<ArmatureFile> loaded = parseArmature(text, "arm.json", skeleton);
  ASSERT_FALSE(loaded.ok()) << text;
  EXPECT_EQ(loaded.error().file, "arm.json");
  EXPECT_EQ(loaded.error().location, location) << loaded.error().toString();
  EXPECT_NE(loaded.error().message.find(fragment), std::string::npos) << loaded.error().toString();
}

TEST(ArmatureFile, BadValuesNameTheirKeyPath) {
  const std::string good = R"({"name": "a", "root": "leftArm", "effector": "leftHand"})";
  expectError(withBody("[" + good + R"(, {"name": "b", "root": "rightArm", "effector": "rightHand",
                       "solver": "fabrk"}])"),
              "/chains/1/solver", R"(found "fabrk")");
  expectError(withBody(R"([{"root": "leftArmm", "effector": "leftHand"}])"), "/chains/0/root", "leftArmm");
  expectError(withBody(R"([{"root": "rightArm", "effector": "leftHand"}])"), "/chains/0/effector", "below");
  expectError(withBody(R"([{"root": "leftArm", "effector": "leftHand", "weight": -1}])"), "/chains/0/weight",
              "weight");
  expectError(withBody(R"([{"root": "leftArm", "effector": "leftHand", "parameters": {"damping": "lots"}}])"),
              "/chains/0/parameters/damping", "lots");
  expectError(withBody(R"([{"root": "leftArm", "effector": "leftHand", "parameters": {"dampin": 1}}])"),
              "/chains/0/parameters/dampin", "");
  expectError(withBody(R"([{"root": "leftArm", "effector": "leftHand", "constraints": [
                            {"joint": "rightArm", "kind": "hinge", "axis": [1, 0, 0]}]}])"),
              "/chains/0/constraints/0/joint", "rightArm");
  expectError(withBody(R"([{"root": "leftArm", "effector": "leftHand", "constraints": [
                            {"joint": "leftArm", "kind": "cone"}]}])"),
              "/chains/0/constraints/0/kind", "ball-socket");
  expectError(withBody(R"([{"root": "leftArm", "effector": "leftHand", "constraints": [
                            {"joint": "leftArm", "kind": "ball-socket", "cone": 200}]}])"),
              "/chains/0/constraints/0/cone", "cone");
  expectError(withBody("[" + good + "]", R"("mode": "fabrik", )"), "/mode", "multi-fabrik");
  expectError(withBody("[" + good + "]", R"("order": ["a", "z"], )"), "/order/1", "\"z\"");
  expectError(withBody("[" + good + "]", R"("settings": {"passes": 0}, )"), "/settings/passes", "passes");
  expectError(withBody("[" + good + ", " + good + "]"), "/chains/1/name", "unique");
  expectError(withBody(R"({"root": "leftArm"})"), "/chains", "array");
  expectError(R"({"rigforge": "ik-armature", "version": 2, "chains": []})", "/version", "version");
  expectError(R"({"rigforge": "chain-map", "version": 1, "chains": []})", "/rigforge", "ik-armature");
}

TEST(ArmatureFile, UnknownKeysAreWarnedWithTheirPath) {
  const Skeleton skeleton = multiTestSkeleton();
  const std::string text = withBody(R"([{"root": "leftArm", "effector": "leftHand", "colour": "red",
      "constraints": [{"joint": "leftForeArm", "kind": "twist", "min": -30, "max": 30, "hard": true}]}])",
                                    R"("author": "me", "settings": {"pases": 3}, )");
  Result<ArmatureFile> loaded = parseArmature(text, "arm.json", skeleton);
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const std::vector<std::string>& warnings = loaded->warnings;
  ASSERT_EQ(warnings.size(), 4u);
  const auto has = [&](const std::string& path) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.rfind(path + ":", 0) == 0; });
  };
  EXPECT_TRUE(has("/author"));
  EXPECT_TRUE(has("/settings/pases"));
  EXPECT_TRUE(has("/chains/0/colour"));
  EXPECT_TRUE(has("/chains/0/constraints/0/hard"));
  const JointConstraint& twist = loaded->armature.chains[0].chain.constraints.at(0);
  EXPECT_NEAR(twist.minAngle, -std::numbers::pi / 6, 1e-6);
  EXPECT_EQ(loaded->armature.chains[0].chain.name, "leftArm:leftHand");
  EXPECT_EQ(loaded->armature.mode, ArmatureMode::kSequential);
}

}  // namespace
}  // namespace rigforge
