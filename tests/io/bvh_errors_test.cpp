#include <gtest/gtest.h>

#include <string>

#include "bvh_test_util.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/bvh.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

constexpr const char* kRootChannels =
    "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation";

// A small valid file; each test breaks one thing. Line numbers: HIERARCHY is line 1, the first frame line 17.
std::string validFile(const std::string& rootChannels = kRootChannels,
                      const std::string& frames = "1 2 3 4 5 6 7 8 9\n10 11 12 13 14 15 16 17 18\n",
                      const std::string& frameHeader = "Frames: 2\nFrame Time: 0.0333333\n") {
  return "HIERARCHY\n"
         "ROOT Hips\n"
         "{\n"
         "  OFFSET 0 0 0\n"
         "  " +
         rootChannels +
         "\n"
         "  JOINT Spine\n"
         "  {\n"
         "    OFFSET 0 10 0\n"
         "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n"
         "    { OFFSET 0 10 0 }\n"
         "  }\n"
         "}\n"
         "MOTION\n" +
         frameHeader + frames;
}

std::string errorOf(const std::string& text) {
  const Result<Character> loaded = parseBvh(text, "walk.bvh");
  if (loaded.ok()) return "(loaded)";
  return loaded.error().toString();
}

TEST(BvhErrors, TheValidBaseFileLoads) {
  const Result<Character> loaded = parseBvh(validFile(), "walk.bvh");
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  EXPECT_EQ(loaded->skeletons[0].jointCount(), 3);
  EXPECT_EQ(loaded->clips[0].maxKeyCount(), 2);
}

TEST(BvhErrors, EmptyFile) {
  EXPECT_EQ(errorOf(""), "walk.bvh:1: expected HIERARCHY at the start of a BVH file, found end of file");
  EXPECT_EQ(errorOf("  \n\r\n# only a comment\n"),
            "walk.bvh:4: expected HIERARCHY at the start of a BVH file, found end of file");
}

TEST(BvhErrors, WrongMagicSuchAsGlbBytes) {
  static constexpr char kGlbHead[] = "glTF\x02\x00\x00\x00\x10\x00\x00\x00JSON{}";
  const std::string glb(kGlbHead, sizeof kGlbHead - 1);
  const Result<Character> loaded = parseBvh(glb, "walk.bvh");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::kParse);
  EXPECT_EQ(loaded.error().location, "1");
  EXPECT_EQ(loaded.error().message,
            "expected HIERARCHY at the start of a BVH file, found "
            "'glTF\\x02\\x00\\x00\\x00\\x10\\x00\\x00\\x00JSON'");
}

TEST(BvhErrors, TruncatedFilesFailAtEveryCut) {
  const std::string text = validFile();
  for (size_t cut = 0; cut + 1 < text.size(); ++cut) {
    // A cut inside the last frame's final number can still leave a valid (shorter) number: skip those.
    const std::string prefix = text.substr(0, cut);
    if (cut >= text.find("10 11 12") + 25) continue;
    const Result<Character> loaded = parseBvh(prefix, "walk.bvh");
    ASSERT_FALSE(loaded.ok()) << "cut at " << cut;
    EXPECT_FALSE(loaded.error().location.empty()) << loaded.error().toString();
  }
}

TEST(BvhErrors, TruncatedRealFile) {
  Result<std::string> text = readFileText(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(text.ok());
  const std::string half = text->substr(0, text->size() / 2);
  const std::string message = errorOf(half);
  EXPECT_NE(message.find("expected 96 channel values, found"), std::string::npos) << message;
  const std::string inHierarchy = text->substr(0, 2000);
  EXPECT_NE(errorOf(inHierarchy).find("found end of file"), std::string::npos) << errorOf(inHierarchy);
}

TEST(BvhErrors, MissingAndExtraChannelValuesNameTheLine) {
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 9\n10 11 12 13 14 15 16 17\n")),
            "walk.bvh:18: expected 9 channel values, found 8");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 9 10\n10 11 12 13 14 15 16 17 18\n")),
            "walk.bvh:17: expected 9 channel values, found 10");
}

TEST(BvhErrors, UnbalancedBraces) {
  std::string missing = validFile();
  missing.erase(missing.find("}\nMOTION"), 2);
  EXPECT_EQ(
      errorOf(missing),
      "walk.bvh:13: expected OFFSET, CHANNELS, JOINT, End Site or '}' in 'Hips' (opened on line 2), found "
      "'MOTION'");
  std::string extra = validFile();
  extra.insert(extra.find("MOTION"), "}\n");
  EXPECT_EQ(errorOf(extra), "walk.bvh:14: expected ROOT or MOTION, found '}'");
  std::string noOpen = validFile();
  noOpen.erase(noOpen.find("{\n  OFFSET 0 0 0"), 2);
  EXPECT_EQ(errorOf(noOpen), "walk.bvh:3: expected '{', found 'OFFSET'");
}

TEST(BvhErrors, ZeroJoints) {
  const Result<Character> loaded = parseBvh("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.1\n", "walk.bvh");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().toString(), "walk.bvh:2: expected ROOT, found MOTION");
}

