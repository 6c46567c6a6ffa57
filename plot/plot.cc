#include "plot/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "image/bitmap_font.h"
#include "image/png_writer.h"
#include "report/atomic_write.h"

namespace ukemi::plot {

namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr int kTextScale = 2;  // 10×16 px glyphs (descenders included), 12 px advance
constexpr int kTickLength = 5;

void SetPixel(Image& image, int x, int y, Rgb color) { image.Fill(x, y, 1, 1, color); }

Rgb PixelAt(const Image& image, int x, int y) {
  const std::uint8_t* p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

Rgb Blend(Rgb below, Rgb over, double opacity) {
  Rgb out;
  for (int k = 0; k < 3; ++k)
    out[k] = static_cast<std::uint8_t>(std::lround(below[k] * (1.0 - opacity) + over[k] * opacity));
  return out;
}

std::string TickLabel(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) s = s.substr(s[0] == '-' ? 1 : 0);
  return s;
}

double TickStep(const std::vector<double>& ticks) {
  return ticks.size() >= 2 ? ticks[1] - ticks[0] : 1.0;
}

/// The resolved [min, max] of an axis: as given, else the data's padded by 5 %.
std::pair<double, double> Range(const Axis& axis, std::vector<double> values) {
  if (axis.min < axis.max) return {axis.min, axis.max};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (lo == hi) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    return {lo - pad, hi + pad};
  }
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

/// Stamps a thickness × thickness square at (x, y), clipped to the frame.
void Stamp(Image& image, const Frame& f, int x, int y, int thickness, Rgb color) {
  const int from = -(thickness / 2), to = (thickness - 1) / 2;
  for (int dy = from; dy <= to; ++dy)
    for (int dx = from; dx <= to; ++dx) {
      const int px = x + dx, py = y + dy;
      if (px >= f.left && px <= f.right && py >= f.top && py <= f.bottom)
        SetPixel(image, px, py, color);
    }
}

/// Liang–Barsky: clips the segment (in unrounded pixel coordinates) to the frame.
bool Clip(const Frame& f, double& x0, double& y0, double& x1, double& y1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - f.left, f.right - x0, y0 - f.top, f.bottom - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const double ax = x0 + t0 * dx, ay = y0 + t0 * dy, bx = x0 + t1 * dx, by = y0 + t1 * dy;
  x0 = ax;
  y0 = ay;
  x1 = bx;
  y1 = by;
  return true;
}

/// Bresenham between two pixels; `dash` > 0: on for 7 of every 12 steps (counter carried over).
void DrawLine(Image& image, const Frame& f, int x0, int y0, int x1, int y1, int thickness,
              Rgb color, bool dashed, int& step) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    if (!dashed || step % 12 < 7) Stamp(image, f, x0, y0, thickness, color);
    ++step;
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

double ColumnExact(const Frame& f, double x) {
  return f.left + (x - f.x_min) / (f.x_max - f.x_min) * (f.right - f.left);
}
double RowExact(const Frame& f, double y) {
  return f.bottom - (y - f.y_min) / (f.y_max - f.y_min) * (f.bottom - f.top);
}

/// The segment between two data points, clipped and rasterized.
void DrawDataSegment(Image& image, const Frame& f, double xa, double ya, double xb, double yb,
                     int thickness, Rgb color, bool dashed, int& step) {
  double x0 = ColumnExact(f, xa), y0 = RowExact(f, ya), x1 = ColumnExact(f, xb),
         y1 = RowExact(f, yb);
  if (!Clip(f, x0, y0, x1, y1)) return;
  DrawLine(image, f, static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0)),
           static_cast<int>(std::lround(x1)), static_cast<int>(std::lround(y1)), thickness, color,
           dashed, step);
}

struct LegendEntry {
  enum class Kind { kRegion, kLine, kSeriesLine, kMarker } kind;
  std::string name;
  Rgb color;
  double opacity;
  int thickness;
  bool dashed;
};

