// report.html in Debian's chromium, headless, from file:// with the network off (docs/outputs.md
// "The report"). The page is `ukemi run --report` of scenes/front_fall.fall with one impossible
// expectation added (imu peak < 1 m/s^2), and `ukemi compare --report` of the same scene; the
// page's self-test mode (#selftest=..., report_html/page.js) moves the scrubber and clicks the
// links, and writes what the page then shows into <pre id="ukemi-selftest">. The oracles are the
// run's own summary.json and timeseries.csv. Screenshots go to UKEMI_TEST_OUTPUT_DIR.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/process_output.h"

namespace ukemi {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test::ReadWholeFile;
using test::ShellQuote;

const fs::path kOut = UKEMI_TEST_OUTPUT_DIR;

/// `command` through /bin/sh, stdout and stderr into files; its exit code (-1: killed).
int Shell(const std::string& command, const fs::path& out, const fs::path& err) {
  const std::string full =
      command + " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null";
  const int status = std::system(full.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// scenes/front_fall.fall in `dir`, its includes made absolute, with `extra` lines appended.
fs::path FrontFallScene(const fs::path& dir, const std::string& extra,
                        const std::string& name = "front_fall_report.fall") {
  const fs::path scenes = fs::path(UKEMI_TEST_SOURCE_DIR) / "scenes";
  std::stringstream in(ReadWholeFile(scenes / "front_fall.fall"));
  std::string text;
  for (std::string line; std::getline(in, line);) {
    const size_t quote = line.find('"');
    if (line.rfind("include", 0) == 0 && quote != std::string::npos && line[quote + 1] != '/')
      line.insert(quote + 1, scenes.string() + "/");
    text += line + "\n";
  }
  const fs::path path = dir / name;
  std::ofstream(path) << text << extra;
  return path;
}

/// The outputs every test reads: made once per process.
struct Runs {
  fs::path run_dir, compare_dir;
  int run_code = -1, compare_code = -1;
  std::string run_err, compare_err;
};

const Runs& TheRuns() {
  static const Runs runs = [] {
    Runs r;
    fs::remove_all(kOut);
    fs::create_directories(kOut);
    const fs::path scene = FrontFallScene(kOut, "expect imu peak < 1 m/s^2\n");
    r.run_dir = kOut / "run";
    r.run_code = Shell(ShellQuote(UKEMI_EXE) + " run " + ShellQuote(scene.string()) +
                           " --report -o " + ShellQuote(r.run_dir.string()),
                       kOut / "run_stdout.txt", kOut / "run_stderr.txt");
    r.run_err = ReadWholeFile(kOut / "run_stderr.txt");
    r.compare_dir = kOut / "compare";
    r.compare_code =
        Shell(ShellQuote(UKEMI_EXE) + " compare " + ShellQuote(scene.string()) +
                  " --strategies stiff,adaptive --report -o " + ShellQuote(r.compare_dir.string()),
              kOut / "compare_stdout.txt", kOut / "compare_stderr.txt");
    r.compare_err = ReadWholeFile(kOut / "compare_stderr.txt");
    return r;
  }();
  return runs;
}

/// Headless chromium on `page` + `fragment` with the network off; `mode` is "--dump-dom" or
/// "--screenshot=FILE". Returns stdout (the DOM after the page's scripts ran).
std::string Chromium(const fs::path& page, const std::string& fragment, const std::string& mode,
                     const std::string& name) {
  const fs::path profile = kOut / ("profile_" + name);
  fs::remove_all(profile);
  const std::string command =
      "timeout -k 5 90 " + ShellQuote(UKEMI_CHROMIUM) +
      " --headless=new --no-sandbox --disable-gpu --use-angle=swiftshader"
      " --enable-unsafe-swiftshader --allow-file-access-from-files --no-first-run"
      " --disable-extensions --disable-background-networking --proxy-server=127.0.0.1:9"
      " --host-resolver-rules=" +
      ShellQuote("MAP * ~NOTFOUND") + " --user-data-dir=" + ShellQuote(profile.string()) +
      " --window-size=1280,900 --hide-scrollbars --virtual-time-budget=10000 " + mode + " " +
      ShellQuote("file://" + fs::absolute(page).string() + fragment);
  const fs::path out = kOut / (name + "_dom.html"), err = kOut / (name + "_chromium.txt");
  const int code = Shell(command, out, err);
  EXPECT_EQ(code, 0) << command << "\n" << ReadWholeFile(err);
  fs::remove_all(profile);
  return ReadWholeFile(out);
}

std::string Unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

/// The text of the element `<pre id="ID"...>` of a dumped DOM; nullopt if absent.
std::optional<std::string> PreText(const std::string& dom, const std::string& id) {
  const std::regex re("<pre id=\"" + id + "\"[^>]*>([^<]*)</pre>");
  std::smatch m;
  if (!std::regex_search(dom, m, re)) return std::nullopt;
  return Unescape(m[1].str());
}

/// The self-test's results; fails the test when absent or when the page had errors.
json SelfTest(const std::string& dom) {
  const std::optional<std::string> text = PreText(dom, "ukemi-selftest");
  if (!text) {
    ADD_FAILURE() << "no self-test output in the DOM:\n" << dom.substr(0, 2000);
    return json::object();
  }
  const json results = json::parse(*text);
  EXPECT_EQ(results["errors"], json::array()) << "JavaScript errors: " << results["errors"];
  const std::optional<std::string> errors = PreText(dom, "ukemi-errors");
  EXPECT_TRUE(errors && errors->empty()) << "errors shown by the page: " << errors.value_or("?");
  return results;
}

/// timeseries.csv as columns by name.
std::map<std::string, std::vector<double>> ReadCsv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t k = 0; k < names.size() && std::getline(row, cell, ','); ++k)
      columns[names[k]].push_back(std::strtod(cell.c_str(), nullptr));
  }
  return columns;
}

