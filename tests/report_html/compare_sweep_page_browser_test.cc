// A comparison's and a sweep's report.html in headless chromium: both strategies on one
// scrubber, the 14-run size budget, the polar map and its links (harness: browser_harness.h).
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
}  // namespace ukemi::browser
