#pragma once
// A 2D drawing surface for the PNG plots and the sweep maps: anti-aliased lines, filled shapes
// and text in DejaVu Sans, drawn by cairo and read back as an Image (image/image.h) for the PNG
// writer. Cairo stays in canvas.cc (pimpl): this header includes none of it.
//
// Coordinates are pixels with the origin at the top-left corner of the image and y down; pixel
// (col, row) is the unit square [col, col + 1] × [row, row + 1], so its centre is
// (col + 0.5, row + 0.5). A 1-pixel line through pixel centres covers its pixels exactly.
//
// Deterministic: the font is loaded by FreeType from one file (kPlotFontFile), not matched by
// fontconfig, and drawn without hinting, so the same calls give the same pixels whatever fonts
// and fontconfig settings a machine has (for one cairo/pixman/FreeType version).
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "image/image.h"

namespace ukemi::plot {

/// fonts-dejavu-core's DejaVu Sans (scripts/setup.sh installs it).
inline constexpr const char* kPlotFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct Point {
  double x = 0, y = 0;
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

/// Ascent and descent of the font at `size` [px] (both ≥ 0), and their sum.
struct FontMetrics {
  double ascent = 0, descent = 0;
  double height() const { return ascent + descent; }
};

/// The advance width of `text` (UTF-8) in the plot font at `size` [px]. Throws
/// std::runtime_error when the font file cannot be loaded (as every text call does).
double TextWidth(const std::string& text, double size);
FontMetrics Metrics(double size);

class Canvas {
 public:
  /// width × height pixels (at least 1 × 1), every one `background`.
  Canvas(int width, int height, Rgb background);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const;
  int height() const;

  /// Restricts drawing to the rectangle [x, x + w] × [y, y + h] until ResetClip.
  void Clip(double x, double y, double w, double h);
  void ResetClip();

  /// A stroked polyline (round joins; round caps unless `dash` is given). `dash`: on/off lengths
  /// [px], starting at the first point.
  void Polyline(const std::vector<Point>& points, Rgb color, double width,
                const std::vector<double>& dash = {}, bool round_caps = true);
  void Line(Point a, Point b, Rgb color, double width, const std::vector<double>& dash = {},
            bool round_caps = false);
  void FillRect(double x, double y, double w, double h, Rgb color, double opacity = 1.0);
  void StrokeRect(double x, double y, double w, double h, Rgb color, double width);
  void FillPolygon(const std::vector<Point>& points, Rgb color);
  /// The ring sector between radii r0 < r1 and angles a0 < a1 [rad, counter-clockwise from +x as
  /// seen on the image, i.e. with y up] around (cx, cy); `outline` > 0 strokes it in `edge`.
  void FillSector(Point centre, double r0, double r1, double a0, double a1, Rgb color,
                  double outline = 0, Rgb edge = {255, 255, 255});
  void StrokeCircle(Point centre, double r, Rgb color, double width,
                    const std::vector<double>& dash = {});

  /// Draws `text` anchored at (x, y): horizontally by `h`, vertically by `v`; `angle` [rad]
  /// rotates it about the anchor, counter-clockwise (π/2: reads bottom to top).
  void Text(double x, double y, const std::string& text, double size, Rgb color,
            HAlign h = HAlign::kLeft, VAlign v = VAlign::kBaseline, double angle = 0.0);

  /// Calls `edit` for every pixel of [x0, x1] × [y0, y1] (inclusive, clipped to the image) with
  /// its colour, which `edit` may change; ignores the clip.
  void EditPixels(int x0, int y0, int x1, int y1,
                  const std::function<void(int x, int y, Rgb& color)>& edit);

  /// The pixels drawn so far.
  Image ToImage() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ukemi::plot
