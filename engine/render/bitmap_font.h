#pragma once
// A tiny built-in bitmap font (5 × 8 pixel glyphs in a 6 × 9 cell, printable ASCII) drawn
// straight into an RgbImage, for the time / phase / strategy overlays. No font packages.
#include <array>
#include <cstdint>
#include <string>

#include "engine/render/rgb_image.h"

namespace ukemi {

/// Glyph cell size in font pixels (glyph plus one column and one row of spacing).
constexpr int kGlyphCellWidth = 6;
constexpr int kGlyphCellHeight = 9;

/// Width in image pixels of `text` drawn at integer `scale`.
int TextWidth(const std::string& text, int scale);

/// Draws `text` with its top-left corner at (x, y) (image pixels, y down), each font pixel a
/// scale × scale square, in `rgb`, with a one-font-pixel dark outline for legibility on any
/// background. Characters outside printable ASCII draw as '?'. Clipped to the image.
void DrawText(RgbImage* image, int x, int y, int scale, const std::string& text,
              const std::array<std::uint8_t, 3>& rgb);

/// Darkens the rectangle [x, x + w) × [y, y + h) by `factor` (0: black, 1: unchanged).
void DarkenRect(RgbImage* image, int x, int y, int w, int h, double factor);

}  // namespace ukemi
