#pragma once
// Line plots as PNG (docs/plots.md): named series of (x, y) points drawn as lines or markers,
// dashed horizontal reference lines (e.g. joint limits), filled regions given by a predicate
// (e.g. where a constraint is violated in a parameter plane), axes with 1-2-5 ticks labelled on
// both axes, a title and a legend right of the plot area (outside the data). Where a line leaves
// a fixed y range, a triangle on that edge points out at the excursion's extreme. Drawn by cairo
// in DejaVu Sans (plot/canvas.h), anti-aliased, at the unrounded positions the Frame maps data
// to (a point at a pixel's centre lands on that pixel); saved with the PNG writer, atomically.
// Deterministic: the same Plot gives the same bytes.
#include <functional>
#include <string>
#include <vector>

#include "image/image.h"

namespace ukemi::plot {

struct Series {
  enum class Style { kLine, kMarkers };
  std::string name;  ///< In the legend (empty: not listed).
  std::vector<double> x, y;
  Rgb color{31, 119, 180};
  Style style = Style::kLine;
  int thickness = 2;  ///< Line width or marker side [px].
};

/// y = value across the whole plot.
struct ReferenceLine {
  std::string name;
  double y = 0.0;
  Rgb color{200, 0, 0};
  bool dashed = true;
  int thickness = 1;
};

/// Shaded (blended at `opacity` over what is below) wherever `inside(x, y)` holds, tested at
/// every pixel centre of the plot area. Overlapping regions mix.
struct Region {
  std::string name;
  std::function<bool(double x, double y)> inside;
  Rgb color{255, 160, 60};
  double opacity = 0.45;
};

struct Axis {
  std::string label;
  /// Shown range; when min ≥ max it is the data's (series and reference lines) plus 5 %.
  double min = 0.0, max = 0.0;
};

struct Plot {
  int width = 800, height = 600;  ///< PNG size [px]
  std::string title;
  Axis x, y;
  std::vector<Region> regions;       ///< Drawn first,
  std::vector<ReferenceLine> lines;  ///< then these,
  std::vector<Series> series;        ///< then the series, in order.
  bool legend = true;                ///< Right of the plot area, top-aligned with it.
};

/// Where the plot area is and how data maps onto it. Columns left..right and rows top..bottom
/// (inclusive) are inside the axes frame; x_min maps to column `left`, x_max to `right`, y_min
/// to row `bottom`, y_max to row `top`, linearly (Column and Row round to the nearest pixel;
/// lines are drawn at the unrounded position).
struct Frame {
  int left = 0, top = 0, right = 0, bottom = 0;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  int Column(double x) const;
  int Row(double y) const;
  double XAt(double column) const;  ///< Inverse of Column (pixel centres at integers).
  double YAt(double row) const;
};

/// The frame of `plot` (margins for the title, tick labels and axis labels; ranges resolved).
Frame Layout(const Plot& plot);
/// "Nice" tick values (1, 2 or 5 × 10^k apart) within [min, max], about `target` of them.
std::vector<double> Ticks(double min, double max, int target = 6);

/// The rendered raster. Throws std::invalid_argument for a size under 120×100 or a series whose
/// x and y differ in length.
Image Render(const Plot& plot);
/// Renders and writes a PNG of plot.width × plot.height atomically (report/atomic_write.h).
void WritePng(const std::string& path, const Plot& plot);

}  // namespace ukemi::plot