void DrawLegend(Image& image, const Frame& f, const Plot& plot) {
  std::vector<LegendEntry> entries;
  for (const Region& r : plot.regions)
    if (!r.name.empty())
      entries.push_back({LegendEntry::Kind::kRegion, r.name, r.color, r.opacity, 1, false});
  for (const ReferenceLine& l : plot.lines)
    if (!l.name.empty())
      entries.push_back({LegendEntry::Kind::kLine, l.name, l.color, 1.0, l.thickness, l.dashed});
  for (const Series& s : plot.series)
    if (!s.name.empty())
      entries.push_back({s.style == Series::Style::kLine ? LegendEntry::Kind::kSeriesLine
                                                         : LegendEntry::Kind::kMarker,
                         s.name, s.color, 1.0, s.thickness, false});
  if (entries.empty()) return;
  int text_width = 0;
  for (const LegendEntry& e : entries)
    text_width = std::max(text_width, TextWidth(e.name, kTextScale));
  const int row_height = TextHeight(kTextScale) + 6;
  const int w = 6 + 20 + 6 + text_width + 6, h = 6 + row_height * static_cast<int>(entries.size());
  const int x = f.right - 6 - w, y = f.top + 6;
  image.Fill(x, y, w, h, kWhite);
  image.Fill(x, y, w, 1, kBlack);
  image.Fill(x, y + h - 1, w, 1, kBlack);
  image.Fill(x, y, 1, h, kBlack);
  image.Fill(x + w - 1, y, 1, h, kBlack);
  Frame inside = f;  // swatches are clipped to the legend box, which is within the frame
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const int ry = y + 6 + row_height * static_cast<int>(i);
    const int mid = ry + TextHeight(kTextScale) / 2;
    switch (e.kind) {
      case LegendEntry::Kind::kRegion:
        image.Fill(x + 6, ry, 20, TextHeight(kTextScale), Blend(kWhite, e.color, e.opacity));
        break;
      case LegendEntry::Kind::kLine:
      case LegendEntry::Kind::kSeriesLine: {
        int step = 0;
        DrawLine(image, inside, x + 6, mid, x + 25, mid, e.thickness, e.color, e.dashed, step);
        break;
      }
      case LegendEntry::Kind::kMarker:
        Stamp(image, inside, x + 16, mid, std::max(e.thickness, 3), e.color);
        break;
    }
    DrawText(image, x + 32, ry, e.name, kBlack, kTextScale);
  }
}

}  // namespace

int Frame::Column(double x) const { return static_cast<int>(std::lround(ColumnExact(*this, x))); }
int Frame::Row(double y) const { return static_cast<int>(std::lround(RowExact(*this, y))); }
double Frame::XAt(double column) const {
  return x_min + (column - left) / (right - left) * (x_max - x_min);
}
double Frame::YAt(double row) const {
  return y_min + (bottom - row) / (bottom - top) * (y_max - y_min);
}

std::vector<double> Ticks(double min, double max, int target) {
  std::vector<double> ticks;
  if (!(max > min) || !std::isfinite(min) || !std::isfinite(max) || target < 1) return ticks;
  const double raw = (max - min) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
  for (double k = std::ceil(min / step - 1e-9); k * step <= max + 1e-9 * step; k += 1.0)
    ticks.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);
  return ticks;
}

Frame Layout(const Plot& plot) {
  Frame f;
  std::vector<double> xs, ys;
  for (const Series& s : plot.series) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  for (const ReferenceLine& l : plot.lines) ys.push_back(l.y);
  std::tie(f.x_min, f.x_max) = Range(plot.x, xs);
  std::tie(f.y_min, f.y_max) = Range(plot.y, ys);
  const std::vector<double> y_ticks = Ticks(f.y_min, f.y_max);
  int label_width = 0;
  for (double v : y_ticks)
    label_width = std::max(label_width, TextWidth(TickLabel(v, TickStep(y_ticks)), kTextScale));
  const int text_h = TextHeight(kTextScale);
  f.left = 10 + label_width + 4 + kTickLength;
  f.top = 12 + (plot.title.empty() ? 0 : text_h + 10) + (plot.y.label.empty() ? 0 : text_h + 8);
  f.right = plot.width - 1 - 24;
  f.bottom =
      plot.height - 1 - (kTickLength + 4 + text_h + 8) - (plot.x.label.empty() ? 0 : text_h + 8);
  return f;
}

