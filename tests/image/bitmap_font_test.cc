// image/bitmap_font.h: glyph pixels land where the table says, the outline rings the strokes
// only when asked, descenders reach the eighth row, and the metrics match what is drawn.
#include "image/bitmap_font.h"

#include <gtest/gtest.h>

#include <string>

namespace ukemi {
namespace {

constexpr Rgb kGrey{128, 128, 128}, kWhite{255, 255, 255}, kDark{20, 20, 20};

int Count(const Image& image, Rgb color) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const std::uint8_t* p = image.at(x, y);
      n += Rgb{p[0], p[1], p[2]} == color;
    }
  return n;
}

TEST(BitmapFont, DrawsGlyphPixels) {
  Image image(20, 12, kGrey);
  DrawText(image, 1, 1, "T", kWhite, 1, kDark);
  // 'T': the top row is lit across five columns, then only the middle column.
  for (int x = 1; x <= 5; ++x) EXPECT_EQ(image.at(x, 1)[0], 255) << x;
  EXPECT_EQ(image.at(3, 5)[0], 255);
  EXPECT_EQ(image.at(2, 5)[0], 20);  // Outline beside the stem.
  EXPECT_EQ(image.at(1, 5)[0], 128);
  EXPECT_EQ(image.at(15, 8)[0], 128);  // Untouched.
  EXPECT_EQ(TextWidth("abc", 2), 36);
}

TEST(BitmapFont, WithoutOutlineOnlyTheStrokesAreDrawn) {
  Image image(20, 20, kGrey);
  DrawText(image, 2, 2, "T", kWhite, 2);
  // Five dots across the top and six more down the stem, each 2 × 2.
  EXPECT_EQ(Count(image, kWhite), 11 * 4);
  EXPECT_EQ(Count(image, kGrey), 20 * 20 - 11 * 4);
  EXPECT_EQ(image.at(2, 2)[0], 255);
  EXPECT_EQ(image.at(6, 2 + 6 * 2)[0], 255);  // The stem's last dot, row 6.
  EXPECT_EQ(image.at(6, 2 + 7 * 2)[0], 128);
}

TEST(BitmapFont, LowerCaseHasDescendersWithinTheTextHeight) {
  Image image(10, 12, kGrey);
  DrawText(image, 0, 0, "g", kWhite, 1);
  int bottom = -1;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y)[0] == 255) bottom = y;
  EXPECT_EQ(bottom, kGlyphHeight - 1);
  EXPECT_EQ(TextHeight(1), kGlyphHeight);
  EXPECT_EQ(TextHeight(3), 3 * kGlyphHeight);
}

TEST(BitmapFont, TextAdvancesOneCellPerCharacter) {
  Image one(40, 10, kGrey), two(40, 10, kGrey);
  DrawText(one, 0, 0, "I", kWhite, 1);
  DrawText(two, 0, 0, " I", kWhite, 1);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x + kGlyphCellWidth < 40; ++x)
      EXPECT_EQ(one.at(x, y)[0], two.at(x + kGlyphCellWidth, y)[0]) << x << "," << y;
  EXPECT_EQ(TextWidth(" I", 1), 2 * kGlyphCellWidth);
}

TEST(BitmapFont, CharactersOutsidePrintableAsciiDrawAsQuestionMarks) {
  Image question(10, 10, kGrey), other(10, 10, kGrey);
  DrawText(question, 1, 1, "?", kWhite, 1);
  DrawText(other, 1, 1, std::string(1, '\x01'), kWhite, 1);
  EXPECT_EQ(question.pixels(), other.pixels());
  EXPECT_GT(Count(question, kWhite), 0);
}

TEST(BitmapFont, TextIsClippedToTheImage) {
  Image image(4, 4, kGrey);
  DrawText(image, -3, -3, "W", kWhite, 2, kDark);  // Partly outside, and larger than the image.
  EXPECT_GT(Count(image, kWhite) + Count(image, kDark), 0);
}

}  // namespace
}  // namespace ukemi
