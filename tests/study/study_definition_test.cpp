#include "rigforge/study/study_definition.hpp"

#include <gtest/gtest.h>

#include "support/test_paths.hpp"

namespace rigforge {
namespace {

StudyPaths modelPaths() {
  StudyPaths paths;
  paths.models = testing::modelPath("");
  paths.study = testing::sourcePath("data/studies");
  return paths;
}

Result<StudyDefinition> parse(const std::string& text) { return parseStudy(text, "t.json", modelPaths()); }

const char* kRetargetStudy = R"({
  "rigforge": "study", "version": 1, "name": "solvers", "kind": "retarget",
  "inputs": {"motions": ["{models}/BVH/01_0*.bvh", {"file": "{models}/X/Testwuson.X", "clip": "Wuson_Run"}],
             "characters": ["{models}/X/BCN_Epileptic.X", {"rig": "{models}/BLEND/HUMAN.blend"}]},
  "methods": [
    {"name": "default"},
    {"name": "dls legs", "retarget": {"ik": {"solver": "dls", "settings": {"damping": 0.2},
                                             "byKind": {"spine": {"solver": "fabrik", "settings": {"maxStepAngle": 0.1}}}},
                                      "indexing": "nearest", "contacts": {"enabled": false}},
     "targetPose": "rest"},
    {"name": "tool", "command": ["python3", "{study}/tool.py", "{source}", "{target}", "{output}"], "timeoutSeconds": 30}
  ],
  "report": {"primaryMetric": "footSlidingCm"}
})";

TEST(StudyDefinition, ReadsInputsGlobsAndEveryKindOfMethod) {
  Result<StudyDefinition> study = parse(kRetargetStudy);
  ASSERT_TRUE(study.ok()) << study.error().toString();
  EXPECT_EQ(study->name, "solvers");
  EXPECT_EQ(study->kind, StudyKind::kRetarget);
  ASSERT_EQ(study->motions.size(), 3u);  // 01_01, 01_03 in name order, then the named clip
  EXPECT_EQ(study->motions[0].name, "01_01");
  EXPECT_EQ(study->motions[1].name, "01_03");
  EXPECT_EQ(study->motions[2].name, "Testwuson [Wuson_Run]");
  ASSERT_EQ(study->characters.size(), 2u);
  EXPECT_FALSE(study->characters[0].rig);
  EXPECT_TRUE(study->characters[1].rig);
  EXPECT_EQ(study->characters[1].name, "HUMAN (rigged)");
  ASSERT_EQ(study->methods.size(), 3u);
  const StudyMethod& dls = study->methods[1];
  ASSERT_TRUE(dls.retarget.ik.solver.has_value());
  EXPECT_EQ(*dls.retarget.ik.solver, SolverKind::kDampedLeastSquares);
  EXPECT_DOUBLE_EQ(dls.retarget.ik.settings.damping, 0.2);
  ASSERT_EQ(dls.retarget.ik.byKind.size(), 1u);
  EXPECT_EQ(dls.retarget.ik.byKind[0].kind, LimbKind::kSpine);
  ASSERT_TRUE(dls.retarget.ik.byKind[0].settings.has_value());
  EXPECT_DOUBLE_EQ(dls.retarget.ik.byKind[0].settings->maxStepAngle, 0.1);
  EXPECT_DOUBLE_EQ(dls.retarget.ik.byKind[0].settings->damping, 0.2);  // over the cleanup's own settings
  EXPECT_EQ(dls.retarget.indexing, JointIndexing::kNearest);
  EXPECT_FALSE(dls.retarget.contacts.enabled);
  EXPECT_EQ(dls.targetPose.rule, ReferencePoseRule::kRest);
  EXPECT_NE(study->methods[0].canonical, dls.canonical);
  ASSERT_TRUE(study->methods[2].command.has_value());
  EXPECT_EQ(study->methods[2].command->arguments.size(), 5u);
  EXPECT_DOUBLE_EQ(study->methods[2].command->timeoutSeconds, 30.0);
  EXPECT_EQ(study->primaryMetric, "footSlidingCm");
}

