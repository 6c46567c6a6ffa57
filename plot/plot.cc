#include "plot/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "image/png_writer.h"
#include "plot/canvas.h"
#include "report/atomic_write.h"

namespace ukemi::plot {

namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr double kTitleSize = 16, kLabelSize = 13, kTickSize = 12, kLegendSize = 12;
constexpr int kTickLength = 5;
constexpr int kMargin = 10;
constexpr int kSwatch = 22;  // legend swatch length [px]
// The legend (right of the plot area) takes at most this share of the width; longer names are
// cut with an ellipsis.
constexpr double kMaxLegendShare = 0.32;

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
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\xE2\x88\x92");  // U+2212 MINUS SIGN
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

double ColumnExact(const Frame& f, double x) {
  return f.left + (x - f.x_min) / (f.x_max - f.x_min) * (f.right - f.left);
}
double RowExact(const Frame& f, double y) {
  return f.bottom - (y - f.y_min) / (f.y_max - f.y_min) * (f.bottom - f.top);
}
/// The canvas point at the centre of the pixel (x, y) maps to.
Point At(const Frame& f, double x, double y) {
  return {ColumnExact(f, x) + 0.5, RowExact(f, y) + 0.5};
}

struct LegendEntry {
  enum class Kind { kRegion, kLine, kSeriesLine, kMarker } kind;
  std::string name;
  Rgb color;
  double opacity;
  int thickness;
  bool dashed;
};

std::vector<LegendEntry> LegendEntries(const Plot& plot) {
  std::vector<LegendEntry> entries;
  if (!plot.legend) return entries;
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
  return entries;
}

/// `text` cut (at a UTF-8 character boundary) and ended with "…" to fit `width` at `size`.
std::string Fit(const std::string& text, double size, double width) {
  if (TextWidth(text, size) <= width) return text;
  std::string cut = text;
  while (!cut.empty()) {
    do cut.pop_back();
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80);
    if (!cut.empty()) cut.pop_back();  // the lead byte of that character
    if (TextWidth(cut + "\xE2\x80\xA6", size) <= width) return cut + "\xE2\x80\xA6";
  }
  return "\xE2\x80\xA6";
}

/// The legend's names as drawn and the width of its column [px] (0: no legend).
std::pair<std::vector<std::string>, int> LegendLayout(const Plot& plot,
                                                      const std::vector<LegendEntry>& entries) {
  std::vector<std::string> names;
  if (entries.empty()) return {names, 0};
  const double max_text = kMaxLegendShare * plot.width - (kSwatch + 8 + 2 * 6);
  double text = 0;
  for (const LegendEntry& e : entries) {
    names.push_back(Fit(e.name, kLegendSize, std::max(20.0, max_text)));
    text = std::max(text, TextWidth(names.back(), kLegendSize));
  }
  return {names, static_cast<int>(std::ceil(6 + kSwatch + 8 + text + 6))};
}

void DrawLegend(Canvas& canvas, const Frame& f, const std::vector<LegendEntry>& entries,
                const std::vector<std::string>& names, int width) {
  if (entries.empty()) return;
  const FontMetrics m = Metrics(kLegendSize);
  const double row = std::ceil(m.height()) + 6;
  const double x = f.right + 1 + 12, y = f.top;
  const double h = 6 + row * static_cast<double>(entries.size());
  canvas.StrokeRect(x + 0.5, y + 0.5, width - 1, h - 1, Rgb{160, 160, 160}, 1.0);
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double top = y + 6 + row * static_cast<double>(i);
    const double mid = std::floor(top + m.height() / 2) + 0.5;
    const double sx = x + 6;
    switch (e.kind) {
      case LegendEntry::Kind::kRegion:
        canvas.FillRect(sx, top, kSwatch, std::ceil(m.height()), Blend(kWhite, e.color, e.opacity));
        break;
      case LegendEntry::Kind::kLine:
        canvas.Line({sx, mid}, {sx + kSwatch, mid}, e.color, e.thickness,
                    e.dashed ? std::vector<double>{7, 5} : std::vector<double>{});
        break;
      case LegendEntry::Kind::kSeriesLine:
        canvas.Line({sx, mid}, {sx + kSwatch, mid}, e.color, e.thickness);
        break;
      case LegendEntry::Kind::kMarker: {
        const int t = std::max(e.thickness, 3);
        canvas.FillRect(std::floor(sx + kSwatch / 2.0) - t / 2, std::floor(mid) - t / 2, t, t,
                        e.color);
        break;
      }
    }
    canvas.Text(sx + kSwatch + 8, mid, names[i], kLegendSize, kBlack, HAlign::kLeft,
                VAlign::kMiddle);
  }
}

