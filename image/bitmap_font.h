#pragma once
// The one bitmap font: 5 × 8 pixel glyphs (printable ASCII, both cases; 7 rows above the baseline,
// one below for descenders) in a 6 × 9 cell, drawn on an Image, for the plots' and sweep maps'
// labels and the videos' time / phase / strategy overlays. No font packages.
#include <optional>
#include <string>

#include "image/image.h"

namespace ukemi {

/// Glyph cell size in font pixels (glyph plus one column and one row of spacing): the advance
/// from one character to the next, and from one line to the next.
constexpr int kGlyphCellWidth = 6;
constexpr int kGlyphCellHeight = 9;
/// Glyph height in font pixels, descenders included.
constexpr int kGlyphHeight = 8;

/// Width in image pixels of `text` drawn at integer `scale` (one cell per character).
int TextWidth(const std::string& text, int scale);
/// Height in image pixels of a line of text at `scale`, descenders included (no spacing below).
inline int TextHeight(int scale) { return kGlyphHeight * scale; }

/// Draws `text` with its top-left corner at (x, y) (image pixels, y down), each font pixel a
/// scale × scale square in `color`. With `outline`, every lit font pixel's eight neighbours that
/// are not lit themselves are drawn first in that colour (legible on any background). Characters
/// outside printable ASCII draw as '?'. Clipped to the image.
void DrawText(Image& image, int x, int y, const std::string& text, Rgb color, int scale,
              std::optional<Rgb> outline = std::nullopt);

}  // namespace ukemi
