// A run's report.html in headless chromium: no external resources, the verdicts against
// summary.json, the scrubber against timeseries.csv, zoom and legend, the screenshot and the
// silhouette against the EGL snapshot (harness: browser_harness.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/report_html/browser_harness.h"

namespace ukemi::browser {
namespace {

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

}  // namespace
}  // namespace ukemi::browser