TEST(BvhErrors, FrameCountMustMatchTheFrameLines) {
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 9\n", "Frames: 3\nFrame Time: 0.1\n")),
            "walk.bvh:18: expected 3 frame lines as 'Frames:' says, found 1");
  // Extra well-formed frame lines are ignored with a warning (real exporters write one more, see
  // Boxing_Toes.bvh), extra malformed ones are errors.
  const Result<Character> extra = parseBvh(
      validFile(kRootChannels, "1 2 3 4 5 6 7 8 9\n2 2 3 4 5 6 7 8 9\n", "Frames: 1\nFrame Time: 0.1\n"),
      "walk.bvh");
  ASSERT_TRUE(extra.ok()) << extra.error().toString();
  EXPECT_EQ(extra->clips[0].maxKeyCount(), 1);
  ASSERT_EQ(extra->source.warnings.size(), 1u);
  EXPECT_NE(extra->source.warnings[0].find("line 18"), std::string::npos) << extra->source.warnings[0];
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 9\n2 2\n", "Frames: 1\nFrame Time: 0.1\n")),
            "walk.bvh:18: expected 9 channel values, found 2");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "", "Frames: -1\nFrame Time: 0.1\n")),
            "walk.bvh:15: expected a frame count, found '-1'");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "", "Frame: 1\nFrame Time: 0.1\n")),
            "walk.bvh:15: expected 'Frames:', found 'Frame:'");
}

TEST(BvhErrors, DuplicateJointNames) {
  std::string text = validFile();
  text.replace(text.find("JOINT Spine"), 11, "JOINT Hips");
  const Result<Character> loaded = parseBvh(text, "walk.bvh");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::kInvalidData);
  EXPECT_EQ(loaded.error().toString(),
            "walk.bvh:6: expected unique joint names, found a second 'Hips' (first on line 2)");
}

TEST(BvhErrors, BadNumbers) {
  std::string offset = validFile();
  offset.replace(offset.find("OFFSET 0 10 0"), 13, "OFFSET 0 1.0.0 0");
  EXPECT_EQ(errorOf(offset), "walk.bvh:8: expected a number in OFFSET, found '1.0.0'");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 x5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n")),
            "walk.bvh:17: expected a number as channel value 5, found 'x5'");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 --9\n")),
            "walk.bvh:18: expected a number as channel value 9, found '--9'");
  std::string shortOffset = validFile();
  shortOffset.replace(shortOffset.find("OFFSET 0 0 0"), 12, "OFFSET 0 0");
  EXPECT_EQ(errorOf(shortOffset), "walk.bvh:5: expected a number in OFFSET, found 'CHANNELS'");
}

TEST(BvhErrors, NanAndInfinity) {
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 nan 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n")),
            "walk.bvh:17: expected a finite number as channel value 4, found 'nan'");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 -inf 7 8 9\n")),
            "walk.bvh:18: expected a finite number as channel value 6, found '-inf'");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 1e999\n1 2 3 4 5 6 7 8 9\n")),
            "walk.bvh:17: expected a finite number as channel value 9, found '1e999'");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 1e39\n1 2 3 4 5 6 7 8 9\n")),
            "walk.bvh:17: expected a finite number as channel value 9, found '1e39'");
  std::string offset = validFile();
  offset.replace(offset.find("OFFSET 0 10 0"), 13, "OFFSET 0 NaN 0");
  EXPECT_EQ(errorOf(offset), "walk.bvh:8: expected a finite number in OFFSET, found 'NaN'");
  // Underflow is a tiny number, not an error.
  EXPECT_EQ(errorOf(validFile(kRootChannels, "1 2 3 4 5 6 7 8 1e-400\n1 2 3 4 5 6 7 8 9\n")), "(loaded)");
}

TEST(BvhErrors, FrameTimeMustBePositive) {
  EXPECT_EQ(errorOf(validFile(kRootChannels, "", "Frames: 0\nFrame Time: 0\n")),
            "walk.bvh:16: expected a positive frame time in seconds, found 0");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "", "Frames: 0\nFrame Time: -0.01\n")),
            "walk.bvh:16: expected a positive frame time in seconds, found -0.01");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "", "Frames: 0\nFrame Time: inf\n")),
            "walk.bvh:16: expected a finite number as the frame time, found 'inf'");
  EXPECT_EQ(errorOf(validFile(kRootChannels, "", "Frames: 0\nFrame Time:\n")),
            "walk.bvh:17: expected a number as the frame time, found end of file");
}

TEST(BvhErrors, UnknownChannelNames) {
  EXPECT_EQ(errorOf(validFile("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Wrotation")),
            "walk.bvh:5: expected a channel name (Xposition ... Zrotation), found 'Wrotation'");
  EXPECT_EQ(errorOf(validFile("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Xrotation")),
            "walk.bvh:5: expected each channel once per joint, found Xrotation twice");
}

TEST(BvhErrors, ChannelCountMustMatchTheNames) {
  EXPECT_EQ(errorOf(validFile("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation")),
            "walk.bvh:5: expected 6 channel names, found 5");
  EXPECT_EQ(errorOf(validFile("CHANNELS 5 Xposition Yposition Zposition Zrotation Xrotation Yrotation")),
            "walk.bvh:5: expected 5 channel names, found 6");
  EXPECT_EQ(errorOf(validFile("CHANNELS 7 Xposition Yposition Zposition Zrotation Xrotation Yrotation")),
            "walk.bvh:5: expected a channel count from 0 to 6 after CHANNELS, found '7'");
  EXPECT_EQ(errorOf(validFile("CHANNELS\n")),
            "walk.bvh:5: expected a channel count from 0 to 6 after CHANNELS, found the end of the line");
}

TEST(BvhErrors, BadUnitOverrideIsAUsageError) {
  ImportOptions options;
  options.metresPerUnit = 0.0f;
  const Result<Character> loaded = parseBvh(validFile(), "walk.bvh", options);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::kUsage);
}

TEST(BvhErrors, MissingFileIsAnIoError) {
  const Result<Character> loaded = loadBvh("/nonexistent/walk.bvh");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace rigforge
