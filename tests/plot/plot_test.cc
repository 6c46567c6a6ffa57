// plot/: the written file is a valid PNG of the stated size (signature, chunk CRCs, IHDR, the
// decompressed image data), and known series, reference lines and regions land on the pixels the
// frame's mapping gives.
#include "plot/plot.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "image/png_writer.h"

namespace ukemi::plot {
namespace {

namespace fs = std::filesystem;

constexpr Rgb kRed{230, 10, 20};
constexpr Rgb kWhite{255, 255, 255};

Rgb PixelAt(const Image& image, int x, int y) {
  const size_t i =
      (static_cast<size_t>(y) * static_cast<size_t>(image.width()) + static_cast<size_t>(x)) * 3;
  return {image.pixels()[i], image.pixels()[i + 1], image.pixels()[i + 2]};
}

int Count(const Image& image, Rgb color) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += PixelAt(image, x, y) == color;
  return n;
}

/// A plot of [0, 1] × [0, 1] without legend or labels.
Plot UnitPlot(int width = 400, int height = 300) {
  Plot p;
  p.width = width;
  p.height = height;
  p.x.min = 0.0;
  p.x.max = 1.0;
  p.y.min = 0.0;
  p.y.max = 1.0;
  p.legend = false;
  return p;
}

// CRC-32 (ISO 3309, as in the PNG specification), computed bit by bit, independent of zlib.
std::uint32_t Crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t Be32(const std::string& s, size_t at) {
  std::uint32_t v = 0;
  for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

struct Chunk {
  std::string type, data;
};

/// The chunks of a PNG file; fails the test on a bad signature, truncation or a CRC mismatch.
std::vector<Chunk> ParsePng(const std::string& png) {
  std::vector<Chunk> chunks;
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = Be32(png, at);
    if (at + 12 + length > png.size()) {
      ADD_FAILURE() << "truncated chunk at " << at;
      break;
    }
    Chunk c{png.substr(at + 4, 4), png.substr(at + 8, length)};
    EXPECT_EQ(Be32(png, at + 8 + length), Crc32(c.type + c.data)) << "CRC of " << c.type;
    chunks.push_back(c);
    at += 12 + length;
  }
  EXPECT_EQ(at, png.size());
  return chunks;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Plot, WritesAValidPngOfTheStatedSize) {
  Plot p = UnitPlot(640, 480);
  p.title = "K-B plane";
  p.x.label = "K [N/m]";
  p.y.label = "B [N*s/m]";
  p.legend = true;
  p.series.push_back({"line", {0.0, 0.5, 1.0}, {0.1, 0.9, 0.3}, kRed});
  const fs::path path = fs::path(::testing::TempDir()) / "ukemi_plot_test" / "plot.png";
  fs::remove_all(path.parent_path());
  WritePng(path.string(), p);
  const std::string png = ReadFile(path);
  const std::vector<Chunk> chunks = ParsePng(png);
  ASSERT_GE(chunks.size(), 3u);
  EXPECT_EQ(chunks.front().type, "IHDR");
  EXPECT_EQ(chunks.back().type, "IEND");
  const std::string& ihdr = chunks.front().data;
  ASSERT_EQ(ihdr.size(), 13u);
  EXPECT_EQ(Be32(ihdr, 0), 640u);
  EXPECT_EQ(Be32(ihdr, 4), 480u);
  EXPECT_EQ(ihdr[8], 8);   // bit depth
  EXPECT_EQ(ihdr[9], 2);   // RGB
  EXPECT_EQ(ihdr[12], 0);  // not interlaced
  // The image data inflate to 480 rows of (filter byte + 640 RGB pixels) equal to Render's.
  std::string idat;
  for (const Chunk& c : chunks)
    if (c.type == "IDAT") idat += c.data;
  std::string raw((1 + 640 * 3) * 480, '\0');
  uLongf size = static_cast<uLongf>(raw.size());
  ASSERT_EQ(
      uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                 reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())),
      Z_OK);
  ASSERT_EQ(size, raw.size());
  const Image image = Render(p);
  for (int y = 0; y < 480; ++y) {
    ASSERT_EQ(raw[static_cast<size_t>(y) * (1 + 640 * 3)], '\0');
    ASSERT_EQ(
        raw.compare(static_cast<size_t>(y) * (1 + 640 * 3) + 1, 640 * 3,
                    reinterpret_cast<const char*>(image.pixels().data()) + y * 640 * 3, 640 * 3),
        0)
        << "row " << y;
  }
  // Atomic: no temporary file left beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(path.parent_path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(Plot, FrameMapsTheRangeLinearlyOntoThePlotArea) {
  const Plot p = UnitPlot();
  const Frame f = Layout(p);
  EXPECT_LT(f.left, f.right);
  EXPECT_LT(f.top, f.bottom);
  EXPECT_EQ(f.Column(0.0), f.left);
  EXPECT_EQ(f.Column(1.0), f.right);
  EXPECT_EQ(f.Row(0.0), f.bottom);
  EXPECT_EQ(f.Row(1.0), f.top);
  EXPECT_NEAR(f.Row(0.5), (f.bottom + f.top) / 2.0, 0.5);
  EXPECT_DOUBLE_EQ(f.XAt(f.left), 0.0);
  EXPECT_DOUBLE_EQ(f.YAt(f.top), 1.0);
}