/// The index of the sample closest to `t`.
size_t Sample(const std::vector<double>& t, double at) {
  size_t best = 0;
  for (size_t s = 0; s < t.size(); ++s)
    if (std::abs(t[s] - at) < std::abs(t[best] - at)) best = s;
  return best;
}

/// The verdict rows of the page's table number `run`: text, passed, line, measured cell.
struct Row {
  std::string text, measured;
  bool passed = false;
  int line = 0;
};
std::vector<Row> VerdictRows(const std::string& dom, int run) {
  std::vector<Row> rows;
  const std::string table_start =
      "<table class=\"verdicts\" data-run=\"" + std::to_string(run) + "\">";
  const size_t begin = dom.find(table_start);
  if (begin == std::string::npos) return rows;
  const std::string table = dom.substr(begin, dom.find("</table>", begin) - begin);
  const std::regex re(
      "<tr class=\"expectation\" data-index=\"\\d+\" data-passed=\"(true|false)\" "
      "data-line=\"(\\d+)\"><td class=\"text\" title=\"[^\"]*\">([^<]*)</td>.*?"
      "<td class=\"measured\">([^<]*)</td>");
  for (std::sregex_iterator it(table.begin(), table.end(), re), end; it != end; ++it)
    rows.push_back(Row{Unescape((*it)[3].str()), Unescape((*it)[4].str()), (*it)[1] == "true",
                       std::stoi((*it)[2].str())});
  return rows;
}

/// "link:R.I" for the impossible expectation (imu peak < 1 m/s^2) of run R's summary.json.
std::string ImpossibleLink(int run, const json& summary) {
  const json& expectations = summary["expectations"];
  for (size_t i = 0; i < expectations.size(); ++i)
    if (expectations[i]["text"] == "imu peak < 1 m/s^2")
      return "link:" + std::to_string(run) + "." + std::to_string(i);
  ADD_FAILURE() << "no impossible expectation in " << summary;
  return "";
}

void ExpectRowsMatchSummary(const std::vector<Row>& rows, const json& summary) {
  const json& expectations = summary["expectations"];
  ASSERT_EQ(rows.size(), expectations.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("expectation " + std::to_string(i));
    EXPECT_EQ(rows[i].text, expectations[i]["text"].get<std::string>());
    EXPECT_EQ(rows[i].passed, expectations[i]["passed"].get<bool>());
    EXPECT_EQ(rows[i].line, expectations[i]["line"].get<int>());
    if (expectations[i]["measured"].is_number()) {
      const double m = expectations[i]["measured"].get<double>();
      EXPECT_NEAR(std::strtod(rows[i].measured.c_str(), nullptr), m, 1e-3 * std::abs(m) + 1e-9)
          << rows[i].measured;
    } else {
      EXPECT_EQ(rows[i].measured, "–");
    }
  }
}

