#include "rigforge/editor/viewport_scene.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "document_fixtures.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/file_actions.hpp"
#include "rigforge/editor/history.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/test_paths.hpp"

namespace rigforge::editor {
namespace {

struct ViewportFixture {
  Document document;
  History history;
  CharacterId first = kNoCharacter;
  CharacterId second = kNoCharacter;

  ViewportFixture() {
    auto addFirst = std::make_unique<AddCharacter>(testing::humanoidCharacter("left"));
    AddCharacter& a = *addFirst;
    EXPECT_TRUE(history.execute(document, std::move(addFirst)));
    first = a.id();
    DocumentCharacter right = testing::humanoidCharacter("right");
    right.placement = Vec3(2.0f, 0.0f, 0.0f);
    auto addSecond = std::make_unique<AddCharacter>(std::move(right));
    AddCharacter& b = *addSecond;
    EXPECT_TRUE(history.execute(document, std::move(addSecond)));
    second = b.id();
  }
};

TEST(ViewportScene, PlacesEachCharacterAndKeepsItsJointsForPicking) {
  ViewportFixture fixture;
  ViewportScene viewport;
  ASSERT_TRUE(viewport.update(fixture.document, 0.0f, {}));
  ASSERT_EQ(viewport.characters().size(), 2u);
  const Skeleton& skeleton = fixture.document.find(fixture.first)->character.skeletons[0];
  const std::vector<Vec3> rest = computeJointPositions(skeleton, Pose::rest(skeleton));
  const PosedCharacter& right = *viewport.find(fixture.second);
  for (size_t j = 0; j < rest.size(); ++j)
    EXPECT_TRUE(right.joints[j].isApprox(rest[j] + Vec3(2.0f, 0.0f, 0.0f), 1e-5f));
  EXPECT_EQ(viewport.scene().skeletons.size(), 2u);
}

TEST(ViewportScene, APickRayThroughAJointFindsItInTheRightCharacter) {
  ViewportFixture fixture;
  ViewportScene viewport;
  ASSERT_TRUE(viewport.update(fixture.document, 0.0f, {}));
  const PosedCharacter& right = *viewport.find(fixture.second);
  const int head = fixture.document.find(fixture.second)->character.skeletons[0].findJoint("mixamorig:Head");
  ASSERT_GE(head, 0);
  const Ray ray{right.joints[head] + Vec3(0.0f, 0.0f, 3.0f), -Vec3::UnitZ()};
  const JointPick pick = viewport.pickJoint(ray);
  ASSERT_TRUE(pick.hit());
  EXPECT_EQ(pick.character, fixture.second);
  EXPECT_EQ(pick.joint, head);
  EXPECT_NEAR(pick.distance, 3.0f, 0.1f);
  // Hidden characters are neither drawn nor picked.
  ASSERT_TRUE(
      fixture.history.execute(fixture.document, std::make_unique<SetVisibility>(fixture.second, false)));
  ASSERT_TRUE(viewport.update(fixture.document, 0.0f, {}));
  EXPECT_EQ(viewport.characters().size(), 1u);
  EXPECT_NE(viewport.pickJoint(ray).character, fixture.second);
}

TEST(ViewportScene, DrawsTheSelectionHoverAndRoleBoxes) {
  ViewportFixture fixture;
  const int hand =
      fixture.document.find(fixture.first)->character.skeletons[0].findJoint("mixamorig:LeftHand");
  ASSERT_TRUE(
      fixture.history.execute(fixture.document, std::make_unique<Select>(Selection{fixture.first, hand})));
  ViewportScene viewport;
  ViewportHighlights highlights;
  highlights.hover = Selection{fixture.second, 0};
  ASSERT_TRUE(viewport.update(fixture.document, 0.0f, highlights));
  const Scene& scene = viewport.scene();
  ASSERT_EQ(scene.markers.size(), 2u);
  const PosedCharacter& left = *viewport.find(fixture.first);
  const PosedCharacter& right = *viewport.find(fixture.second);
  bool selectionMarked = false;
  bool hoverMarked = false;
  for (const SceneMarker& marker : scene.markers) {
    selectionMarked = selectionMarked || marker.position.isApprox(left.joints[hand]);
    hoverMarked = hoverMarked || marker.position.isApprox(right.joints[0]);
  }
  EXPECT_TRUE(selectionMarked);
  EXPECT_TRUE(hoverMarked);
  // Two boxes of 12 edges, the primary's drawn wider than the secondary's.
  ASSERT_EQ(scene.lines.size(), 2u);
  EXPECT_EQ(scene.lines[0].segments.size(), 24u);
  EXPECT_GT(scene.lines[0].width, scene.lines[1].width);
}

TEST(ViewportScene, AnEditIsSeenAtTheNextUpdate) {
  ViewportFixture fixture;
  ViewportScene viewport;
  ASSERT_TRUE(viewport.update(fixture.document, 0.0f, {}));
  const Vec3 before = viewport.find(fixture.first)->joints[0];
  Transform moved = fixture.document.find(fixture.first)->character.skeletons[0].restPose[0];
  moved.translation += Vec3(0.0f, 0.25f, 0.0f);
  ASSERT_TRUE(
      fixture.history.execute(fixture.document, std::make_unique<SetJointRest>(fixture.first, 0, moved)));
  ASSERT_TRUE(viewport.update(fixture.document, 0.0f, {}));
  EXPECT_NEAR(viewport.find(fixture.first)->joints[0].y() - before.y(), 0.25f, 1e-5f);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  ASSERT_TRUE(viewport.update(fixture.document, 0.0f, {}));
  EXPECT_TRUE(viewport.find(fixture.first)->joints[0].isApprox(before));
}

}  // namespace
}  // namespace rigforge::editor

