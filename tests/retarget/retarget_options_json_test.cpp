#include <gtest/gtest.h>

#include "rigforge/retarget/retarget_options_json.hpp"

namespace rigforge {
namespace {

TEST(RetargetOptionsJson, EveryFieldReadsBackToTheSameOptions) {
  RetargetOptions options;
  options.indexing = JointIndexing::kNearest;
  options.root.rootScale = 0.5f;
  options.limbScaleByLabel = {{LimbLabel::kArmL, 0.25f}};
  options.ik.solver = SolverKind::kDampedLeastSquares;
  options.ik.settings.damping = 0.3;
  options.ik.parameters.maxIterations = 7;
  SolverSettings spine;
  spine.maxStepAngle = 0.1;
  options.ik.byKind.push_back({LimbKind::kSpine, SolverKind::kFabrik, spine});
  options.contacts.heightOn = 0.02f;
  options.smoothing.enabled = true;
  options.bake.fps = 30.0f;
  const nlohmann::json written = toJson(options);
  RetargetOptions read;
  const Status status = readRetargetOptions(written, "/retarget", "t.json", read);
  ASSERT_TRUE(status.ok()) << status.error().toString();
  EXPECT_EQ(toJson(read), written);
  EXPECT_EQ(read.indexing, JointIndexing::kNearest);
  ASSERT_EQ(read.ik.byKind.size(), 1u);
  EXPECT_DOUBLE_EQ(read.ik.byKind[0].settings->maxStepAngle, 0.1);
  EXPECT_EQ(read.limbScaleByLabel.front().first, LimbLabel::kArmL);
}

TEST(RetargetOptionsJson, AbsentKeysKeepTheirValueAndMistakesNameTheirPath) {
  RetargetOptions options;
  options.limbScale = 0.5f;
  ASSERT_TRUE(readRetargetOptions(nlohmann::json::object(), "/r", "t.json", options).ok());
  EXPECT_FLOAT_EQ(options.limbScale, 0.5f);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"indexing": "closest"})", "/r/indexing"},
      {R"({"ik": {"byKind": {"wing": {}}}})", "/r/ik/byKind/wing"},
      {R"({"ik": {"byKind": {"leg": {"solverr": "fabrik"}}}})", "/r/ik/byKind/leg/solverr"},
      {R"({"contacts": {"heightOn": "low"}})", "/r/contacts/heightOn"},
      {R"({"limbScaleByLabel": {"wing.L": 1}})", "/r/limbScaleByLabel/wing.L"},
      {R"({"smoothing": []})", "/r/smoothing"},
  };
  for (const auto& [text, location] : cases) {
    RetargetOptions read = options;
    const Status status = readRetargetOptions(nlohmann::json::parse(text), "/r", "t.json", read);
    ASSERT_FALSE(status.ok()) << text;
    EXPECT_EQ(status.error().location, location) << status.error().toString();
    EXPECT_FLOAT_EQ(read.limbScale, 0.5f);  // nothing changes on an error
  }
}

}  // namespace
}  // namespace rigforge
