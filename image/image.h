#pragma once
// An RGB raster for the sweep maps: filled rectangles and text in a small bitmap font, saved as
// PNG (png_writer.h).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ukemi {

using Rgb = std::array<std::uint8_t, 3>;

class Image {
 public:
  Image(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  ///< Rows of RGB.

  /// Fills [x, x + w) × [y, y + h), clipped to the image.
  void Fill(int x, int y, int w, int h, Rgb color);
  /// Draws `text` with its top-left corner at (x, y), `scale` pixels per font dot.
  void Text(int x, int y, const std::string& text, Rgb color, int scale = 2);
  /// Width in pixels of `text` at `scale`.
  static int TextWidth(const std::string& text, int scale = 2);
  static int TextHeight(int scale = 2) { return 5 * scale; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace ukemi
