#include "rignet_format.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

const char* kRig =
    "joints hips 0 1 0\n"
    "joints spine 0 1.4 0.01\n"
    "joints head 0 1.7 0\r\n"
    "root hips\n"
    "hier hips spine\n"
    "hier spine head\n"
    "skin 0 hips 0.7 spine 0.3\n"
    "skin 2 head 1\n";

TEST(RigNetFormat, ParsesJointsHierarchyAndSparseSkin) {
  Result<ExternalRig> rig = parseRigNetRig(kRig, "a_rig.txt", 3);
  ASSERT_TRUE(rig) << rig.error().toString();
  EXPECT_EQ(rig->jointNames, (std::vector<std::string>{"hips", "spine", "head"}));
  EXPECT_EQ(rig->parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_FLOAT_EQ(rig->positions[1].z(), 0.01f);
  ASSERT_EQ(rig->skin.size(), 3u);
  EXPECT_EQ(rig->skin[0].size(), 2u);
  EXPECT_TRUE(rig->skin[1].empty());
  EXPECT_EQ(rig->skin[2][0].first, 2);
}

TEST(RigNetFormat, FormatsWhatItParses) {
  Result<ExternalRig> rig = parseRigNetRig(kRig, "a_rig.txt", 3);
  ASSERT_TRUE(rig);
  const Result<std::string> text = rigNetRigToText(*rig);
  ASSERT_TRUE(text);
  Result<ExternalRig> again = parseRigNetRig(*text, "again", 3);
  ASSERT_TRUE(again) << again.error().toString();
  EXPECT_EQ(again->jointNames, rig->jointNames);
  EXPECT_EQ(again->parents, rig->parents);
  EXPECT_EQ(again->skin, rig->skin);
}

struct BadRig {
  const char* text;
  const char* line;
  const char* words;
};

TEST(RigNetFormat, RejectsBrokenFilesNamingTheLine) {
  const BadRig cases[] = {
      {"joints a 0 0\nroot a\n", "1", "joints NAME x y z"},
      {"joints a 0 0 nan\nroot a\n", "1", "finite coordinate"},
      {"joints a 0 0 0\njoints a 1 0 0\n", "2", "unique joint names"},
      {"joints a 0 0 0\nbones a\n", "2", "record joints, root, hier or skin"},
      {"joints a 0 0 0\nroot b\n", "2", "\"b\""},
      {"joints a 0 0 0\nroot a\nskin 5 a 1\n", "3", "vertex index in [0, 3)"},
      {"joints a 0 0 0\nroot a\nskin 0 a -1\n", "3", "weight ≥ 0"},
      {"joints a 0 0 0\nroot a\nskin 0 a\n", "3", "skin VERTEX"},
      {"joints a 0 0 0\njoints b 0 1 0\nroot a\n", "", "parent"},
      {"joints a 0 0 0\n", "", "root record"},
      {"", "", "joints record"},
      {"joints a 0 0 0\njoints b 0 1 0\njoints c 0 2 0\nroot a\nhier a b\nhier c b\n", "6", "one parent"},
      {"joints a 0 0 0\njoints b 0 1 0\njoints c 0 2 0\nroot a\nhier b c\nhier c b\n", "", "cycle"},
  };
  for (const BadRig& bad : cases) {
    Result<ExternalRig> rig = parseRigNetRig(bad.text, "bad_rig.txt", 3);
    ASSERT_FALSE(rig) << bad.text;
    EXPECT_EQ(rig.error().file, "bad_rig.txt");
    EXPECT_EQ(rig.error().location, bad.line) << bad.text;
    EXPECT_NE(rig.error().message.find(bad.words), std::string::npos) << rig.error().message;
  }
}

}  // namespace
}  // namespace rigforge
