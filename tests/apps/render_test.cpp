#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "apps/cli_run.hpp"
#include "apps/mixamo_character.hpp"
#include "cli.hpp"
#include "rigforge/render/image.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::CliRun;
using testing::runCli;

TEST(RenderVerb, WritesASheetOfTheRequestedCellsAndCompareDoublesIt) {
  const std::string dir = testing::outputDir("cli_render");
  const std::string bvh = testing::modelPath("BVH/01_01.bvh");
  const CliRun single = runCli(
      {"render", bvh, "--frames", "0:400:100", "--size", "128x160", "--view", "persp", "-o", dir + "/a.png"});
  ASSERT_EQ(single.exitCode, cli::kExitSuccess) << single.err;
  EXPECT_NE(single.out.find("a.png"), std::string::npos);
  Result<RgbaImage> a = loadPng(dir + "/a.png");
  ASSERT_TRUE(a.ok()) << a.error().toString();
  EXPECT_EQ(a->width, 4 * 128);  // 5 frames in rows of 4
  EXPECT_EQ(a->height, 2 * 160);

  const CliRun compare =
      runCli({"render", bvh, "--frames", "0:400:100", "--size", "128x160", "--view", "persp", "--compare",
              testing::modelPath("BVH/01_03.bvh"), "-o", dir + "/b.png"});
  ASSERT_EQ(compare.exitCode, cli::kExitSuccess) << compare.err;
  Result<RgbaImage> b = loadPng(dir + "/b.png");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->width, 2 * a->width);
  EXPECT_EQ(b->height, a->height);
}

// Hot pixels (heat-map red, not the yellow of the bones) in the left and right halves of an image, above its
// bottom eighth (where the floor's red X axis runs).
std::pair<int, int> hotPixelsLeftAndRight(RgbaImage& image) {
  int left = 0;
  int right = 0;
  for (int y = 0; y < image.height * 7 / 8; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* rgba = image.at(x, y);
      if (rgba[0] > 180 && rgba[1] < 140 && rgba[2] < 100) ++(x < image.width / 2 ? left : right);
    }
  }
  return {left, right};
}

// The front view looks at the character's face, so its left arm is on the right of the picture: the heat
// map of LeftForeArm's weights is hot there and nowhere on the other side.
TEST(RenderVerb, WeightsOfAJointAreDrawnOnTheirSideOfTheRiggedHuman) {
  const std::string dir = testing::outputDir("cli_render_weights");
  const std::string rigged = dir + "/human.glb";
  const CliRun rig = runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", rigged});
  ASSERT_EQ(rig.exitCode, cli::kExitSuccess) << rig.err;
  const CliRun run =
      runCli({"render", rigged, "--weights", "LeftForeArm", "--size", "256x384", "-o", dir + "/weights.png"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  Result<RgbaImage> image = loadPng(dir + "/weights.png");
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width, 256);
  const auto [left, right] = hotPixelsLeftAndRight(*image);
  EXPECT_GT(right, 20);
  EXPECT_EQ(left, 0);
}

// --weights takes a Mixamo joint name whole ("mixamorig:LeftForeArm", ':' and all): the walk's two forearms
// light up on opposite sides of the picture; a name without the prefix is a usage error that suggests it.
TEST(RenderVerb, WeightsTakeMixamoJointNames) {
  const std::string dir = testing::outputDir("cli_render_mixamo");
  const std::string walk = testing::writeMixamoNamedWalk(dir);
  std::vector<std::pair<int, int>> sides;
  for (const char* joint : {"mixamorig:LeftForeArm", "mixamorig:RightForeArm"}) {
    const std::string out = dir + "/" + std::string(joint).substr(10) + ".png";
    const CliRun run = runCli({"render", walk, "--weights", joint, "--frames", "0", "-o", out});
    ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
    EXPECT_NE(run.out.find(std::string("weights of ") + joint), std::string::npos) << run.out;
    Result<RgbaImage> image = loadPng(out);
    ASSERT_TRUE(image.ok());
    sides.push_back(hotPixelsLeftAndRight(*image));
  }
  EXPECT_GT(sides[0].first + sides[0].second, 10);
  EXPECT_GT(sides[1].first + sides[1].second, 10);
  EXPECT_EQ(sides[0].first > sides[0].second, sides[1].first < sides[1].second) << "opposite sides";

  const std::string never = dir + "/never.png";
  const CliRun wrong = runCli({"render", walk, "--weights", "LeftForeArm", "-o", never});
  EXPECT_EQ(wrong.exitCode, cli::kExitBadUsage);
  EXPECT_NE(wrong.err.find("mixamo_walk.glb:--weights: expected the name of one of its joints, found "
                           "\"LeftForeArm\"; close matches: \"mixamorig:LeftForeArm\""),
            std::string::npos)
      << wrong.err;
  EXPECT_EQ(std::count(wrong.err.begin(), wrong.err.end(), '\n'), 1) << wrong.err;
  EXPECT_FALSE(std::filesystem::exists(never));
}

TEST(RenderVerb, BadInputsGiveOneClearErrorAndNoFile) {
  const std::string dir = testing::outputDir("cli_render_errors");
  const std::string bvh = testing::modelPath("BVH/01_01.bvh");
  const std::string out = dir + "/sheet.png";
  struct Case {
    std::vector<std::string> arguments;
    int exitCode;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {{"render", "/nonexistent/walk.bvh", "-o", out}, cli::kExitBadInput, "/nonexistent/walk.bvh"},
      {{"render", bvh, "--frames", "10:5", "-o", out}, cli::kExitBadUsage, "10:5"},
      {{"render", bvh, "--frames", "0:x", "-o", out}, cli::kExitBadUsage, "--frames"},
      {{"render", bvh, "--weights", "Tail", "-o", out}, cli::kExitBadUsage, "\"Tail\""},
      {{"render", bvh, "--clip", "walk", "-o", out}, cli::kExitBadUsage, "01_01.bvh"},
      {{"render", bvh, "--view", "back", "-o", out}, cli::kExitBadUsage, "back"},
      {{"render", bvh, "--size", "256", "-o", out}, cli::kExitBadUsage, "--size"},
      {{"render", bvh, "-o", dir + "/sheet.jpg"}, cli::kExitBadUsage, ".png"},
      {{"render", bvh, "--compare", "/nonexistent/other.bvh", "-o", out}, cli::kExitBadInput, "other.bvh"},
  };
  for (const Case& c : cases) {
    const CliRun run = runCli(c.arguments);
    EXPECT_EQ(run.exitCode, c.exitCode) << c.arguments[2] << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_NE(run.err.find(c.mentions), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.arguments[2];
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace rigforge