/// The RGBA pixels of an 8-bit RGB or RGBA, non-interlaced PNG (what chromium writes).
struct Pixels {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};
std::optional<Pixels> ReadPng(const fs::path& path) {
  const std::string s = ReadWholeFile(path);
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(s[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(s[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(s[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(s[at + 3]));
  };
  if (s.size() < 33 || s.compare(1, 3, "PNG") != 0) return std::nullopt;
  Pixels p;
  p.width = static_cast<int>(be32(16));
  p.height = static_cast<int>(be32(20));
  const int depth = s[24], color = s[25], interlace = s[28];
  if (depth != 8 || (color != 2 && color != 6) || interlace != 0) return std::nullopt;
  const size_t channels = color == 6 ? 4 : 3;
  std::string idat;
  for (size_t at = 8; at + 8 <= s.size();) {
    const size_t length = be32(at);
    const std::string type = s.substr(at + 4, 4);
    if (type == "IDAT") idat += s.substr(at + 8, length);
    at += 12 + length;
  }
  const size_t stride = channels * static_cast<size_t>(p.width);
  std::vector<unsigned char> raw((stride + 1) * static_cast<size_t>(p.height));
  uLongf size = raw.size();
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      size != raw.size())
    return std::nullopt;
  std::vector<unsigned char> img(stride * static_cast<size_t>(p.height));
  for (size_t y = 0; y < static_cast<size_t>(p.height); ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= channels ? img[y * stride + x - channels] : 0;
      const int b = y > 0 ? img[(y - 1) * stride + x] : 0;
      const int c = x >= channels && y > 0 ? img[(y - 1) * stride + x - channels] : 0;
      int v = raw[y * (stride + 1) + 1 + x];
      if (filter == 1)
        v += a;
      else if (filter == 2)
        v += b;
      else if (filter == 3)
        v += (a + b) / 2;
      else if (filter == 4) {
        const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      img[y * stride + x] = static_cast<unsigned char>(v & 0xff);
    }
  }
  p.rgba.resize(4 * static_cast<size_t>(p.width) * static_cast<size_t>(p.height));
  for (size_t i = 0; i < static_cast<size_t>(p.width) * static_cast<size_t>(p.height); ++i) {
    for (size_t k = 0; k < 3; ++k) p.rgba[4 * i + k] = img[channels * i + k];
    p.rgba[4 * i + 3] = channels == 4 ? img[channels * i + 3] : 255;
  }
  return p;
}

TEST(ReportPage, RunWritesOnePageWithoutExternalResources) {
  const Runs& r = TheRuns();
  EXPECT_EQ(r.run_code, 1) << r.run_err;  // The impossible expectation fails.
  const fs::path page = r.run_dir / "report.html";
  ASSERT_TRUE(fs::exists(page)) << r.run_err;
  const std::string html = ReadWholeFile(page);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // A 3 s run's page is at most 5 MB (issue 30).
  EXPECT_LE(fs::file_size(page), 5u * 1000 * 1000) << fs::file_size(page);
  std::printf("report.html of a 3 s front_fall run: %ju bytes\n",
              static_cast<std::uintmax_t>(fs::file_size(page)));
}

TEST(ReportPage, VerdictsMatchSummaryAndScrubberMovesTheRobot) {
  const Runs& r = TheRuns();
  const fs::path page = r.run_dir / "report.html";
  ASSERT_TRUE(fs::exists(page)) << r.run_err;
  const json summary = json::parse(ReadWholeFile(r.run_dir / "summary.json"));
  const std::string dom = Chromium(
      page, "#selftest=base:0.5,1.203,2.5;" + ImpossibleLink(0, summary), "--dump-dom", "run");
  const json results = SelfTest(dom);
  ExpectRowsMatchSummary(VerdictRows(dom, 0), summary);

  // The robot's base is where timeseries.csv says (0.1 mm quantum, 5 ms frames interpolated).
  const auto csv = ReadCsv(r.run_dir / "timeseries.csv");
  ASSERT_TRUE(results["base"].is_array());
  ASSERT_EQ(results["base"].size(), 3u);
  for (const json& b : results["base"]) {
    const double t = b["t"].get<double>();
    SCOPED_TRACE("t = " + std::to_string(t));
    EXPECT_NEAR(b["scrubber"].get<double>(), t, 1e-9);
    const size_t s = Sample(csv.at("t_s"), t);
    ASSERT_NEAR(csv.at("t_s")[s], t, 1e-9);
    const json& p = b["runs"][0];
    EXPECT_NEAR(p[0].get<double>(), csv.at("base_x_m")[s], 1e-3);
    EXPECT_NEAR(p[1].get<double>(), csv.at("base_y_m")[s], 1e-3);
    EXPECT_NEAR(p[2].get<double>(), csv.at("base_z_m")[s], 1e-3);
  }

  // The failed expectation's link moves the scrubber to the IMU peak of timeseries.csv.
  const json& link = results["link"];
  ASSERT_TRUE(link.contains("scrubber")) << link;
  const std::vector<double>& t = csv.at("t_s");
  size_t peak = 0;
  double largest = -1;
  for (size_t s = 0; s < t.size(); ++s) {
    const double f =
        std::hypot(csv.at("imu_ax_mps2")[s], csv.at("imu_ay_mps2")[s], csv.at("imu_az_mps2")[s]);
    if (f > largest) {
      largest = f;
      peak = s;
    }
  }
  EXPECT_NEAR(link["time"].get<double>(), t[peak], 1.5e-3);
  EXPECT_NEAR(link["scrubber"].get<double>(), link["time"].get<double>(), 1.5e-3);
  EXPECT_GT(link["time"].get<double>(), 0.5);
}

// The plots zoom together: a drag across the first plot from 1 s to 1.5 s sets every plot's time
// axis to that range, one wheel step back widens it by 1.25 about the middle, Reset zoom restores
// the whole run; none of it moves the scrubber. A click on a legend entry hides its series and a
// second click shows it again, the plot's other series staying visible. Real mouse events on the
// canvases (page.js #selftest=zoom:...;toggle:...).
TEST(ReportPage, PlotsZoomTogetherAndLegendTogglesASeries) {
  const Runs& r = TheRuns();
  const fs::path page = r.run_dir / "report.html";
  ASSERT_TRUE(fs::exists(page)) << r.run_err;
  const std::string dom = Chromium(page, "#selftest=zoom:1,1.5;toggle:0", "--dump-dom", "zoom");
  const json results = SelfTest(dom);
  ASSERT_TRUE(results.contains("zoom")) << results;
  const json& z = results["zoom"];
  const int charts = results["charts"].get<int>();
  EXPECT_GT(charts, 10);
  const double end = z["end"].get<double>(), pixel = z["pixel"].get<double>();
  EXPECT_NEAR(end, 3.0, 0.01);
  EXPECT_GT(pixel, 0.0);
  EXPECT_LT(pixel, 0.02);  // a plot is over 150 px wide
  auto expect_all = [&](const json& ranges, double lo, double hi, double tolerance,
                        const char* what) {
    ASSERT_EQ(ranges.size(), static_cast<size_t>(charts)) << what;
    for (size_t i = 0; i < ranges.size(); ++i) {
      EXPECT_NEAR(ranges[i][0].get<double>(), lo, tolerance) << what << ", plot " << i;
      EXPECT_NEAR(ranges[i][1].get<double>(), hi, tolerance) << what << ", plot " << i;
    }
  };
  // Within two pixels of the dragged times (the drag ends are pixels).
  expect_all(z["drag"], 1.0, 1.5, 2 * pixel, "drag");
  const double lo = z["drag"][0][0].get<double>(), hi = z["drag"][0][1].get<double>();
  const double mid = (1.0 + 1.5) / 2;  // the wheel turned at the middle
  expect_all(z["wheel"], mid - (mid - lo) * 1.25, mid + (hi - mid) * 1.25, 2 * pixel, "wheel");
  expect_all(z["reset"], 0.0, end, 1e-9, "reset");
  EXPECT_DOUBLE_EQ(z["timeAfter"].get<double>(), z["timeBefore"].get<double>());

  ASSERT_TRUE(results.contains("toggle")) << results;
  const json& t = results["toggle"];
  EXPECT_EQ(t["plot"], "imu");
  EXPECT_EQ(t["label"], "|f|");
  EXPECT_GE(t["datasets"].get<int>(), 4);
  EXPECT_TRUE(t["before"].get<bool>());
  EXPECT_TRUE(t["hidden"].get<bool>());
  EXPECT_TRUE(t["again"].get<bool>());
  EXPECT_TRUE(t["othersVisible"].get<bool>());
}

TEST(ReportPage, ScreenshotShowsTheRobot) {
  const Runs& r = TheRuns();
  const fs::path page = r.run_dir / "report.html";
  ASSERT_TRUE(fs::exists(page)) << r.run_err;
  const fs::path shot = kOut / "run_t1.0.png";
  Chromium(page, "#selftest=shot:1.0", "--screenshot=" + ShellQuote(shot.string()), "shot");
  const std::optional<Pixels> p = ReadPng(shot);
  ASSERT_TRUE(p) << shot;
  EXPECT_EQ(p->width, 1280);
  // The robot (hrp4like's visuals) covers a part of the view, which is otherwise background,
  // ground and grid: count the pixels whose colour is none of those (saturated or dark).
  size_t robot = 0;
  for (size_t i = 0; i + 3 < p->rgba.size(); i += 4) {
    const int cr = p->rgba[i], cg = p->rgba[i + 1], cb = p->rgba[i + 2];
    const int hi = std::max({cr, cg, cb}), lo = std::min({cr, cg, cb});
    if (hi - lo > 40 || hi < 60) ++robot;
  }
  EXPECT_GT(robot, 2000u) << "the screenshot shows no robot: " << shot;
}

/// Pixels of a magenta robot (r and b well above g): the EGL snapshot's lit magenta and the
/// page's flat one alike.
std::vector<bool> MagentaMask(const Pixels& p) {
  std::vector<bool> mask(static_cast<size_t>(p.width) * static_cast<size_t>(p.height));
  for (size_t i = 0; i < mask.size(); ++i) {
    const int r = p.rgba[4 * i], g = p.rgba[4 * i + 1], b = p.rgba[4 * i + 2];
    mask[i] = std::min(r, b) - g > 50;
  }
  return mask;
}

// The page's view of the video camera (#selftest=shot:T,video,silhouette) shows the robot
// where `--snapshot T` (engine/render, EGL) does: the same run with the robot's visuals made
// magenta, both images 1280 x 720, silhouettes' IoU >= 0.8.
TEST(ReportPage, SilhouetteMatchesTheEglSnapshot) {
  const Runs& r = TheRuns();
  ASSERT_EQ(r.run_code, 1) << r.run_err;
  const fs::path robot = kOut / "hrp4like_magenta";
  fs::remove_all(robot);
  fs::copy(fs::path(UKEMI_TEST_SOURCE_DIR) / "robots" / "hrp4like", robot,
           fs::copy_options::recursive);
  const std::string urdf = ReadWholeFile(robot / "hrp4like.urdf");
  std::ofstream(robot / "hrp4like.urdf")
      << std::regex_replace(urdf, std::regex("rgba=\"[^\"]*\""), "rgba=\"1 0 1 1\"");
  const fs::path scene = kOut / "magenta.fall";
  std::ofstream(scene) << "include \"" << (kOut / "front_fall_report.fall").string() << "\"\n"
                       << "robot \"" << (robot / "hrp4like.urdf").string()
                       << "\" posture half_sitting\n";
  const fs::path dir = kOut / "magenta";
  const int code = Shell(ShellQuote(UKEMI_EXE) + " run " + ShellQuote(scene.string()) +
                             " --report --snapshot 1.0 -q -o " + ShellQuote(dir.string()),
                         kOut / "magenta_stdout.txt", kOut / "magenta_stderr.txt");
  ASSERT_EQ(code, 1) << ReadWholeFile(kOut / "magenta_stderr.txt");
  if (!fs::exists(dir / "snapshot_1s.png"))
    GTEST_SKIP() << "no EGL snapshot (a build without the renderer, or no EGL device): "
                 << ReadWholeFile(kOut / "magenta_stderr.txt");
  const fs::path shot = kOut / "magenta_page_t1.0.png";
  Chromium(dir / "report.html", "#selftest=shot:1.0,video,silhouette",
           "--window-size=1280,720 --screenshot=" + ShellQuote(shot.string()), "magenta");
  const std::optional<Pixels> page = ReadPng(shot), egl = ReadPng(dir / "snapshot_1s.png");
  ASSERT_TRUE(page) << shot;
  ASSERT_TRUE(egl);
  ASSERT_EQ(page->width, egl->width);
  ASSERT_EQ(page->height, egl->height);
  const std::vector<bool> a = MagentaMask(*page), b = MagentaMask(*egl);
  size_t both = 0, either = 0, in_a = 0, in_b = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i] ? 1 : 0;
    either += a[i] || b[i] ? 1 : 0;
    in_a += a[i] ? 1 : 0;
    in_b += b[i] ? 1 : 0;
  }
  ASSERT_GT(in_b, 5000u) << "the EGL snapshot shows no magenta robot";
  const double iou = static_cast<double>(both) / static_cast<double>(either);
  std::printf("silhouettes at t = 1 s: page %zu px, EGL %zu px, IoU %.3f\n", in_a, in_b, iou);
  EXPECT_GE(iou, 0.8);
}

TEST(ReportPage, CompareShowsBothStrategiesOnOneScrubber) {
  const Runs& r = TheRuns();
  EXPECT_EQ(r.compare_code, 1) << r.compare_err;
  const fs::path page = r.compare_dir / "report.html";
  ASSERT_TRUE(fs::exists(page)) << r.compare_err;
  std::printf("report.html of the stiff,adaptive compare: %ju bytes\n",
              static_cast<std::uintmax_t>(fs::file_size(page)));
  const json first = json::parse(ReadWholeFile(r.compare_dir / "stiff" / "summary.json"));
  const std::string dom = Chromium(page, "#selftest=base:0.5,1.203,2.5;" + ImpossibleLink(0, first),
                                   "--dump-dom", "compare");
  const json results = SelfTest(dom);
  const char* strategies[] = {"stiff", "adaptive"};
  for (int run = 0; run < 2; ++run) {
    SCOPED_TRACE(strategies[run]);
    const fs::path dir = r.compare_dir / strategies[run];
    const json summary = json::parse(ReadWholeFile(dir / "summary.json"));
    EXPECT_EQ(summary["strategy"], strategies[run]);
    ExpectRowsMatchSummary(VerdictRows(dom, run), summary);
    const auto csv = ReadCsv(dir / "timeseries.csv");
    ASSERT_EQ(results["base"].size(), 3u);
    for (const json& b : results["base"]) {
      const size_t s = Sample(csv.at("t_s"), b["t"].get<double>());
      const json& p = b["runs"][run];
      EXPECT_NEAR(p[0].get<double>(), csv.at("base_x_m")[s], 1e-3);
      EXPECT_NEAR(p[1].get<double>(), csv.at("base_y_m")[s], 1e-3);
      EXPECT_NEAR(p[2].get<double>(), csv.at("base_z_m")[s], 1e-3);
    }
  }
  ASSERT_TRUE(results["link"].contains("scrubber")) << results["link"];
  EXPECT_NEAR(results["link"]["scrubber"].get<double>(), results["link"]["time"].get<double>(),
              1.5e-3);
}

// Issue 30's budget: a 14-run comparison's page is at most 25 MB. The page is its scripts and
// style (the same for any number of runs) plus one JSON object per run, so the stiff,adaptive
// comparison's page, with its largest run (adaptive's, which adds K and B) counted 14 times,
// bounds it.
TEST(ReportPage, AFourteenRunComparisonFitsIn25MB) {
  const Runs& r = TheRuns();
  const fs::path page = r.compare_dir / "report.html";
  ASSERT_TRUE(fs::exists(page)) << r.compare_err;
  const std::string html = ReadWholeFile(page);
  const std::string open = "<script type=\"application/json\" id=\"ukemi-data\">";
  const size_t begin = html.find(open);
  ASSERT_NE(begin, std::string::npos);
  const size_t end = html.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  std::string text = html.substr(begin + open.size(), end - begin - open.size());
  const size_t data_bytes = text.size();
  for (size_t at = text.find("<\\/"); at != std::string::npos; at = text.find("<\\/", at))
    text.erase(at + 1, 1);
  const json data = json::parse(text);
  ASSERT_EQ(data["runs"].size(), 2u);
  size_t largest = 0;
  for (const json& run : data["runs"]) {
    const size_t bytes = run.dump().size();
    largest = std::max(largest, bytes);
    std::printf("run %s: %zu bytes of page data (series %zu, replay %zu)\n",
                run["summary"]["strategy"].get<std::string>().c_str(), bytes,
                run["series"].dump().size(), run["replay"].dump().size());
  }
  const size_t rest = html.size() - data_bytes;  // scripts, style, markup
  const size_t fourteen = rest + 14 * largest;
  std::printf("page of 2 runs: %zu bytes; without the runs' data: %zu; 14 runs: %zu bytes\n",
              html.size(), rest, fourteen);
  EXPECT_LE(fourteen, 25u * 1000 * 1000);
}

// `ukemi sweep --report` over a push's direction × magnitude: a polar map of one cell per run
// whose verdict is the run's summary.json's and whose link is a file of that run.
TEST(ReportPage, SweepMapIsPolarAndLinksEachRun) {
  const fs::path scene = FrontFallScene(
      kOut, "vary push.1.direction in {0 deg, 180 deg}\nvary push.1.magnitude in {100 N, 200 N}\n",
      "sweep.fall");
  const fs::path dir = kOut / "sweep";
  fs::remove_all(dir);
  const int code = Shell(ShellQuote(UKEMI_EXE) + " sweep " + ShellQuote(scene.string()) +
                             " --report -q -o " + ShellQuote(dir.string()),
                         kOut / "sweep_stdout.txt", kOut / "sweep_stderr.txt");
  EXPECT_TRUE(code == 0 || code == 1) << ReadWholeFile(kOut / "sweep_stderr.txt");
  const fs::path page = dir / "report.html";
  ASSERT_TRUE(fs::exists(page)) << ReadWholeFile(kOut / "sweep_stderr.txt");
  const std::string dom = Chromium(page, "#selftest", "--dump-dom", "sweep");
  const json results = SelfTest(dom);
  EXPECT_EQ(results["map"], "polar");
  EXPECT_EQ(results["cells"], 4);
  const std::regex cell(
      "class=\"cell\" data-passed=\"(\\w+)\" data-runs=\"([0-9,]+)\" data-link=\"([^\"]*)\"");
  int cells = 0;
  for (std::sregex_iterator it(dom.begin(), dom.end(), cell), end; it != end; ++it, ++cells) {
    const std::string runs = (*it)[2].str(), link = (*it)[3].str();
    SCOPED_TRACE("cell of run " + runs);
    ASSERT_EQ(runs.find(','), std::string::npos);  // One run per cell in a 2 x 2 sweep.
    const fs::path summary = dir / "runs" / runs / "summary.json";
    ASSERT_TRUE(fs::exists(summary));
    EXPECT_EQ((*it)[1].str(),
              json::parse(ReadWholeFile(summary))["passed"].get<bool>() ? "passed" : "failed");
    EXPECT_TRUE(fs::exists(dir / link)) << link;
    EXPECT_EQ(fs::path(link).parent_path(), fs::path("runs") / runs);
  }
  EXPECT_EQ(cells, 4);

  // A run folder that holds a page: after `ukemi merge --report`, that run's cell links to its
  // report.html, the others still to their summary.json. (The page put there is the run test's:
  // a sweep keeps no pages by itself.)
  fs::copy_file(TheRuns().run_dir / "report.html", dir / "runs" / "0" / "report.html",
                fs::copy_options::overwrite_existing);
  const int merged =
      Shell(ShellQuote(UKEMI_EXE) + " merge " + ShellQuote(dir.string()) + " --report -q",
            kOut / "merge_stdout.txt", kOut / "merge_stderr.txt");
  EXPECT_TRUE(merged == 0 || merged == 1) << ReadWholeFile(kOut / "merge_stderr.txt");
  const std::string again = Chromium(page, "#selftest", "--dump-dom", "sweep_pages");
  SelfTest(again);
  std::map<std::string, std::string> links;
  for (std::sregex_iterator it(again.begin(), again.end(), cell), end; it != end; ++it)
    links[(*it)[2].str()] = (*it)[3].str();
  ASSERT_EQ(links.size(), 4u);
  for (const auto& [run, link] : links) {
    SCOPED_TRACE("cell of run " + run);
    EXPECT_EQ(link, "runs/" + run + (run == "0" ? "/report.html" : "/summary.json"));
    EXPECT_TRUE(fs::exists(dir / link));
  }
}

}  // namespace
}  // namespace ukemi
