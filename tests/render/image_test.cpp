#include "rigforge/render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_paths.hpp"

namespace rigforge {
namespace {

TEST(RgbaImage, FilledHoldsTheColourInRgbaOrder) {
  const RgbaImage image = RgbaImage::filled(3, 2, 0x10203040);
  ASSERT_EQ(image.pixels.size(), 3u * 2u * 4u);
  const std::uint8_t* pixel = image.at(2, 1);
  EXPECT_EQ(pixel[0], 0x10);
  EXPECT_EQ(pixel[1], 0x20);
  EXPECT_EQ(pixel[2], 0x30);
  EXPECT_EQ(pixel[3], 0x40);
}

TEST(RgbaImage, PasteClipsAtTheEdges) {
  RgbaImage target = RgbaImage::filled(4, 4, 0x000000FF);
  const RgbaImage source = RgbaImage::filled(3, 3, 0xFF0000FF);
  target.paste(source, 2, -1);
  EXPECT_EQ(target.at(2, 0)[0], 0xFF);
  EXPECT_EQ(target.at(3, 1)[0], 0xFF);
  EXPECT_EQ(target.at(3, 2)[0], 0x00);
  EXPECT_EQ(target.at(1, 0)[0], 0x00);
}

TEST(Png, WriteThenReadGivesTheSamePixels) {
  RgbaImage image = RgbaImage::filled(5, 3, 0x336699FF);
  image.at(4, 2)[0] = 0xEE;
  const std::string path = testing::outputDir("png_round_trip") + "/picture.png";
  ASSERT_TRUE(savePng(image, path).ok());
  Result<RgbaImage> read = loadPng(path);
  ASSERT_TRUE(read.ok()) << read.error().toString();
  EXPECT_EQ(read->width, 5);
  EXPECT_EQ(read->height, 3);
  EXPECT_EQ(read->pixels, image.pixels);
}

TEST(Png, WritingIntoAMissingFolderFailsAndLeavesNothing) {
  const std::string folder = testing::outputDir("png_missing_folder") + "/no/such/folder";
  const Status status = savePng(RgbaImage::filled(2, 2, 0xFFFFFFFF), folder + "/x.png");
  EXPECT_FALSE(status.ok());
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(Png, ReadingAFileThatIsNotAPictureNamesIt) {
  Result<RgbaImage> read = loadPng(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().toString().find("01_01.bvh"), std::string::npos);
}

}  // namespace
}  // namespace rigforge
