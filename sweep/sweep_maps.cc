#include "sweep/sweep_maps.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>

#include "image/png_writer.h"
#include "plot/canvas.h"
#include "report/atomic_write.h"

namespace ukemi {

namespace {

using plot::Canvas;
using plot::HAlign;
using plot::Point;
using plot::VAlign;

constexpr size_t kMaxCells = 200;
constexpr Rgb kWhite{255, 255, 255}, kBlack{20, 20, 20}, kGrey{190, 190, 190};
constexpr Rgb kRingGrey{215, 215, 215};
constexpr Rgb kPass{46, 160, 67}, kFail{214, 39, 40};
constexpr double kTitleSize = 15, kTextSize = 12;
constexpr double kPi = std::numbers::pi;

/// The cells along one varied key.
class Axis {
 public:
  Axis(const SweepResults& results, size_t key) : name_(results.keys[key]) {
    numeric_ = true;
    for (const SweepRun& r : results.found)
      numeric_ = numeric_ && std::isfinite(r.record.values[key].si);
    if (numeric_) {
      std::map<double, std::string> distinct;
      for (const SweepRun& r : results.found)
        distinct.emplace(r.record.values[key].si, r.record.values[key].text);
      if (distinct.size() > kMaxCells) {
        lo_ = distinct.begin()->first;
        hi_ = distinct.rbegin()->first;
        for (size_t b = 0; b < kMaxCells; ++b) {
          const double mid = lo_ + (static_cast<double>(b) + 0.5) * (hi_ - lo_) / kMaxCells;
          values_.push_back(mid);
          labels_.push_back(fmt::format("{:.4g}", mid));
        }
        binned_ = true;
        if (!results.units[key].empty()) name_ += " [" + results.units[key] + "]";
      } else {
        for (const auto& [si, text] : distinct) {
          values_.push_back(si);
          labels_.push_back(text);
        }
      }
    } else {
      for (const SweepRun& r : results.found) {
        const std::string& t = r.record.values[key].text;
        if (std::find(labels_.begin(), labels_.end(), t) == labels_.end()) labels_.push_back(t);
      }
    }
  }
  size_t size() const { return std::max<size_t>(1, labels_.size()); }
  const std::string& name() const { return name_; }
  const std::vector<std::string>& labels() const { return labels_; }
  std::string Label(size_t i) const { return i < labels_.size() ? labels_[i] : std::string(); }
  bool numeric() const { return numeric_; }
  /// The SI value of cell i (numeric axes; a bin's middle when binned).
  double Value(size_t i) const { return i < values_.size() ? values_[i] : 0.0; }
  size_t Cell(const VariationValue& v) const {
    if (!numeric_)
      return static_cast<size_t>(std::find(labels_.begin(), labels_.end(), v.text) -
                                 labels_.begin());
    if (binned_) {
      const double f = (v.si - lo_) / (hi_ - lo_);
      return std::min(kMaxCells - 1, static_cast<size_t>(std::max(0.0, f * kMaxCells)));
    }
    return static_cast<size_t>(std::lower_bound(values_.begin(), values_.end(), v.si) -
                               values_.begin());
  }