TEST(StudyDefinition, ReadsRigStudies) {
  Result<StudyDefinition> study = parse(R"({"rigforge": "study", "version": 1, "kind": "rig",
    "inputs": {"meshes": [{"synthetic": {"seeds": [3, 4]}}, {"file": "{models}/X/BCN_Epileptic.X"},
                          {"file": "{models}/BLEND/HUMAN.blend", "reference": "none"}], "skinFrames": 6},
    "methods": [{"name": "heat 8", "rig": {"weights": "heat", "influences": 8}}, {"name": "nearest", "rig": {"weights": "nearest"}}]})");
  ASSERT_TRUE(study.ok()) << study.error().toString();
  ASSERT_EQ(study->meshes.size(), 4u);
  EXPECT_EQ(study->meshes[1].name, "seed 4");
  EXPECT_EQ(study->meshes[2].source, StudyMesh::Source::kOwnRig);
  EXPECT_EQ(study->meshes[3].source, StudyMesh::Source::kStatic);
  EXPECT_EQ(study->skinFrames, 6);
  EXPECT_EQ(study->methods[0].influences, 8);
  EXPECT_EQ(study->methods[1].weights, WeightsMethod::kNearest);
  EXPECT_EQ(study->name, "t");  // the file's stem when the study has no name
}

// Each mistake is reported with the JSON path of the key at fault.
TEST(StudyDefinition, MistakesNameTheirKey) {
  const std::string head = R"({"rigforge": "study", "version": 1, "kind": "retarget", )";
  const std::string inputs =
      R"("inputs": {"motions": ["{models}/BVH/01_01.bvh"], "characters": ["{models}/X/BCN_Epileptic.X"]}, )";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + inputs + R"("methods": [{"name": "a", "retarget": {"ik": {"solver": "newton"}}}]})",
       "/methods/0/retarget/ik/solver"},
      {head + inputs + R"("methods": [{"name": "a", "retarget": {"ik": {"settings": {"dampingg": 1}}}}]})",
       "/methods/0/retarget/ik/settings/dampingg"},
      {head + inputs + R"("methods": [{"name": "a", "retarget": {"limbscale": 1}}]})",
       "/methods/0/retarget/limbscale"},
      {head + inputs + R"("methods": [{"name": "a"}, {"name": "a"}]})", "/methods/1/name"},
      {head + inputs + R"("methods": [{"name": "a", "command": []}]})", "/methods/0/command"},
      {head + inputs + R"("methods": [{"name": "a", "targetPose": "sideways"}]})", "/methods/0/targetPose"},
      {head + inputs + R"("methods": []})", "/methods"},
      {head + inputs + R"("methods": [{"name": "a"}], "extra": 1})", "/extra"},
      {head +
           R"("inputs": {"motions": ["{models}/BVH/none*.bvh"], "characters": []}, "methods": [{"name": "a"}]})",
       "/inputs/motions/0"},
      {head +
           R"("inputs": {"motions": ["{models}/BVH/01_01.bvh"], "characters": []}, "methods": [{"name": "a"}]})",
       "/inputs/motions"},
      {R"({"rigforge": "study", "version": 1, "kind": "rig", "inputs": {"meshes": [{"synthetic": {"seeds": [-1]}}]}, "methods": [{"name": "a"}]})",
       "/inputs/meshes/0/synthetic/seeds"},
      {R"({"rigforge": "study", "version": 1, "kind": "rig", "inputs": {"meshes": [{"synthetic": {"seeds": [1]}}]}, "methods": [{"name": "a", "rig": {"influences": 6}}]})",
       "/methods/0/rig/influences"},
      {R"({"rigforge": "study", "version": 1, "kind": "pose", "inputs": {}, "methods": [{"name": "a"}]})",
       "/kind"},
  };
  for (const auto& [text, location] : cases) {
    Result<StudyDefinition> study = parse(text);
    ASSERT_FALSE(study.ok()) << text;
    EXPECT_EQ(study.error().location, location) << study.error().toString();
    EXPECT_EQ(study.error().file, "t.json");
  }
  Result<StudyDefinition> newer = parse(R"({"rigforge": "study", "version": 2})");
  ASSERT_FALSE(newer.ok());
  EXPECT_NE(newer.error().message.find("version"), std::string::npos) << newer.error().toString();
}

}  // namespace
}  // namespace rigforge
