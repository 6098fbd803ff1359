#include "rigforge/editor/file_actions.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "rigforge/io/character_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge::editor {
namespace {

TEST(FileActions, OpenedCharactersStandSideBySideWithoutOverlapping) {
  Document document;
  History history;
  MessageLog log;
  const std::string walk = rigforge::testing::modelPath("BVH/01_01.bvh");
  const std::string bcn = rigforge::testing::modelPath("X/BCN_Epileptic.X");
  Result<CharacterId> first = openCharacterFile(document, history, log, walk);
  Result<CharacterId> second = openCharacterFile(document, history, log, bcn);
  ASSERT_TRUE(first) << first.error().toString();
  ASSERT_TRUE(second) << second.error().toString();
  EXPECT_EQ(document.primary, *first);
  EXPECT_EQ(document.secondary, *second);
  const DocumentCharacter& a = *document.find(*first);
  const DocumentCharacter& b = *document.find(*second);
  EXPECT_EQ(a.placement, Vec3::Zero());
  EXPECT_EQ(a.clip, 0);
  const Eigen::AlignedBox3f boxA = restBounds(a.character).translated(a.placement);
  const Eigen::AlignedBox3f boxB = restBounds(b.character).translated(b.placement);
  EXPECT_GT(boxB.min().x(), boxA.max().x());
  EXPECT_LT(boxB.min().x() - boxA.max().x(), 1.0f);  // beside, not far away
  ASSERT_EQ(log.messages().size(), 2u);
  EXPECT_NE(log.messages()[1].text.find("BCN_Epileptic.X"), std::string::npos);
  EXPECT_TRUE(document.validate());
  // Undo closes the second again.
  ASSERT_TRUE(history.undo(document));
  EXPECT_EQ(document.characters.size(), 1u);
}

TEST(FileActions, AFileThatFailsToLoadLeavesTheDocumentAsItWas) {
  Document document;
  History history;
  MessageLog log;
  const std::string broken = rigforge::testing::outputDir("FileActions.Broken") + "/broken.glb";
  std::ofstream(broken) << "glTF but not really";
  const std::uint64_t revision = document.revision;
  Result<CharacterId> opened = openCharacterFile(document, history, log, broken);
  ASSERT_FALSE(opened);
  EXPECT_TRUE(document.characters.empty());
  EXPECT_EQ(document.revision, revision);
  EXPECT_FALSE(history.canUndo());
  ASSERT_EQ(log.errorCount(), 1u);
  EXPECT_NE(log.messages().back().text.find("broken.glb"), std::string::npos);
}

TEST(FileActions, ExportWritesTheCharacterAndLogsIt) {
  Document document;
  History history;
  MessageLog log;
  Result<CharacterId> opened =
      openCharacterFile(document, history, log, rigforge::testing::modelPath("BVH/01_03.bvh"));
  ASSERT_TRUE(opened);
  const std::string out = rigforge::testing::outputDir("FileActions.Export") + "/walk.bvh";
  ASSERT_TRUE(exportCharacterFile(document, *opened, log, out));
  Result<Character> reloaded = loadCharacter(out);
  ASSERT_TRUE(reloaded) << reloaded.error().toString();
  EXPECT_EQ(reloaded->skeletons[0].jointCount(), document.find(*opened)->character.skeletons[0].jointCount());
  EXPECT_FALSE(exportCharacterFile(document, 99, log, out));
  EXPECT_EQ(log.errorCount(), 1u);
}

}  // namespace
}  // namespace rigforge::editor