 private:
  std::string name_;
  bool numeric_ = false, binned_ = false;
  double lo_ = 0, hi_ = 0;
  std::vector<double> values_;
  std::vector<std::string> labels_;
};

struct CellState {
  int runs = 0;
  bool all_passed = true;
  double metric = std::numeric_limits<double>::quiet_NaN();
};

Rgb Scale(double f) {
  // Dark blue → teal → green → yellow (viridis-like anchors).
  static const Rgb kStops[] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  f = std::clamp(f, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(f));
  const double t = f - i;
  Rgb c;
  for (int k = 0; k < 3; ++k)
    c[static_cast<size_t>(k)] = static_cast<std::uint8_t>(std::lround(
        kStops[i][static_cast<size_t>(k)] * (1 - t) + kStops[i + 1][static_cast<size_t>(k)] * t));
  return c;
}

/// Text colour readable on `c`.
Rgb On(Rgb c) { return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2] > 150 ? kBlack : kWhite; }

double MetricOf(const SweepRun& run, const std::string& metric) {
  const nlohmann::ordered_json summary = ReadRunSummary(run);
  if (!summary.is_object() || !summary.contains("metrics"))
    return std::numeric_limits<double>::quiet_NaN();
  const auto& m = summary["metrics"];
  if (!m.contains(metric) || !m[metric].is_number())
    return std::numeric_limits<double>::quiet_NaN();
  return m[metric].get<double>();
}

/// What one map shows: a colour and (the metric map) a value per cell (nx × ny, i + j·nx).
struct MapContent {
  std::string title;
  std::vector<Rgb> colors;
  std::vector<std::string> values;  ///< Drawn in the cell when it fits; "" none.
  std::vector<std::pair<Rgb, std::string>> legend;
};

/// The legend column at (x, y): a swatch and a text per entry.
void DrawLegend(Canvas& c, double x, double y, const std::vector<std::pair<Rgb, std::string>>& l) {
  const double row = std::ceil(plot::Metrics(kTextSize).height()) + 6;
  for (const auto& [color, text] : l) {
    c.FillRect(x, y, 12, 12, color);
    c.Text(x + 18, y + 6, text, kTextSize, kBlack, HAlign::kLeft, VAlign::kMiddle);
    y += row;
  }
}

double LegendWidth(const std::vector<std::pair<Rgb, std::string>>& l) {
  double w = 0;
  for (const auto& [color, text] : l) w = std::max(w, 18 + plot::TextWidth(text, kTextSize));
  return w;
}

/// The grid: the first key across, the second (if any) up, the cells' values as tick labels.
SweepMapImage DrawGrid(const Axis& x, const Axis* y, const MapContent& m) {
  const int nx = static_cast<int>(x.size()), ny = y ? static_cast<int>(y->size()) : 1;
  const int cw = std::clamp(640 / nx, 3, 48), ch = y ? std::clamp(420 / ny, 3, 48) : 40;
  const plot::FontMetrics fm = plot::Metrics(kTextSize), tm = plot::Metrics(kTitleSize);
  const double th = std::ceil(fm.height());
  double ylabel = 0, xlabel = 0;
  if (y)
    for (const std::string& l : y->labels())
      ylabel = std::max(ylabel, plot::TextWidth(l, kTextSize));
  for (const std::string& l : x.labels()) xlabel = std::max(xlabel, plot::TextWidth(l, kTextSize));
  const double legend_w = LegendWidth(m.legend);
  const int title_h = static_cast<int>(std::ceil(10 + tm.height() + 8));
  // The second key's name above the grid, left-aligned (a grid may be one row high).
  const int left = static_cast<int>(std::ceil(16 + ylabel + 8));
  const int top = title_h + 4 + (y ? static_cast<int>(th) + 8 : 0);
  const int bottom = top + ny * ch;
  const int width = static_cast<int>(std::ceil(std::max<double>(
      {left + nx * cw + 24 + legend_w + 16, plot::TextWidth(m.title, kTitleSize) + 32,
       y ? plot::TextWidth(y->name() + " \xE2\x86\x91", kTextSize) + 32 : 0.0})));
  const int legend_h = static_cast<int>(m.legend.size() * (th + 6));
  const int height = std::max(bottom + 6 + static_cast<int>(2 * th) + 20, top + legend_h + 8);
  Canvas c(width, height, kWhite);
  c.Text(16, 10, m.title, kTitleSize, kBlack, HAlign::kLeft, VAlign::kTop);
  SweepMapImage out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(j * nx + i);
      const int px = left + i * cw, py = top + (ny - 1 - j) * ch;
      const int gap = cw > 6 && ch > 6 ? 1 : 0;
      c.FillRect(px, py, cw - gap, ch - gap, m.colors[k]);
      out.cell_centres[x.Label(static_cast<size_t>(i)) + "|" +
                       (y ? y->Label(static_cast<size_t>(j)) : std::string())] = {px + cw / 2,
                                                                                  py + ch / 2};
      if (!m.values[k].empty() && plot::TextWidth(m.values[k], kTextSize) + 4 < cw && th + 2 < ch)
        c.Text(px + cw / 2.0, py + ch / 2.0, m.values[k], kTextSize, On(m.colors[k]),
               HAlign::kCenter, VAlign::kMiddle);
    }
  // Ticks at the cells' middles, labelled with their values; every k-th when they would touch.
  const int every_x = std::max(1, static_cast<int>(std::ceil((xlabel + 8) / cw)));
  for (int i = 0; i < nx; i += every_x) {
    const double cx = left + i * cw + cw / 2.0;
    c.Line({cx, double(bottom)}, {cx, bottom + 5.0}, kBlack, 1.0);
    c.Text(cx, bottom + 7, x.Label(static_cast<size_t>(i)), kTextSize, kBlack, HAlign::kCenter,
           VAlign::kTop);
  }
  c.Text(left + nx * cw / 2.0, bottom + 7 + th + 6, x.name(), kTextSize, kBlack, HAlign::kCenter,
         VAlign::kTop);
  if (y) {
    const int every_y = std::max(1, static_cast<int>(std::ceil((th + 4) / ch)));
    for (int j = 0; j < ny; j += every_y) {
      const double cy = top + (ny - 1 - j) * ch + ch / 2.0;
      c.Line({left - 5.0, cy}, {double(left), cy}, kBlack, 1.0);
      c.Text(left - 7, cy, y->Label(static_cast<size_t>(j)), kTextSize, kBlack, HAlign::kRight,
             VAlign::kMiddle);
    }
    c.Text(16, title_h + 4, y->name() + " \xE2\x86\x91", kTextSize, kBlack, HAlign::kLeft,
           VAlign::kTop);
  }
  DrawLegend(c, left + nx * cw + 24, top, m.legend);
  out.image = c.ToImage();
  return out;
}

