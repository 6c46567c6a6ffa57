#pragma once
// report.html in Debian's chromium, headless, from file:// with the network off (docs/outputs.md
// "The report"). The page is `ukemi run --report` of scenes/front_fall.fall with one impossible
// expectation added (imu peak < 1 m/s^2), and `ukemi compare --report` of the same scene; the
// page's self-test mode (#selftest=..., report_html/page.js) moves the scrubber and clicks the
// links, and writes what the page then shows into <pre id="ukemi-selftest">. The oracles are the
// run's own summary.json and timeseries.csv. Screenshots go to UKEMI_TEST_OUTPUT_DIR.
//
// The harness shared by the browser tests: the runs the pages show (made once per process),
// chromium, the DOM readers and the oracles. Tests: run_page_browser_test.cc (a run's page),
// compare_sweep_page_browser_test.cc (a comparison's and a sweep's).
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
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/process_output.h"

namespace ukemi::browser {
namespace fs = std::filesystem;
using nlohmann::json;
using test::ReadWholeFile;
using test::ShellQuote;

inline const fs::path kOut = UKEMI_TEST_OUTPUT_DIR;

/// `command` through /bin/sh, stdout and stderr into files; its exit code (-1: killed).
inline int Shell(const std::string& command, const fs::path& out, const fs::path& err) {
  const std::string full =
      command + " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null";
  const int status = std::system(full.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// scenes/front_fall.fall in `dir`, its includes made absolute, with `extra` lines appended.
inline fs::path FrontFallScene(const fs::path& dir, const std::string& extra,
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

inline const Runs& TheRuns() {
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
inline std::string Chromium(const fs::path& page, const std::string& fragment,
                            const std::string& mode, const std::string& name) {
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

inline std::string Unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

/// The text of the element `<pre id="ID"...>` of a dumped DOM; nullopt if absent.
inline std::optional<std::string> PreText(const std::string& dom, const std::string& id) {
  const std::regex re("<pre id=\"" + id + "\"[^>]*>([^<]*)</pre>");
  std::smatch m;
  if (!std::regex_search(dom, m, re)) return std::nullopt;
  return Unescape(m[1].str());
}

/// The self-test's results; fails the test when absent or when the page had errors.
inline json SelfTest(const std::string& dom) {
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
inline std::map<std::string, std::vector<double>> ReadCsv(const fs::path& path) {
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
inline size_t Sample(const std::vector<double>& t, double at) {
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
inline std::vector<Row> VerdictRows(const std::string& dom, int run) {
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
inline std::string ImpossibleLink(int run, const json& summary) {
  const json& expectations = summary["expectations"];
  for (size_t i = 0; i < expectations.size(); ++i)
    if (expectations[i]["text"] == "imu peak < 1 m/s^2")
      return "link:" + std::to_string(run) + "." + std::to_string(i);
  ADD_FAILURE() << "no impossible expectation in " << summary;
  return "";
}

inline void ExpectRowsMatchSummary(const std::vector<Row>& rows, const json& summary) {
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
inline std::optional<Pixels> ReadPng(const fs::path& path) {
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

}  // namespace ukemi::browser