Image Render(const Plot& plot) {
  if (plot.width < 120 || plot.height < 100)
    throw std::invalid_argument("plot: the image must be at least 120 x 100 pixels");
  for (const Series& s : plot.series)
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot: series '" + s.name + "' has x and y of different sizes");
  const Frame f = Layout(plot);
  Image image(plot.width, plot.height, kWhite);

  // Regions: pixel by pixel, every region at one pixel before the next pixel (so a predicate may
  // cache the evaluation shared by several regions at one point).
  if (!plot.regions.empty())
    for (int row = f.top; row <= f.bottom; ++row)
      for (int col = f.left; col <= f.right; ++col) {
        const double x = f.XAt(col), y = f.YAt(row);
        Rgb c = PixelAt(image, col, row);
        bool changed = false;
        for (const Region& r : plot.regions)
          if (r.inside && r.inside(x, y)) {
            c = Blend(c, r.color, r.opacity);
            changed = true;
          }
        if (changed) SetPixel(image, col, row, c);
      }

  for (const ReferenceLine& l : plot.lines) {
    int step = 0;
    DrawDataSegment(image, f, f.x_min, l.y, f.x_max, l.y, l.thickness, l.color, l.dashed, step);
  }

  for (const Series& s : plot.series) {
    int step = 0;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (s.style == Series::Style::kMarkers) {
        if (s.x[i] < f.x_min || s.x[i] > f.x_max || s.y[i] < f.y_min || s.y[i] > f.y_max) continue;
        Stamp(image, f, f.Column(s.x[i]), f.Row(s.y[i]), s.thickness, s.color);
      } else if (i + 1 < s.x.size() && std::isfinite(s.x[i + 1]) && std::isfinite(s.y[i + 1])) {
        DrawDataSegment(image, f, s.x[i], s.y[i], s.x[i + 1], s.y[i + 1], s.thickness, s.color,
                        false, step);
      } else if (s.x.size() == 1) {
        Stamp(image, f, f.Column(s.x[i]), f.Row(s.y[i]), s.thickness, s.color);
      }
    }
  }

  // Axes frame, ticks and their labels.
  image.Fill(f.left, f.top, f.right - f.left + 1, 1, kBlack);
  image.Fill(f.left, f.bottom, f.right - f.left + 1, 1, kBlack);
  image.Fill(f.left, f.top, 1, f.bottom - f.top + 1, kBlack);
  image.Fill(f.right, f.top, 1, f.bottom - f.top + 1, kBlack);
  const int text_h = TextHeight(kTextScale);
  const std::vector<double> x_ticks = Ticks(f.x_min, f.x_max), y_ticks = Ticks(f.y_min, f.y_max);
  for (double v : x_ticks) {
    const int col = f.Column(v);
    image.Fill(col, f.bottom + 1, 1, kTickLength, kBlack);
    const std::string label = TickLabel(v, TickStep(x_ticks));
    DrawText(image, col - TextWidth(label, kTextScale) / 2 + 1, f.bottom + kTickLength + 4, label,
             kBlack, kTextScale);
  }
  for (double v : y_ticks) {
    const int row = f.Row(v);
    image.Fill(f.left - kTickLength, row, kTickLength, 1, kBlack);
    const std::string label = TickLabel(v, TickStep(y_ticks));
    DrawText(image, f.left - kTickLength - 4 - TextWidth(label, kTextScale) + 2, row - text_h / 2,
             label, kBlack, kTextScale);
  }
  if (!plot.title.empty())
    DrawText(image, (plot.width - TextWidth(plot.title, kTextScale)) / 2, 12, plot.title, kBlack,
             kTextScale);
  if (!plot.x.label.empty())
    DrawText(image, (f.left + f.right - TextWidth(plot.x.label, kTextScale)) / 2,
             f.bottom + kTickLength + 4 + text_h + 8, plot.x.label, kBlack, kTextScale);
  if (!plot.y.label.empty())
    DrawText(image, 10, f.top - text_h - 8, plot.y.label, kBlack, kTextScale);
  if (plot.legend) DrawLegend(image, f, plot);
  return image;
}

void WritePng(const std::string& path, const Plot& plot) {
  WriteFileAtomically(path, EncodePng(Render(plot)));
}

}  // namespace ukemi::plot