/// The polar map: `angle` (a direction in rad, counter-clockwise from +x) as the angle, `ring`
/// (a numeric key) as the radius, one ring per value from the inside out.
SweepMapImage DrawPolar(const Axis& angle, const Axis& ring, bool angle_first,
                        const MapContent& m) {
  const size_t na = angle.size(), nr = ring.size();
  std::vector<double> dirs(na);
  for (size_t i = 0; i < na; ++i) dirs[i] = std::remainder(angle.Value(i), 2 * kPi);
  // Each sector spans half the smallest angular gap to a neighbour on either side.
  std::vector<double> sorted = dirs;
  std::sort(sorted.begin(), sorted.end());
  double gap = 2 * kPi, widest = 0, widest_at = -kPi / 2;
  for (size_t i = 0; i < sorted.size(); ++i) {
    const double next = i + 1 < sorted.size() ? sorted[i + 1] : sorted[0] + 2 * kPi;
    gap = std::min(gap, next - sorted[i]);
    if (next - sorted[i] > widest) {
      widest = next - sorted[i];
      widest_at = sorted[i] + widest / 2;
    }
  }
  const double half = std::min(gap, kPi / 1.5) / 2;
  const plot::FontMetrics fm = plot::Metrics(kTextSize), tm = plot::Metrics(kTitleSize);
  const double th = std::ceil(fm.height());
  double dir_label = 0;
  for (const std::string& l : angle.labels())
    dir_label = std::max(dir_label, plot::TextWidth(l, kTextSize));
  const double R1 = 230, R0 = 36, dr = (R1 - R0) / static_cast<double>(nr);
  const double side = R1 + 10 + dir_label + 12;  // room for the direction labels
  const double legend_w = LegendWidth(m.legend);
  const double title_h = std::ceil(10 + tm.height() + 8);
  const Point centre{std::ceil(12 + side) + 0.5,
                     std::ceil(title_h + 2 * th + 12 + th + 10 + R1) + 0.5};
  const int width = static_cast<int>(std::ceil(
      std::max(centre.x + side + 24 + legend_w + 16, plot::TextWidth(m.title, kTitleSize) + 32)));
  const int height = static_cast<int>(std::ceil(centre.y + R1 + 10 + th + 12));
  Canvas c(width, height, kWhite);
  c.Text(16, 10, m.title, kTitleSize, kBlack, HAlign::kLeft, VAlign::kTop);
  c.Text(16, title_h, "angle: " + angle.name() + " (0 = +x, counter-clockwise)", kTextSize, kBlack,
         HAlign::kLeft, VAlign::kTop);
  c.Text(16, title_h + th + 2, "rings: " + ring.name() + ", from the centre out", kTextSize, kBlack,
         HAlign::kLeft, VAlign::kTop);
  // Every ring's edges all around, under the cells, so a ring reads as a ring between sectors.
  for (size_t j = 0; j <= nr; ++j)
    if (nr <= 40 || j == 0 || j == nr)
      c.StrokeCircle(centre, R0 + dr * static_cast<double>(j), kRingGrey, 1.0);
  SweepMapImage out;
  out.polar = true;
  for (size_t i = 0; i < na; ++i)
    for (size_t j = 0; j < nr; ++j) {
      const size_t k = angle_first ? j * na + i : i * nr + j;
      const double r0 = R0 + dr * static_cast<double>(j), r1 = r0 + dr;
      c.FillSector(centre, r0, r1, dirs[i] - half, dirs[i] + half, m.colors[k], dr > 4 ? 1.0 : 0.0,
                   kWhite);
      const double rm = (r0 + r1) / 2;
      const Point mid{centre.x + rm * std::cos(dirs[i]), centre.y - rm * std::sin(dirs[i])};
      const std::string key =
          angle_first ? angle.Label(i) + "|" + ring.Label(j) : ring.Label(j) + "|" + angle.Label(i);
      out.cell_centres[key] = {static_cast<int>(std::floor(mid.x)),
                               static_cast<int>(std::floor(mid.y))};
      if (!m.values[k].empty() && th + 2 < dr &&
          plot::TextWidth(m.values[k], kTextSize) + 6 < 2 * half * r0)
        c.Text(mid.x, mid.y, m.values[k], kTextSize, On(m.colors[k]), HAlign::kCenter,
               VAlign::kMiddle);
    }
  // Direction ticks and labels outside the outer ring (every k-th when they would touch).
  const double spacing = gap * (R1 + 10);
  const size_t every_a =
      std::max<size_t>(1, static_cast<size_t>(std::ceil((dir_label + 6) / spacing)));
  std::vector<size_t> order(na);
  for (size_t i = 0; i < na; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dirs[a] < dirs[b]; });
  for (size_t n = 0; n < na; n += every_a) {
    const size_t i = order[n];
    const double a = dirs[i], ca = std::cos(a), sa = std::sin(a);
    c.Line({centre.x + R1 * ca, centre.y - R1 * sa},
           {centre.x + (R1 + 6) * ca, centre.y - (R1 + 6) * sa}, kBlack, 1.0);
    const HAlign h = ca > 0.3 ? HAlign::kLeft : ca < -0.3 ? HAlign::kRight : HAlign::kCenter;
    const VAlign v = sa > 0.3 ? VAlign::kBottom : sa < -0.3 ? VAlign::kTop : VAlign::kMiddle;
    c.Text(centre.x + (R1 + 10) * ca, centre.y - (R1 + 10) * sa, angle.Label(i), kTextSize, kBlack,
           h, v);
  }
  // Ring labels along the middle of the widest gap between directions (over the cells when there
  // is no gap), every k-th when they would touch.
  const size_t every_r = std::max<size_t>(1, static_cast<size_t>(std::ceil((th + 2) / dr)));
  const double la = na > 1 ? widest_at : dirs[0] + kPi;
  for (size_t j = 0; j < nr; j += every_r) {
    const double rm = R0 + dr * (static_cast<double>(j) + 0.5);
    c.Text(centre.x + rm * std::cos(la), centre.y - rm * std::sin(la), ring.Label(j), kTextSize,
           kBlack, HAlign::kCenter, VAlign::kMiddle);
  }
  DrawLegend(c, centre.x + side + 24, title_h, m.legend);
  out.image = c.ToImage();
  return out;
}

