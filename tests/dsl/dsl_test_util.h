#pragma once
// Helpers for the scenario-language tests: parse text with the repo's search folders, get the
// formatted diagnostics, make temporary scenario files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "dsl/parse.h"

namespace ukemi::dsl_test {

inline const std::string kRobots = UKEMI_SOURCE_DIR "/robots";
inline const std::string kSharedRobots = UKEMI_SHARED_DIR "/robots";
/// A robot line that resolves through the search folders.
inline const std::string kRobotLine = "robot \"hrp4like/hrp4like.urdf\"\n";

inline ParseOptions Options() {
  ParseOptions o;
  o.search_dirs = {kRobots, kSharedRobots};
  return o;
}

struct Parsed {
  std::optional<Scenario> scenario;
  DiagnosticList diags;
  std::string text() const { return diags.Format(); }
};

inline Parsed Parse(const std::string& text, const ParseOptions& options = Options(),
                    const std::string& file = "t.fall") {
  Parsed p;
  p.scenario = ParseScenarioText(text, file, options, p.diags);
  return p;
}

/// The diagnostics for `text` (a scenario file named t.fall), formatted.
inline std::string Errors(const std::string& text, const ParseOptions& options = Options()) {
  return Parse(text, options).text();
}

/// Parses kRobotLine + `body`; fails the test on any diagnostic.
inline Scenario MustParse(const std::string& body, const ParseOptions& options = Options()) {
  Parsed p = Parse(kRobotLine + body, options);
  EXPECT_TRUE(p.scenario.has_value()) << p.text();
  EXPECT_EQ(p.text(), "");
  return p.scenario ? *p.scenario : Scenario{};
}

/// A fresh folder under the test temp dir, removed with the object.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("ukemi_dsl_" + std::to_string(getpid()) + "_" + std::string(info->test_suite_name()) +
             "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace ukemi::dsl_test
