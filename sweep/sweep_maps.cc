#include "sweep/sweep_maps.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "image/bitmap_font.h"
#include "image/image.h"
#include "image/png_writer.h"
#include "report/atomic_write.h"

namespace ukemi {

namespace {

constexpr size_t kMaxCells = 200;
constexpr Rgb kWhite{255, 255, 255}, kBlack{20, 20, 20}, kGrey{190, 190, 190};
constexpr Rgb kPass{46, 160, 67}, kFail{214, 39, 40};
constexpr int kTextScale = 2;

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
        for (size_t b = 0; b < kMaxCells; ++b)
          labels_.push_back(fmt::format(
              "{:.4g}", lo_ + (static_cast<double>(b) + 0.5) * (hi_ - lo_) / kMaxCells));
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

double MetricOf(const SweepRun& run, const std::string& metric) {
  const nlohmann::ordered_json summary = ReadRunSummary(run);
  if (!summary.is_object() || !summary.contains("metrics"))
    return std::numeric_limits<double>::quiet_NaN();
  const auto& m = summary["metrics"];
  if (!m.contains(metric) || !m[metric].is_number())
    return std::numeric_limits<double>::quiet_NaN();
  return m[metric].get<double>();
}

/// Draws the grid of `colors` (nx × ny, row 0 at the bottom) with ticks, axis names and title.
Image Draw(const Axis& x, const Axis* y, const std::vector<Rgb>& colors, const std::string& title,
           const std::vector<std::pair<Rgb, std::string>>& legend) {
  const int nx = static_cast<int>(x.size()), ny = y ? static_cast<int>(y->size()) : 1;
  const int cw = std::clamp(640 / nx, 2, 48), ch = y ? std::clamp(420 / ny, 2, 48) : 40;
  const int th = TextHeight(kTextScale);
  int ylabel = 0;
  if (y)
    for (const std::string& l : y->labels()) ylabel = std::max(ylabel, TextWidth(l, kTextScale));
  int xlabel = 0;
  for (const std::string& l : x.labels()) xlabel = std::max(xlabel, TextWidth(l, kTextScale));
  int legend_w = 0;
  for (const auto& [c, text] : legend)
    legend_w = std::max(legend_w, 16 + TextWidth(text, kTextScale));
  const int below_title = 8 + th + 6;  // The y axis's name, else the grid.
  const int left = 16 + ylabel, top = below_title + (y ? th + 8 : 0);
  const int width =
      std::max(left + nx * cw + 24 + legend_w + 16, TextWidth(title, kTextScale) + 32);
  const int legend_h = static_cast<int>(legend.size()) * (th + 8);
  const int height = std::max(top + ny * ch + 8 + th + 10 + th + 16, top + legend_h + 8);
  Image img(width, height, kWhite);
  DrawText(img, 16, 8, title, kBlack, kTextScale);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      img.Fill(left + i * cw, top + (ny - 1 - j) * ch, std::max(1, cw - (cw > 4 ? 1 : 0)),
               std::max(1, ch - (ch > 4 ? 1 : 0)), colors[static_cast<size_t>(j * nx + i)]);
  const int bottom = top + ny * ch;
  const int every_x = std::max(1, (xlabel + 8 + cw - 1) / cw);
  for (int i = 0; i < nx; i += every_x) {
    const int cx = left + i * cw + cw / 2;
    img.Fill(cx, bottom, 1, 4, kBlack);
    const std::string& l = x.labels().empty() ? std::string() : x.labels()[static_cast<size_t>(i)];
    DrawText(img, std::max(0, cx - TextWidth(l, kTextScale) / 2), bottom + 6, l, kBlack,
             kTextScale);
  }
  DrawText(img, left, bottom + 6 + th + 8, x.name(), kBlack, kTextScale);
  if (y) {
    const int every_y = std::max(1, (th + 4 + ch - 1) / ch);
    for (int j = 0; j < ny; j += every_y) {
      const int cy = top + (ny - 1 - j) * ch + ch / 2;
      img.Fill(left - 4, cy, 4, 1, kBlack);
      const std::string& l = y->labels()[static_cast<size_t>(j)];
      DrawText(img, left - 6 - TextWidth(l, kTextScale), cy - th / 2, l, kBlack, kTextScale);
    }
    DrawText(img, 16, below_title, y->name(), kBlack, kTextScale);
  }
  int ly = top;
  const int lx = left + nx * cw + 24;
  for (const auto& [color, text] : legend) {
    img.Fill(lx, ly, 10, 10, color);
    DrawText(img, lx + 16, ly, text, kBlack, kTextScale);
    ly += th + 8;
  }
  return img;
}

}  // namespace

std::vector<std::string> WriteSweepMaps(const std::string& dir, const SweepResults& results,
                                        const std::string& metric) {
  if (results.keys.empty() || results.keys.size() > 2 || results.found.empty()) return {};
  const Axis x(results, 0);
  std::optional<Axis> y;
  if (results.keys.size() == 2) y.emplace(results, 1);
  const size_t nx = x.size(), ny = y ? y->size() : 1;
  std::vector<CellState> cells(nx * ny);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SweepRun& run : results.found) {
    const size_t i = x.Cell(run.record.values[0]);
    const size_t j = y ? y->Cell(run.record.values[1]) : 0;
    if (i >= nx || j >= ny) continue;
    CellState& c = cells[j * nx + i];
    ++c.runs;
    c.all_passed = c.all_passed && run.record.passed;
    const double m = MetricOf(run, metric);
    if (std::isfinite(m)) {
      c.metric = std::isnan(c.metric) ? m : std::max(c.metric, m);
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
  }
  std::vector<Rgb> pass(cells.size()), value(cells.size());
  for (size_t k = 0; k < cells.size(); ++k) {
    pass[k] = cells[k].runs == 0 ? kGrey : cells[k].all_passed ? kPass : kFail;
    value[k] = std::isnan(cells[k].metric) ? kGrey
               : hi > lo                   ? Scale((cells[k].metric - lo) / (hi - lo))
                                           : Scale(0.5);
  }
  const std::filesystem::path d(dir);
  std::vector<std::string> written;
  const std::string pass_path = (d / "map_passed.png").string();
  WriteFileAtomically(pass_path,
                      EncodePng(Draw(x, y ? &*y : nullptr, pass, results.scenario + ": pass / fail",
                                     {{kPass, "pass"}, {kFail, "fail"}, {kGrey, "no run"}})));
  written.push_back(pass_path);
  std::vector<std::pair<Rgb, std::string>> legend;
  if (std::isfinite(lo)) {
    for (int s = 4; s >= 0; --s)
      legend.push_back({Scale(s / 4.0), fmt::format("{:.4g}", lo + (hi - lo) * s / 4.0)});
  }
  legend.push_back({kGrey, "none"});
  std::string safe = metric;
  for (char& c : safe)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  const std::string metric_path = (d / ("map_" + safe + ".png")).string();
  WriteFileAtomically(metric_path, EncodePng(Draw(x, y ? &*y : nullptr, value,
                                                  metric + " (largest in each cell)", legend)));
  written.push_back(metric_path);
  return written;
}

}  // namespace ukemi
