#pragma once
// An 8-bit RGB image stored top row first (the order ffmpeg's rawvideo rgb24 expects).
#include <cstdint>
#include <vector>

namespace ukemi {

/// width × height pixels, 3 bytes each, rows top to bottom.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  /// Resizes to w × h (contents unspecified).
  void Resize(int w, int h) {
    width = w;
    height = h;
    rgb.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  }
  /// The first byte of pixel (x, y), y counted from the top.
  std::uint8_t* at(int x, int y) {
    return rgb.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + x) * 3;
  }
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + x) * 3;
  }
};

}  // namespace ukemi