/// The direction key (a push's direction in rad with at least two values) and the other,
/// numeric, key of a two-key sweep: drawn polar. nullopt: a grid.
std::optional<std::pair<size_t, size_t>> PolarKeys(const SweepResults& results, const Axis& first,
                                                   const Axis& second) {
  if (results.keys.size() != 2) return std::nullopt;
  const Axis* axes[2] = {&first, &second};
  for (size_t d = 0; d < 2; ++d) {
    const std::string& key = results.keys[d];
    const bool direction = key.size() >= 9 && key.compare(key.size() - 9, 9, "direction") == 0 &&
                           results.units[d] == "rad";
    if (direction && axes[d]->numeric() && axes[d]->size() >= 2 && axes[1 - d]->numeric())
      return std::make_pair(d, 1 - d);
  }
  return std::nullopt;
}

struct Maps {
  std::optional<Axis> x, y;
  std::vector<CellState> cells;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
};

Maps Collect(const SweepResults& results, const std::string& metric) {
  Maps m;
  m.x.emplace(results, 0);
  if (results.keys.size() == 2) m.y.emplace(results, 1);
  const size_t nx = m.x->size(), ny = m.y ? m.y->size() : 1;
  m.cells.resize(nx * ny);
  for (const SweepRun& run : results.found) {
    const size_t i = m.x->Cell(run.record.values[0]);
    const size_t j = m.y ? m.y->Cell(run.record.values[1]) : 0;
    if (i >= nx || j >= ny) continue;
    CellState& c = m.cells[j * nx + i];
    ++c.runs;
    c.all_passed = c.all_passed && run.record.passed;
    const double v = MetricOf(run, metric);
    if (std::isfinite(v)) {
      c.metric = std::isnan(c.metric) ? v : std::max(c.metric, v);
      m.lo = std::min(m.lo, v);
      m.hi = std::max(m.hi, v);
    }
  }
  return m;
}

