#include "image/image.h"

#include <algorithm>

namespace ukemi {

Image::Image(int width, int height, Rgb background) {
  Resize(std::max(1, width), std::max(1, height));
  for (size_t i = 0; i < pixels_.size(); i += 3)
    std::copy(background.begin(), background.end(), pixels_.begin() + static_cast<long>(i));
}

void Image::Resize(int w, int h) {
  width_ = std::max(0, w);
  height_ = std::max(0, h);
  pixels_.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3);
}

void Image::Fill(int x, int y, int w, int h, Rgb color) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width_, x + w), y1 = std::min(height_, y + h);
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) std::copy(color.begin(), color.end(), at(xx, yy));
}

}  // namespace ukemi