TEST(Plot, AHorizontalLineIsDrawnOnTheComputedRow) {
  // Anti-aliased lines are drawn where the data map to, unrounded: a y at a row's centre
  // (YAt(row)) colours that row exactly and only it.
  Plot p = UnitPlot();
  const Frame f = Layout(p);  // fixed ranges: the frame does not depend on the series
  const int row = f.Row(0.5);
  const double y = f.YAt(row);
  p.series.push_back({"", {0.0, 1.0}, {y, y}, kRed, Series::Style::kLine, 1});
  const Image image = Render(p);
  // Every column strictly inside the frame, on that row only (the frame's border is drawn last).
  for (int col = f.left + 1; col < f.right; ++col) {
    EXPECT_EQ(PixelAt(image, col, row), kRed) << col;
    EXPECT_EQ(PixelAt(image, col, row - 1), kWhite) << col;
    EXPECT_EQ(PixelAt(image, col, row + 1), kWhite) << col;
  }
  EXPECT_EQ(Count(image, kRed), f.right - f.left - 1);
}

TEST(Plot, ALineBetweenTwoRowsIsSharedByBoth) {
  // Half-way between two rows' centres: both rows get about half the line's coverage (cairo
  // samples coverage on a sub-pixel grid, so not exactly half), the rows beyond none.
  Plot p = UnitPlot();
  const Frame f = Layout(p);
  const int row = f.Row(0.5);
  const double y = (f.YAt(row) + f.YAt(row + 1)) / 2;
  p.series.push_back({"", {0.0, 1.0}, {y, y}, kRed, Series::Style::kLine, 1});
  const Image image = Render(p);
  const int col = f.Column(0.5);
  const Rgb upper = PixelAt(image, col, row), lower = PixelAt(image, col, row + 1);
  auto coverage = [](Rgb c) { return (255.0 - c[1]) / (255.0 - kRed[1]); };
  EXPECT_NEAR(coverage(upper), 0.5, 0.1);
  EXPECT_NEAR(coverage(lower), 0.5, 0.1);
  EXPECT_NEAR(coverage(upper) + coverage(lower), 1.0, 0.03);
  EXPECT_EQ(PixelAt(image, col, row - 1), kWhite);
  EXPECT_EQ(PixelAt(image, col, row + 2), kWhite);
}

TEST(Plot, AThickLineCoversItsRow) {
  Plot p = UnitPlot();
  const Frame f = Layout(p);
  const int row = f.Row(0.25), col = f.Column(0.5);
  const double y = f.YAt(row);
  p.series.push_back({"", {0.0, 1.0}, {y, y}, kRed, Series::Style::kLine, 3});
  const Image image = Render(p);
  for (int dy = -1; dy <= 1; ++dy) EXPECT_EQ(PixelAt(image, col, row + dy), kRed);
  EXPECT_EQ(PixelAt(image, col, row - 2), kWhite);
  EXPECT_EQ(PixelAt(image, col, row + 2), kWhite);
}

TEST(Plot, MarkersColorTheExpectedPixels) {
  Plot p = UnitPlot();
  const std::vector<double> xs{0.25, 0.8, 0.5}, ys{0.75, 0.1, 0.5};
  p.series.push_back({"", xs, ys, kRed, Series::Style::kMarkers, 3});
  p.series.push_back({"", {2.0}, {0.5}, kRed, Series::Style::kMarkers, 3});  // out of range
  const Image image = Render(p);
  const Frame f = Layout(p);
  for (size_t i = 0; i < xs.size(); ++i)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        EXPECT_EQ(PixelAt(image, f.Column(xs[i]) + dx, f.Row(ys[i]) + dy), kRed) << i;
  EXPECT_EQ(Count(image, kRed), 3 * 9);
}

