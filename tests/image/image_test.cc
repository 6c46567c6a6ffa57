// image/image.h: the raster's size rules, its pixel addressing and clipped fills.
#include "image/image.h"

#include <gtest/gtest.h>

namespace ukemi {
namespace {

Rgb PixelAt(const Image& image, int x, int y) {
  const std::uint8_t* p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

TEST(Image, StartsFilledWithTheBackground) {
  const Image image(4, 3, {1, 2, 3});
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.height(), 3);
  ASSERT_EQ(image.pixels().size(), 4u * 3u * 3u);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(PixelAt(image, x, y), (Rgb{1, 2, 3}));
  EXPECT_EQ(Image(0, -2, {0, 0, 0}).pixels().size(), 3u);  // At least 1 × 1.
}

TEST(Image, PixelsAreRowsTopToBottom) {
  Image image(3, 2, {0, 0, 0});
  image.Fill(2, 1, 1, 1, {7, 8, 9});
  EXPECT_EQ(image.at(2, 1), image.pixels().data() + (1 * 3 + 2) * 3);
  EXPECT_EQ(PixelAt(image, 2, 1), (Rgb{7, 8, 9}));
}

TEST(Image, FillIsClippedToTheImage) {
  Image image(5, 4, {0, 0, 0});
  image.Fill(-2, 3, 4, 10, {255, 0, 0});  // Columns 0 and 1 of the last row only.
  int red = 0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) red += PixelAt(image, x, y) == Rgb{255, 0, 0};
  EXPECT_EQ(red, 2);
  EXPECT_EQ(PixelAt(image, 1, 3), (Rgb{255, 0, 0}));
  image.Fill(5, 0, 3, 3, {0, 255, 0});  // Wholly outside: nothing.
  image.Fill(1, 1, 0, 2, {0, 255, 0});  // Empty: nothing.
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_NE(PixelAt(image, x, y), (Rgb{0, 255, 0}));
}

TEST(Image, ResizeGivesTheNewSize) {
  Image image;
  EXPECT_EQ(image.width(), 0);
  EXPECT_TRUE(image.pixels().empty());
  image.Resize(6, 2);
  EXPECT_EQ(image.width(), 6);
  EXPECT_EQ(image.height(), 2);
  EXPECT_EQ(image.pixels().size(), 6u * 2u * 3u);
}

}  // namespace
}  // namespace ukemi