/// A small triangle on the frame's top (`up`) or bottom edge at column `col`, pointing out of the
/// plot: the series left the y range there.
void ClipMark(Canvas& canvas, const Frame& f, double col, bool up, Rgb color) {
  const double half = 5, depth = 8;
  const double edge = up ? f.top + 1.0 : f.bottom;
  const double inner = up ? edge + depth : edge - depth;
  canvas.FillPolygon({{col - half, inner}, {col + half, inner}, {col, edge}}, color);
}

/// The line series' points as canvas polylines (broken at non-finite points), and where they leave
/// the y range: one mark per excursion, at its extreme point's column.
void DrawLineSeries(Canvas& canvas, const Frame& f, const Series& s,
                    std::vector<std::tuple<double, bool, Rgb>>& marks) {
  std::vector<Point> run;
  auto flush = [&] {
    if (!run.empty()) canvas.Polyline(run, s.color, s.thickness);
    run.clear();
  };
  int side = 0;  // +1 above, -1 below the range in the current excursion, 0 inside
  double extreme = 0, extreme_x = 0;
  auto end_excursion = [&] {
    if (side != 0 && extreme_x >= f.x_min && extreme_x <= f.x_max)
      marks.emplace_back(ColumnExact(f, extreme_x) + 0.5, side > 0, s.color);
    side = 0;
  };
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      end_excursion();
      continue;
    }
    run.push_back(At(f, s.x[i], s.y[i]));
    const int now = s.y[i] > f.y_max ? 1 : s.y[i] < f.y_min ? -1 : 0;
    if (now != side) {
      end_excursion();
      side = now;
      extreme = s.y[i];
      extreme_x = s.x[i];
    } else if (now != 0 && (now > 0 ? s.y[i] > extreme : s.y[i] < extreme)) {
      extreme = s.y[i];
      extreme_x = s.x[i];
    }
  }
  flush();
  end_excursion();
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
  double label_width = 0;
  for (double v : y_ticks)
    label_width = std::max(label_width, TextWidth(TickLabel(v, TickStep(y_ticks)), kTickSize));
  const double tick_h = Metrics(kTickSize).height(), label_h = Metrics(kLabelSize).height();
  const double title_h = Metrics(kTitleSize).height();
  const int legend_w = LegendLayout(plot, LegendEntries(plot)).second;
  f.left = static_cast<int>(std::ceil(kMargin + (plot.y.label.empty() ? 0 : label_h + 6) +
                                      label_width + 4 + kTickLength));
  f.top =
      static_cast<int>(std::ceil(kMargin + (plot.title.empty() ? 0 : title_h + 8) + tick_h / 2));
  f.right = plot.width - 1 - (legend_w > 0 ? legend_w + 12 + kMargin : 2 * kMargin);
  f.bottom = plot.height - 1 -
             static_cast<int>(std::ceil(kTickLength + 3 + tick_h + 4 +
                                        (plot.x.label.empty() ? 0 : label_h + 4) + kMargin / 2));
  return f;
}

