#pragma once
// The one RGB raster: the plots, the sweep maps and the renderer's video frames. Text on it is
// bitmap_font.h's; PNG bytes are png_writer.h's.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ukemi {

using Rgb = std::array<std::uint8_t, 3>;

/// width × height pixels, 3 bytes each (R, G, B), rows top to bottom: the order of PNG and of
/// ffmpeg's rawvideo rgb24.
class Image {
 public:
  Image() = default;  ///< 0 × 0 until Resize (a frame to be read back into).
  /// At least 1 × 1, every pixel `background`.
  Image(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  ///< Rows of RGB.
  /// The first byte of pixel (x, y), y counted from the top; no bounds check.
  std::uint8_t* at(int x, int y) { return pixels_.data() + Offset(x, y); }
  const std::uint8_t* at(int x, int y) const { return pixels_.data() + Offset(x, y); }

  /// Resizes to w × h with unspecified contents, for a caller that writes every pixel; keeps the
  /// storage when the size stays (a video's frames).
  void Resize(int w, int h);
  /// Fills [x, x + w) × [y, y + h), clipped to the image.
  void Fill(int x, int y, int w, int h, Rgb color);

 private:
  std::size_t Offset(int x, int y) const {
    const auto row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
    return (row + static_cast<std::size_t>(x)) * 3;
  }
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace ukemi
