#include "rigforge/editor/history.hpp"

#include <gtest/gtest.h>

#include "document_fixtures.hpp"
#include "rigforge/editor/document_commands.hpp"

namespace rigforge::editor {
namespace {

Transform movedBy(const Transform& local, float dx) {
  Transform moved = local;
  moved.translation.x() += dx;
  return moved;
}

TEST(History, UndoAndRedoWalkTheEditsBackAndForth) {
  Document document;
  History history;
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("a"))).ok());
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("b"))).ok());
  ASSERT_EQ(document.characters.size(), 2u);
  EXPECT_EQ(history.undoLabel(), "Open b");
  ASSERT_TRUE(history.undo(document));
  EXPECT_EQ(document.characters.size(), 1u);
  EXPECT_EQ(document.secondary, kNoCharacter);
  EXPECT_EQ(history.redoLabel(), "Open b");
  ASSERT_TRUE(history.redo(document));
  ASSERT_EQ(document.characters.size(), 2u);
  EXPECT_EQ(document.characters[1].id, 2u);  // the same id as before the undo
  EXPECT_EQ(document.secondary, 2u);
  EXPECT_TRUE(document.validate().ok()) << document.validate().error().toString();
  ASSERT_TRUE(history.undo(document) && history.undo(document));
  EXPECT_TRUE(document.characters.empty());
  EXPECT_FALSE(history.undo(document));
  EXPECT_EQ(document.nextId, 1u);
}

TEST(History, ANewEditDropsWhatWasUndone) {
  Document document;
  History history;
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("a"))).ok());
  ASSERT_TRUE(history.execute(document, std::make_unique<SetVisibility>(1, false)).ok());
  ASSERT_TRUE(history.undo(document));
  EXPECT_TRUE(document.characters[0].visible);
  ASSERT_TRUE(history.execute(document, std::make_unique<ShowClip>(1, -1)).ok());
  EXPECT_FALSE(history.canRedo());
  EXPECT_FALSE(history.redo(document));
  EXPECT_TRUE(document.characters[0].visible);
}

TEST(History, AFailedEditChangesNothingAndIsNotKept) {
  Document document;
  History history;
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("a"))).ok());
  const Selection before = document.selection;
  const Status failed = history.execute(document, std::make_unique<Select>(Selection{1, 999}));
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message.find("found 999"), std::string::npos) << failed.error().toString();
  EXPECT_EQ(document.selection, before);
  EXPECT_EQ(history.undoCount(), 1u);
  EXPECT_FALSE(history.execute(document, std::make_unique<SetVisibility>(7, false)).ok());
  EXPECT_FALSE(history.execute(document, nullptr).ok());
  EXPECT_EQ(history.undoCount(), 1u);
}

TEST(History, ADragIsOneUndoStep) {
  Document document;
  History history;
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("a"))).ok());
  const int joint = document.characters[0].character.skeletons[0].findJoint("mixamorig:LeftFoot");
  ASSERT_GE(joint, 0);
  const Transform rest = document.characters[0].character.skeletons[0].restPose[static_cast<size_t>(joint)];
  for (int step = 1; step <= 10; ++step)
    ASSERT_TRUE(
        history.execute(document, std::make_unique<SetJointRest>(1, joint, movedBy(rest, 0.01f * step)))
            .ok());
  EXPECT_EQ(history.undoCount(), 2u);
  EXPECT_EQ(history.undoLabel(), "Move mixamorig:LeftFoot");
  const Skeleton& skeleton = document.characters[0].character.skeletons[0];
  EXPECT_NEAR(skeleton.restPose[static_cast<size_t>(joint)].translation.x(), rest.translation.x() + 0.1f,
              1e-6f);
  ASSERT_TRUE(history.undo(document));
  EXPECT_EQ(skeleton.restPose[static_cast<size_t>(joint)].translation, rest.translation);
  // Moving another joint is another step.
  ASSERT_TRUE(history.execute(document, std::make_unique<SetJointRest>(1, joint, movedBy(rest, 0.1f))).ok());
  ASSERT_TRUE(
      history.execute(document, std::make_unique<SetJointRest>(1, joint - 1, movedBy(rest, 0.1f))).ok());
  EXPECT_EQ(history.undoCount(), 3u);
  Transform broken = rest;
  broken.translation.x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(history.execute(document, std::make_unique<SetJointRest>(1, joint, broken)).ok());
}

TEST(History, KeepsAtMostItsLimit) {
  Document document;
  History history(3);
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("a"))).ok());
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(history.execute(document, std::make_unique<SetVisibility>(1, i % 2 == 0)).ok());
  EXPECT_EQ(history.undoCount(), 3u);
  int undone = 0;
  while (history.undo(document)) ++undone;
  EXPECT_EQ(undone, 3);
  EXPECT_EQ(document.characters.size(), 1u);  // the opening fell off the end of the history
}

TEST(History, KnowsWhetherTheDocumentDiffersFromTheSavedOne) {
  Document document;
  History history;
  EXPECT_FALSE(history.modified());
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("a"))).ok());
  EXPECT_TRUE(history.modified());
  history.markSaved();
  EXPECT_FALSE(history.modified());
  ASSERT_TRUE(history.execute(document, std::make_unique<SetVisibility>(1, false)).ok());
  EXPECT_TRUE(history.modified());
  ASSERT_TRUE(history.undo(document));
  EXPECT_FALSE(history.modified());
  ASSERT_TRUE(history.undo(document));
  EXPECT_TRUE(history.modified());
  ASSERT_TRUE(history.redo(document));
  EXPECT_FALSE(history.modified());
  // Undo past the save, then edit: the saved state cannot come back.
  ASSERT_TRUE(history.undo(document));
  ASSERT_TRUE(
      history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter("b"))).ok());
  ASSERT_TRUE(history.undo(document));
  EXPECT_TRUE(history.modified());
  // A drag folded into the step that was saved is a change too.
  Document other;
  History drags;
  ASSERT_TRUE(drags.execute(other, std::make_unique<AddCharacter>(testing::humanoidCharacter("c"))).ok());
  const Transform rest = other.characters[0].character.skeletons[0].restPose[3];
  ASSERT_TRUE(drags.execute(other, std::make_unique<SetJointRest>(1, 3, movedBy(rest, 0.1f))).ok());
  drags.markSaved();
  ASSERT_TRUE(drags.execute(other, std::make_unique<SetJointRest>(1, 3, movedBy(rest, 0.2f))).ok());
  EXPECT_TRUE(drags.modified());
}

}  // namespace
}  // namespace rigforge::editor
