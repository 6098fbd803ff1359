#include "rigforge/editor/retarget_actions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/file_actions.hpp"
#include "rigforge/editor/retarget_commands.hpp"
#include "support/test_paths.hpp"

namespace rigforge::editor {
namespace {

template <typename Track>
void retargetTestTrim(Track& track) {
  while (!track.times.empty() && track.times.back() > 3.0f) {
    track.times.pop_back();
    track.values.pop_back();
  }
}

struct RetargetFixture {
  Document document;
  History history;
  MessageLog log;

  RetargetFixture() {
    EXPECT_TRUE(openCharacterFile(document, history, log, rigforge::testing::modelPath("BVH/01_03.bvh")));
    EXPECT_TRUE(openCharacterFile(document, history, log, rigforge::testing::modelPath("X/BCN_Epileptic.X")));
    // The first three seconds of the walk are enough (and keep the sanitizer build quick).
    for (JointTracks& tracks : document.characters[0].character.clips[0].tracks) {
      for (auto* track : {&tracks.translation, &tracks.scale}) retargetTestTrim(*track);
      retargetTestTrim(tracks.rotation);
    }
  }
};

const ChainPair* retargetTestPair(const ChainMap& map, LimbLabel label) {
  for (const ChainPair& pair : map.pairs) {
    if (pair.label == label) return &pair;
  }
  return nullptr;
}

TEST(RetargetActions, PairsTheSourceAndTargetLimbsWithScores) {
  RetargetFixture fixture;
  Result<RetargetPairing> pairing = prepareRetargetPairing(fixture.document);
  ASSERT_TRUE(pairing) << pairing.error().toString();
  EXPECT_TRUE(pairing->matches(fixture.document));
  for (LimbLabel label : {LimbLabel::kArmL, LimbLabel::kArmR, LimbLabel::kLegL, LimbLabel::kLegR}) {
    const ChainPair* pair = retargetTestPair(pairing->automatic, label);
    ASSERT_NE(pair, nullptr) << toString(label);
    EXPECT_GT(pair->score, 0.6f) << toString(label);
  }
  // Driving the left leg by the right one scores below the automatic, same-side pair.
  const ChainPair& left = *retargetTestPair(pairing->automatic, LimbLabel::kLegL);
  const ChainPair& right = *retargetTestPair(pairing->automatic, LimbLabel::kLegR);
  const float matched =
      pairScore(*pairing, {left.sourceRoot, left.sourceEffector}, {left.targetRoot, left.targetEffector});
  const float crossed =
      pairScore(*pairing, {right.sourceRoot, right.sourceEffector}, {left.targetRoot, left.targetEffector});
  EXPECT_NEAR(matched, left.score, 1e-5f);
  EXPECT_LT(crossed, matched);
  EXPECT_FLOAT_EQ(pairScore(*pairing, {"nothing", "here"}, {left.targetRoot, left.targetEffector}), -1.0f);
}

TEST(RetargetActions, ARunGivesTheTargetWithTheNewClipAndItsFigures) {
  RetargetFixture fixture;
  Result<RetargetPairing> pairing = prepareRetargetPairing(fixture.document);
  ASSERT_TRUE(pairing) << pairing.error().toString();
  Result<DocumentCharacter> result = runRetarget(retargetRunInput(fixture.document, *pairing).value());
  ASSERT_TRUE(result) << result.error().toString();
  ASSERT_TRUE(result->retargeted.has_value());
  const DocumentCharacter& target = *fixture.document.find(fixture.document.secondary);
  EXPECT_EQ(result->character.meshes.size(), target.character.meshes.size());
  ASSERT_EQ(result->character.clips.size(), 1u);
  EXPECT_EQ(result->clip, 0);
  const AnimationClip& source = fixture.document.find(fixture.document.primary)->character.clips[0];
  EXPECT_NEAR(result->character.clips[0].duration(), source.duration(), 1e-3f);
  EXPECT_EQ(result->retargeted->metrics.frames, source.maxKeyCount());
  EXPECT_LT(result->retargeted->metrics.footErrorMax, 0.001);  // planted feet reach their goals
  EXPECT_EQ(result->retargeted->label, "auto map, two-bone+fabrik, contacts");
  // Opened by the usual command, it is run 1; undo takes the number back.
  ASSERT_TRUE(fixture.history.execute(fixture.document, std::make_unique<AddCharacter>(std::move(*result))));
  EXPECT_EQ(fixture.document.characters.back().retargeted->run, 1);
  EXPECT_EQ(fixture.document.retargetRuns, 1);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  EXPECT_EQ(fixture.document.retargetRuns, 0);
}

TEST(RetargetActions, ADroppedChainKeepsItsRestPoseInTheResult) {
  RetargetFixture fixture;
  Result<RetargetPairing> pairing = prepareRetargetPairing(fixture.document);
  ASSERT_TRUE(pairing) << pairing.error().toString();
  RetargetSetup setup = fixture.document.retarget;
  setup.map = pairing->automatic;
  const ChainPair dropped = *retargetTestPair(*setup.map, LimbLabel::kArmL);
  std::erase_if(setup.map->pairs, [](const ChainPair& pair) { return pair.label == LimbLabel::kArmL; });
  setup.mapOrigin = "edited";
  ASSERT_TRUE(
      fixture.history.execute(fixture.document, std::make_unique<SetRetargetSetup>(setup, "Drop arm.L")));
  Result<DocumentCharacter> result = runRetarget(retargetRunInput(fixture.document, *pairing).value());
  ASSERT_TRUE(result) << result.error().toString();
  EXPECT_EQ(result->retargeted->label.rfind("edited map", 0), 0u) << result->retargeted->label;
  const Skeleton& skeleton = result->character.skeletons[0];
  const int elbow =
      skeleton.findJoint(dropped.targetJoints.size() > 1 ? skeleton.jointNames[dropped.targetJoints[1]]
                                                         : dropped.targetEffector);
  ASSERT_GE(elbow, 0);
  const auto largestTurn = [&](const Character& character) {
    float largest = 0.0f;
    const JointTracks* tracks = character.clips[0].findTracks(elbow);
    for (int k = 0; tracks != nullptr && k < tracks->rotation.keyCount(); ++k) {
      largest =
          std::max(largest, tracks->rotation.keyValue(k).angularDistance(skeleton.restPose[elbow].rotation));
    }
    return largest;
  };
  // The undriven arm stays at rest; driven by the automatic map, the same joint swings.
  EXPECT_LT(largestTurn(result->character), 1e-4f);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  Result<DocumentCharacter> automatic = runRetarget(retargetRunInput(fixture.document, *pairing).value());
  ASSERT_TRUE(automatic) << automatic.error().toString();
  EXPECT_GT(largestTurn(automatic->character), 0.05f);
}

TEST(RetargetActions, ASourceWithoutAClipIsRefusedWithTheReason) {
  RetargetFixture fixture;
  ASSERT_TRUE(
      fixture.history.execute(fixture.document, std::make_unique<ShowClip>(fixture.document.primary, -1)));
  Result<RetargetPairing> pairing = prepareRetargetPairing(fixture.document);
  ASSERT_FALSE(pairing);
  EXPECT_NE(pairing.error().message.find("clip"), std::string::npos) << pairing.error().toString();
}

TEST(RetargetActions, SetupEditsOfOneKindFoldIntoOneUndoStep) {
  Document document;
  History history;
  for (float scale : {0.9f, 0.8f, 0.7f}) {
    RetargetSetup setup = document.retarget;
    setup.limbScale = scale;
    ASSERT_TRUE(history.execute(document, std::make_unique<SetRetargetSetup>(setup, "Limb scale")));
  }
  RetargetSetup other = document.retarget;
  other.contacts = false;
  ASSERT_TRUE(history.execute(document, std::make_unique<SetRetargetSetup>(other, "Foot contacts")));
  EXPECT_EQ(history.undoCount(), 2u);
  ASSERT_TRUE(history.undo(document));
  EXPECT_TRUE(document.retarget.contacts);
  EXPECT_FLOAT_EQ(document.retarget.limbScale, 0.7f);
  ASSERT_TRUE(history.undo(document));
  EXPECT_FLOAT_EQ(document.retarget.limbScale, 1.0f);
}

}  // namespace
}  // namespace rigforge::editor