namespace rigforge::editor {
namespace {

TEST(ViewportScene, AClickOnTheSkinPicksTheJointMovingItMost) {
  Document document;
  History history;
  MessageLog log;
  Result<CharacterId> bcn =
      openCharacterFile(document, history, log, rigforge::testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(bcn) << bcn.error().toString();
  ViewportScene viewport;
  ASSERT_TRUE(viewport.update(document, 0.0f, {}));
  const Skeleton& skeleton = document.find(*bcn)->character.skeletons[0];
  const PosedCharacter& posed = *viewport.find(*bcn);
  // From the front, level with the left knee, a little beside the joint (off its pick sphere, on the leg).
  const Vec3 knee = posed.joints[skeleton.findJoint("B_Knee_Left")];
  const Ray ray{knee + Vec3(0.0f, 0.06f, 2.0f), -Vec3::UnitZ()};
  EXPECT_FALSE(viewport.pickJoint(ray).hit());
  const MeshPick pick = viewport.pickMesh(ray);
  ASSERT_TRUE(pick.hit());
  EXPECT_EQ(pick.character, *bcn);
  ASSERT_GE(pick.joint, 0);
  const std::string& name = skeleton.jointNames[pick.joint];
  EXPECT_TRUE(name == "B_Knee_Left" || name == "B_Hip_Left") << name;
  EXPECT_LT(pick.distance, 2.0f);
  // Empty space misses; a second pick after the pose changes refits and still hits.
  EXPECT_FALSE(viewport.pickMesh(Ray{Vec3(0.0f, 10.0f, 2.0f), -Vec3::UnitZ()}).hit());
  ASSERT_TRUE(viewport.update(document, 0.5f, {}));
  EXPECT_TRUE(
      viewport
          .pickMesh(Ray{viewport.find(*bcn)->joints[skeleton.findJoint("B_Spine2")] + Vec3(0.0f, 0.0f, 2.0f),
                        -Vec3::UnitZ()})
          .hit());
}

TEST(ViewportScene, TheSelectedJointsWeightsColourItsMeshes) {
  Document document;
  History history;
  MessageLog log;
  Result<CharacterId> bcn =
      openCharacterFile(document, history, log, rigforge::testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(bcn);
  const int knee = document.find(*bcn)->character.skeletons[0].findJoint("B_Knee_Left");
  ASSERT_TRUE(history.execute(document, std::make_unique<Select>(Selection{*bcn, knee})));
  ViewportScene viewport;
  ASSERT_TRUE(viewport.update(document, 0.0f, {}));
  const Vec4 plain = viewport.scene().meshes[0].colors[0];
  ViewportHighlights heat;
  heat.weightsOfSelection = true;
  ASSERT_TRUE(viewport.update(document, 0.0f, heat));
  // Some vertex of some mesh is coloured differently from the material colour (the heat map's red end).
  bool coloured = false;
  for (const SceneMesh& mesh : viewport.scene().meshes) {
    for (const Vec4& color : mesh.colors) coloured = coloured || (color - plain).norm() > 0.3f;
  }
  EXPECT_TRUE(coloured);
}

}  // namespace
}  // namespace rigforge::editor