Image Render(const Plot& plot) {
  if (plot.width < 120 || plot.height < 100)
    throw std::invalid_argument("plot: the image must be at least 120 x 100 pixels");
  for (const Series& s : plot.series)
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot: series '" + s.name + "' has x and y of different sizes");
  const Frame f = Layout(plot);
  Canvas canvas(plot.width, plot.height, kWhite);
  const std::vector<double> x_ticks = Ticks(f.x_min, f.x_max), y_ticks = Ticks(f.y_min, f.y_max);

  // Regions: pixel by pixel, every region at one pixel before the next pixel (so a predicate may
  // cache the evaluation shared by several regions at one point).
  if (!plot.regions.empty())
    canvas.EditPixels(f.left, f.top, f.right, f.bottom, [&](int col, int row, Rgb& c) {
      const double x = f.XAt(col), y = f.YAt(row);
      for (const Region& r : plot.regions)
        if (r.inside && r.inside(x, y)) c = Blend(c, r.color, r.opacity);
    });

  // The data area: [left, right + 1] × [top, bottom + 1] in canvas units (whole pixels).
  canvas.Clip(f.left, f.top, f.right - f.left + 1, f.bottom - f.top + 1);
  // Reference lines span whole pixels from the frame's left edge: a dash of 7 px on, 5 off,
  // starting at column `left`.
  for (const ReferenceLine& l : plot.lines) {
    const double r = std::floor(RowExact(f, l.y) + 0.5) + 0.5;
    canvas.Line({double(f.left), r}, {f.right + 1.0, r}, l.color, l.thickness,
                l.dashed ? std::vector<double>{7, 5} : std::vector<double>{});
  }
  std::vector<std::tuple<double, bool, Rgb>> marks;
  for (const Series& s : plot.series) {
    if (s.style == Series::Style::kMarkers || s.x.size() == 1) {
      // Squares of thickness × thickness pixels centred on the data's pixel.
      for (size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        if (s.x[i] < f.x_min || s.x[i] > f.x_max || s.y[i] < f.y_min || s.y[i] > f.y_max) continue;
        canvas.FillRect(f.Column(s.x[i]) - s.thickness / 2, f.Row(s.y[i]) - s.thickness / 2,
                        s.thickness, s.thickness, s.color);
      }
    } else {
      DrawLineSeries(canvas, f, s, marks);
    }
  }
  for (const auto& [col, up, color] : marks) ClipMark(canvas, f, col, up, color);
  canvas.ResetClip();

  // Axes frame (1 px on the outermost pixels of the area), ticks and their labels.
  canvas.StrokeRect(f.left + 0.5, f.top + 0.5, f.right - f.left, f.bottom - f.top, kBlack, 1.0);
  for (double v : x_ticks) {
    const double col = f.Column(v) + 0.5;
    canvas.Line({col, f.bottom + 1.0}, {col, f.bottom + 1.0 + kTickLength}, kBlack, 1.0);
    canvas.Text(col, f.bottom + 1.0 + kTickLength + 3, TickLabel(v, TickStep(x_ticks)), kTickSize,
                kBlack, HAlign::kCenter, VAlign::kTop);
  }
  for (double v : y_ticks) {
    const double row = f.Row(v) + 0.5;
    canvas.Line({f.left - 1.0 * kTickLength, row}, {double(f.left), row}, kBlack, 1.0);
    canvas.Text(f.left - kTickLength - 4.0, row, TickLabel(v, TickStep(y_ticks)), kTickSize, kBlack,
                HAlign::kRight, VAlign::kMiddle);
  }
  if (!plot.title.empty())
    canvas.Text(plot.width / 2.0, kMargin, plot.title, kTitleSize, kBlack, HAlign::kCenter,
                VAlign::kTop);
  if (!plot.x.label.empty())
    canvas.Text((f.left + f.right + 1) / 2.0, plot.height - kMargin / 2.0, plot.x.label, kLabelSize,
                kBlack, HAlign::kCenter, VAlign::kBottom);
  if (!plot.y.label.empty())
    canvas.Text(kMargin, (f.top + f.bottom + 1) / 2.0, plot.y.label, kLabelSize, kBlack,
                HAlign::kCenter, VAlign::kTop, std::numbers::pi / 2);
  const std::vector<LegendEntry> entries = LegendEntries(plot);
  const auto [names, legend_w] = LegendLayout(plot, entries);
  DrawLegend(canvas, f, entries, names, legend_w);
  return canvas.ToImage();
}

void WritePng(const std::string& path, const Plot& plot) {
  WriteFileAtomically(path, EncodePng(Render(plot)));
}

}  // namespace ukemi::plot