SweepMapImage Draw(const SweepResults& results, const Maps& maps, const MapContent& content) {
  if (const auto polar = maps.y ? PolarKeys(results, *maps.x, *maps.y) : std::nullopt) {
    const Axis& a = polar->first == 0 ? *maps.x : *maps.y;
    const Axis& r = polar->first == 0 ? *maps.y : *maps.x;
    return DrawPolar(a, r, polar->first == 0, content);
  }
  return DrawGrid(*maps.x, maps.y ? &*maps.y : nullptr, content);
}

MapContent PassContent(const SweepResults& results, const Maps& maps) {
  MapContent c;
  c.title = results.scenario + ": pass / fail";
  for (const CellState& s : maps.cells) {
    c.colors.push_back(s.runs == 0 ? kGrey : s.all_passed ? kPass : kFail);
    c.values.emplace_back();
  }
  c.legend = {{kPass, "pass"}, {kFail, "fail"}, {kGrey, "no run"}};
  return c;
}

MapContent MetricContent(const Maps& maps, const std::string& metric) {
  MapContent c;
  c.title = metric + " (largest in each cell)";
  for (const CellState& s : maps.cells) {
    const bool none = std::isnan(s.metric);
    c.colors.push_back(none                ? kGrey
                       : maps.hi > maps.lo ? Scale((s.metric - maps.lo) / (maps.hi - maps.lo))
                                           : Scale(0.5));
    c.values.push_back(none ? std::string() : fmt::format("{:.3g}", s.metric));
  }
  if (std::isfinite(maps.lo))
    for (int s = 4; s >= 0; --s)
      c.legend.push_back(
          {Scale(s / 4.0), fmt::format("{:.4g}", maps.lo + (maps.hi - maps.lo) * s / 4.0)});
  c.legend.push_back({kGrey, "none"});
  return c;
}

}  // namespace

std::optional<SweepMapImage> DrawSweepMap(const SweepResults& results, const std::string& metric,
                                          bool pass_map) {
  if (results.keys.empty() || results.keys.size() > 2 || results.found.empty()) return std::nullopt;
  const Maps maps = Collect(results, metric);
  return Draw(results, maps, pass_map ? PassContent(results, maps) : MetricContent(maps, metric));
}

std::vector<std::string> WriteSweepMaps(const std::string& dir, const SweepResults& results,
                                        const std::string& metric) {
  if (results.keys.empty() || results.keys.size() > 2 || results.found.empty()) return {};
  const Maps maps = Collect(results, metric);
  const std::filesystem::path d(dir);
  std::vector<std::string> written;
  const std::string pass_path = (d / "map_passed.png").string();
  WriteFileAtomically(pass_path, EncodePng(Draw(results, maps, PassContent(results, maps)).image));
  written.push_back(pass_path);
  std::string safe = metric;
  for (char& c : safe)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  const std::string metric_path = (d / ("map_" + safe + ".png")).string();
  WriteFileAtomically(metric_path,
                      EncodePng(Draw(results, maps, MetricContent(maps, metric)).image));
  written.push_back(metric_path);
  return written;
}

}  // namespace ukemi
