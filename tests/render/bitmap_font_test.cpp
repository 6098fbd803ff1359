#include "bitmap_font.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace rigforge {
namespace {

// The lit pixels of one character drawn at scale 1, as a bit string.
std::vector<bool> glyphPixels(char character) {
  RgbaImage image = RgbaImage::filled(kGlyphWidth, kGlyphHeight, 0x000000FF);
  drawText(image, 0, 0, std::string_view(&character, 1), 1, 0xFFFFFFFF);
  std::vector<bool> lit;
  for (int y = 0; y < kGlyphHeight; ++y) {
    for (int x = 0; x < kGlyphWidth; ++x) lit.push_back(image.at(x, y)[0] == 0xFF);
  }
  return lit;
}

TEST(BitmapFont, MinusIsOneRowOfFivePixelsInTheMiddle) {
  const std::vector<bool> lit = glyphPixels('-');
  for (int y = 0; y < kGlyphHeight; ++y) {
    for (int x = 0; x < kGlyphWidth; ++x) EXPECT_EQ(lit[y * kGlyphWidth + x], y == 3) << x << "," << y;
  }
}

TEST(BitmapFont, EveryDigitAndLetterHasItsOwnShape) {
  std::set<std::vector<bool>> shapes;
  const std::string characters = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  for (char character : characters) shapes.insert(glyphPixels(character));
  EXPECT_EQ(shapes.size(), characters.size());
  EXPECT_EQ(glyphPixels('a'), glyphPixels('A'));
}

TEST(BitmapFont, WidthAndScaling) {
  EXPECT_EQ(textWidth("", 2), 0);
  EXPECT_EQ(textWidth("1", 1), kGlyphWidth);
  EXPECT_EQ(textWidth("120", 2), 2 * (3 * kGlyphAdvance - 1));
  RgbaImage image = RgbaImage::filled(40, 20, 0x000000FF);
  drawText(image, 1, 1, "8", 3, 0xFFFFFFFF);
  // '8' has its top row 01110: at scale 3 the first lit pixel of the top row is at x = 1 + 3.
  EXPECT_EQ(image.at(3, 1)[0], 0x00);
  EXPECT_EQ(image.at(4, 1)[0], 0xFF);
  EXPECT_EQ(image.at(4, 3)[0], 0xFF);
}

TEST(BitmapFont, BackgroundBoxAndClipping) {
  RgbaImage image = RgbaImage::filled(8, 8, 0x000000FF);
  drawText(image, 5, 5, "00", 1, 0xFFFFFFFF, 0x0000FFFF);
  EXPECT_EQ(image.at(4, 4)[2], 0xFF);  // the box starts one pixel before the text
  EXPECT_EQ(image.at(3, 3)[2], 0x00);
}

}  // namespace
}  // namespace rigforge
