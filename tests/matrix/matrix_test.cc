// The safe-fall matrix: every scene of scenes/matrix (three robots × front, back and side falls,
// the 1 m drop, the wall push) under stiff, adaptive and adaptive_mpc. A cell holds when its
// scene's expectations hold, and, for the compliant strategies, when its IMU peak is at most
// stiff's on the same scene. Each cell prints one line: `matrix SCENE STRATEGY real-time xF
// held|FAILED (what failed)`; docs/controller.md "The matrix" reports them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "ukemi/data_dirs.h"
#include "ukemi/loaded_scene.h"
#include "ukemi/simulate.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> MatrixScenes() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(UKEMI_SOURCE_DIR "/scenes/matrix"))
    if (e.path().extension() == ".fall") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class MatrixTest : public testing::TestWithParam<std::string> {};

TEST_P(MatrixTest, EveryCellHolds) {
  const std::string file = UKEMI_SOURCE_DIR "/scenes/matrix/" + GetParam() + ".fall";
  double stiff_imu = 0;
  for (const char* strategy : {"stiff", "adaptive", "adaptive_mpc"}) {
    LoadOptions load;
    load.strategy = strategy;
    const RunResult r = Simulate(LoadScene(file, load));
    ASSERT_TRUE(r.simulated) << strategy << "\n" << r.messages;
    std::string failed;
    for (const ExpectationResult& e : r.report.expectations)
      if (!e.passed) failed += (failed.empty() ? "" : "; ") + e.text + ": " + e.detail;
    const double imu = r.report.metrics.imu_peak_mps2.value_or(0);
    if (std::string(strategy) == "stiff")
      stiff_imu = imu;
    else if (imu > stiff_imu)
      failed += (failed.empty() ? "" : "; ") + std::string("imu peak ") + std::to_string(imu) +
                " m/s^2 above stiff's " + std::to_string(stiff_imu);
    // The real-time factor (simulated over wall time, docs/benchmarks.md "The matrix").
    const double rtf =
        r.report.wall_time_s > 0 ? r.report.sim_time_s / r.report.wall_time_s : 0.0;
    std::cout << "matrix " << GetParam() << " " << strategy << " real-time x" << rtf << " "
              << (failed.empty() ? "held" : "FAILED (" + failed + ")") << "\n";
    EXPECT_TRUE(failed.empty()) << GetParam() << " " << strategy << ": " << failed;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, MatrixTest, testing::ValuesIn(MatrixScenes()),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ukemi
