#include "rigforge/editor/document_commands.hpp"

#include <gtest/gtest.h>

#include "document_fixtures.hpp"
#include "rigforge/editor/history.hpp"

namespace rigforge::editor {
namespace {

Document threeOpen(History& history) {
  Document document;
  for (const char* name : {"a", "b", "c"}) {
    EXPECT_TRUE(
        history.execute(document, std::make_unique<AddCharacter>(testing::humanoidCharacter(name, 2))).ok());
  }
  return document;
}

TEST(DocumentCommands, TheFirstTwoOpenedAreSourceAndTarget) {
  History history;
  Document document = threeOpen(history);
  EXPECT_EQ(document.primary, 1u);
  EXPECT_EQ(document.secondary, 2u);
  EXPECT_EQ(document.selection, (Selection{3, -1}));
  EXPECT_TRUE(document.validate().ok());
}

TEST(DocumentCommands, ClosingAndUndoingPutsEverythingBack) {
  History history;
  Document document = threeOpen(history);
  ASSERT_TRUE(history.execute(document, std::make_unique<Select>(Selection{2, 5})).ok());
  ASSERT_TRUE(history.execute(document, std::make_unique<RemoveCharacter>(2)).ok());
  EXPECT_EQ(document.characters.size(), 2u);
  EXPECT_TRUE(document.selection.empty());
  EXPECT_EQ(document.secondary, kNoCharacter);
  EXPECT_TRUE(document.validate().ok()) << document.validate().error().toString();
  ASSERT_TRUE(history.undo(document));
  ASSERT_EQ(document.characters.size(), 3u);
  EXPECT_EQ(document.characters[1].id, 2u);
  EXPECT_EQ(document.characters[1].character.name, "b");
  EXPECT_EQ(document.selection, (Selection{2, 5}));
  EXPECT_EQ(document.secondary, 2u);
  EXPECT_FALSE(history.execute(document, std::make_unique<RemoveCharacter>(9)).ok());
}

TEST(DocumentCommands, RolesSwapWhenTheOtherHolderTakesThem) {
  History history;
  Document document = threeOpen(history);
  ASSERT_TRUE(history.execute(document, std::make_unique<SetRole>(2, CharacterRole::kPrimary)).ok());
  EXPECT_EQ(document.primary, 2u);
  EXPECT_EQ(document.secondary, 1u);
  ASSERT_TRUE(history.execute(document, std::make_unique<SetRole>(3, CharacterRole::kSecondary)).ok());
  EXPECT_EQ(document.primary, 2u);
  EXPECT_EQ(document.secondary, 3u);
  ASSERT_TRUE(history.undo(document) && history.undo(document));
  EXPECT_EQ(document.primary, 1u);
  EXPECT_EQ(document.secondary, 2u);
}

TEST(DocumentCommands, SelectionsFoldIntoOneStepAndCheckWhatTheyName) {
  History history;
  Document document = threeOpen(history);
  const size_t steps = history.undoCount();
  for (int joint = 0; joint < 4; ++joint)
    ASSERT_TRUE(history.execute(document, std::make_unique<Select>(Selection{1, joint})).ok());
  EXPECT_EQ(history.undoCount(), steps + 1);
  EXPECT_EQ(document.selection, (Selection{1, 3}));
  ASSERT_TRUE(history.undo(document));
  EXPECT_EQ(document.selection, (Selection{3, -1}));
  EXPECT_FALSE(history.execute(document, std::make_unique<Select>(Selection{8, -1})).ok());
  EXPECT_FALSE(history.execute(document, std::make_unique<Select>(Selection{kNoCharacter, 2})).ok());
  ASSERT_TRUE(history.execute(document, std::make_unique<Select>(Selection{})).ok());
  EXPECT_TRUE(document.selection.empty());
}

TEST(DocumentCommands, ClipsAndVisibilityAreCheckedAndUndone) {
  History history;
  Document document = threeOpen(history);
  ASSERT_TRUE(history.execute(document, std::make_unique<ShowClip>(1, 1)).ok());
  EXPECT_EQ(document.characters[0].clip, 1);
  EXPECT_FALSE(history.execute(document, std::make_unique<ShowClip>(1, 2)).ok());
  ASSERT_TRUE(history.execute(document, std::make_unique<SetVisibility>(1, false)).ok());
  EXPECT_FALSE(document.characters[0].visible);
  ASSERT_TRUE(history.undo(document) && history.undo(document));
  EXPECT_TRUE(document.characters[0].visible);
  EXPECT_EQ(document.characters[0].clip, -1);
}

TEST(Document, ValidateNamesBrokenInvariants) {
  History history;
  Document document = threeOpen(history);
  Document dangling = document;
  dangling.selection = Selection{7, -1};
  EXPECT_NE(dangling.validate().error().message.find("character 7"), std::string::npos);
  Document both = document;
  both.secondary = both.primary;
  EXPECT_FALSE(both.validate().ok());
  Document twice = document;
  twice.characters[1].id = twice.characters[0].id;
  EXPECT_NE(twice.validate().error().message.find("unique"), std::string::npos);
  Document clip = document;
  clip.characters[0].clip = 5;
  EXPECT_FALSE(clip.validate().ok());
}

}  // namespace
}  // namespace rigforge::editor