TEST(Plot, AThickDiagonalCoversThePixelsItPassesThrough) {
  // Anti-aliased: the pixels whose centres lie on a 3 px wide line are covered whole (a pixel's
  // corners are within 0.71 px of its centre), the pixels 3 rows off the line are not touched.
  Plot p = UnitPlot();
  p.series.push_back({"", {0.1, 0.9}, {0.2, 0.8}, kRed, Series::Style::kLine, 3});
  const Image image = Render(p);
  const Frame f = Layout(p);
  for (double x : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const double y = 0.2 + (x - 0.1) * 0.75;
    EXPECT_EQ(PixelAt(image, f.Column(x), f.Row(y)), kRed) << x;
    EXPECT_EQ(PixelAt(image, f.Column(x), f.Row(y) - 3), kWhite) << x;
    EXPECT_EQ(PixelAt(image, f.Column(x), f.Row(y) + 3), kWhite) << x;
  }
  // Nothing beyond the round caps (radius 1.5 px).
  EXPECT_EQ(PixelAt(image, f.Column(0.1) - 3, f.Row(0.2)), kWhite);
  EXPECT_EQ(PixelAt(image, f.Column(0.9) + 3, f.Row(0.8)), kWhite);
}

TEST(Plot, LinesAreAntiAliased) {
  // A 1 px line at 37 degrees has partly covered pixels: neither white nor red, but a blend.
  Plot p = UnitPlot();
  p.series.push_back({"", {0.1, 0.9}, {0.2, 0.8}, kRed, Series::Style::kLine, 1});
  const Image image = Render(p);
  int partial = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Rgb c = PixelAt(image, x, y);
      partial += c != kWhite && c != kRed && c[0] >= kRed[0] && c[1] > kRed[1];
    }
  EXPECT_GT(partial, 100);
}

TEST(Plot, AReferenceLineIsDashedAcrossThePlot) {
  Plot p = UnitPlot();
  p.lines.push_back({"limit", 0.2, kRed, true, 1});
  const Image image = Render(p);
  const Frame f = Layout(p);
  const int row = f.Row(0.2);
  int on = 0, off = 0;
  for (int col = f.left + 1; col < f.right; ++col) {
    const bool red = PixelAt(image, col, row) == kRed;
    on += red;
    off += !red;
    EXPECT_EQ(red, (col - f.left) % 12 < 7) << col;
  }
  EXPECT_GT(on, 0);
  EXPECT_GT(off, 0);
  EXPECT_EQ(Count(image, kRed), on);  // nothing off the row
}

TEST(Plot, RegionsShadeWhereTheirPredicateHolds) {
  Plot p = UnitPlot();
  const Rgb orange{255, 160, 60}, blue{40, 90, 220};
  p.regions.push_back({"right", [](double x, double) { return x > 0.5; }, orange, 0.5});
  p.regions.push_back({"top", [](double, double y) { return y > 0.5; }, blue, 0.5});
  const Image image = Render(p);
  const Frame f = Layout(p);
  const Rgb right = PixelAt(image, f.Column(0.75), f.Row(0.25));
  const Rgb top = PixelAt(image, f.Column(0.25), f.Row(0.75));
  const Rgb both = PixelAt(image, f.Column(0.75), f.Row(0.75));
  EXPECT_EQ(PixelAt(image, f.Column(0.25), f.Row(0.25)), kWhite);
  EXPECT_EQ(right, (Rgb{255, 208, 158}));  // half orange over white
  EXPECT_EQ(top, (Rgb{148, 173, 238}));
  EXPECT_EQ(both, (Rgb{148, 149, 189}));  // blue over the orange: overlaps stay distinct
  // The boundary column: x = XAt(col) > 0.5 exactly from the first column right of the middle.
  const int mid = f.Column(0.5);
  EXPECT_EQ(PixelAt(image, mid + 1, f.Row(0.25)), right);
  EXPECT_EQ(PixelAt(image, mid - 1, f.Row(0.25)), kWhite);
}

TEST(Plot, LegendTitleAndLabelsAreDrawn) {
  Plot p = UnitPlot(500, 400);
  const Plot bare = p;
  p.title = "TITLE";
  p.x.label = "X";
  p.y.label = "Y";
  p.legend = true;
  p.series.push_back({"series", {0.0, 1.0}, {0.0, 0.0}, kRed, Series::Style::kLine, 1});
  const Image image = Render(p);
  const Frame f = Layout(p), fb = Layout(bare);
  // Room was made for the title and the axis labels.
  EXPECT_GT(f.top, fb.top);
  EXPECT_LT(f.bottom, fb.bottom);
  int title_ink = 0;
  for (int y = 0; y < f.top - 20; ++y)
    for (int x = 0; x < image.width(); ++x) title_ink += PixelAt(image, x, y) != kWhite;
  EXPECT_GT(title_ink, 0);
  // The legend is outside the plot area, right of it: its swatch is a 22 px red line on a row
  // of its own, beside the frame's top; inside the frame only the series (on the bottom edge,
  // under the frame line) could be red.
  int legend_red = 0, inside_red = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (PixelAt(image, x, y) != kRed) continue;
      if (x > f.right && y >= f.top && y < (f.top + f.bottom) / 2)
        ++legend_red;
      else if (x >= f.left && x <= f.right && y >= f.top && y <= f.bottom)
        ++inside_red;
    }
  EXPECT_EQ(legend_red, 22);
  EXPECT_EQ(inside_red, 0);
  EXPECT_LT(f.right, fb.right);  // room was made for the legend
  // Tick labels on both axes: ink left of the frame and below it.
  int left_ink = 0, below_ink = 0;
  for (int y = f.top; y <= f.bottom; ++y)
    for (int x = 0; x < f.left - 6; ++x) left_ink += PixelAt(image, x, y) != kWhite;
  for (int y = f.bottom + 6; y < image.height(); ++y)
    for (int x = f.left; x <= f.right; ++x) below_ink += PixelAt(image, x, y) != kWhite;
  EXPECT_GT(left_ink, 50);
  EXPECT_GT(below_ink, 50);
}

TEST(Plot, ASeriesClippedByTheYRangeIsMarkedAtTheEdge) {
  // y in [0, 1]; the series peaks at 3 at x = 0.5 and dips to -2 at x = 0.8.
  Plot p = UnitPlot();
  p.series.push_back({"",
                      {0.0, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0},
                      {0.5, 0.5, 3.0, 0.5, 0.5, -2.0, 0.5, 0.5},
                      kRed,
                      Series::Style::kLine,
                      1});
  const Image image = Render(p);
  const Frame f = Layout(p);
  // A filled triangle pointing up, just under the top edge, at the peak's column; one pointing
  // down above the bottom edge at the dip's column. The line itself is 1 px wide and steep
  // there, so 5 px right of it only a mark can be red.
  auto red_near = [&](int col, int row) {
    int n = 0;
    for (int dx = -3; dx <= 3; ++dx) n += PixelAt(image, col + dx, row) == kRed;
    return n;
  };
  EXPECT_GE(red_near(f.Column(0.5), f.top + 6), 4);
  EXPECT_GE(red_near(f.Column(0.8), f.bottom - 6), 4);
  // Nowhere else along the edges.
  EXPECT_EQ(red_near(f.Column(0.2), f.top + 6), 0);
  EXPECT_EQ(red_near(f.Column(0.2), f.bottom - 6), 0);
}

TEST(Plot, TicksAreNiceNumbers) {
  const std::vector<double> unit = Ticks(0.0, 1.0);
  ASSERT_EQ(unit.size(), 6u);
  for (size_t i = 0; i < unit.size(); ++i)
    EXPECT_NEAR(unit[i], 0.2 * static_cast<double>(i), 1e-12);
  EXPECT_EQ(Ticks(0.0, 50.0), (std::vector<double>{0, 10, 20, 30, 40, 50}));
  EXPECT_EQ(Ticks(-0.5, 0.0).front(), -0.5);
  EXPECT_EQ(Ticks(-0.5, 0.0).back(), 0.0);
  EXPECT_TRUE(Ticks(1.0, 1.0).empty());
}

TEST(Plot, AutomaticRangesPadTheData) {
  Plot p;
  p.series.push_back({"", {0.0, 10.0}, {-1.0, 1.0}});
  p.lines.push_back({"", 3.0});
  const Frame f = Layout(p);
  EXPECT_DOUBLE_EQ(f.x_min, -0.5);
  EXPECT_DOUBLE_EQ(f.x_max, 10.5);
  EXPECT_DOUBLE_EQ(f.y_min, -1.2);
  EXPECT_DOUBLE_EQ(f.y_max, 3.2);
}

TEST(Plot, RenderingIsDeterministic) {
  Plot p = UnitPlot();
  p.title = "same";
  p.legend = true;
  p.series.push_back({"a", {0.0, 0.3, 1.0}, {0.2, 0.9, 0.4}, kRed});
  p.regions.push_back({"r", [](double x, double y) { return x * x + y * y < 0.5; }});
  const std::string first = EncodePng(Render(p));
  EXPECT_EQ(first, EncodePng(Render(p)));
  // And the file: written twice, byte-identical.
  const fs::path dir = fs::path(::testing::TempDir()) / "ukemi_plot_determinism";
  fs::remove_all(dir);
  WritePng((dir / "a.png").string(), p);
  WritePng((dir / "b.png").string(), p);
  EXPECT_EQ(ReadFile(dir / "a.png"), ReadFile(dir / "b.png"));
  EXPECT_EQ(ReadFile(dir / "a.png"), first);
}

TEST(Plot, RejectsBadInput) {
  Plot p = UnitPlot(100, 80);
  EXPECT_THROW(Render(p), std::invalid_argument);
  Plot q = UnitPlot();
  q.series.push_back({"bad", {0.0, 1.0}, {0.0}});
  EXPECT_THROW(Render(q), std::invalid_argument);
}

}  // namespace
}  // namespace ukemi::plot
