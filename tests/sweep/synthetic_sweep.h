#pragma once
// Writes the run folders of a made-up sweep (run.json + summary.json per run, no simulation):
// for the merge tests and the merge benchmark. Run i varies push.1.magnitude over `magnitudes`
// and push.1.direction over `directions` (last fastest), and passes when its magnitude is at
// most `pass_up_to` N.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "report/atomic_write.h"
#include "sweep/run_record.h"

namespace ukemi::sweep_test {

struct SyntheticSweep {
  std::string id = "00000000deadbeef";
  std::string scenario = "synthetic";
  size_t magnitudes = 4, directions = 3;
  double pass_up_to = 250;
  size_t runs() const { return magnitudes * directions; }
  double Magnitude(size_t run) const { return 100.0 * static_cast<double>(run / directions + 1); }
  double DirectionDeg(size_t run) const { return 90.0 * static_cast<double>(run % directions); }

  /// Writes run `run` into `dir`/runs/<run>/.
  void Write(const std::string& dir, size_t run) const {
    const std::filesystem::path folder = std::filesystem::path(dir) / "runs" / std::to_string(run);
    RunRecord r;
    r.sweep_id = id;
    r.scenario = scenario;
    r.index = run;
    r.runs = runs();
    r.keys = {"push.1.magnitude", "push.1.direction"};
    r.units = {"N", "rad"};
    const double m = Magnitude(run), d = DirectionDeg(run);
    r.values = {{fmt::format("{:g} N", m), m}, {fmt::format("{:g} deg", d), d * M_PI / 180}};
    r.passed = m <= pass_up_to;
    r.exit_code = r.passed ? 0 : 1;
    const std::string summary = fmt::format(
        R"({{"scenario": "{}", "passed": {}, "complete": true, "expectations": [{{"text": "imu peak < 8 g", "line": 5, "passed": {}, "measured": {}}}], "metrics": {{"imu_peak_mps2": {}, "joint_limit_hits": 0, "first_impact_bodies": ["L_foot", "R_foot"], "rest_time_s": null, "realtime_factor": 1.5}}}})",
        scenario, r.passed, r.passed, m / 10, m / 10);
    WriteFileAtomically((folder / "summary.json").string(), summary);
    WriteRunRecord((folder / "run.json").string(), r);
  }
  void WriteAll(const std::string& dir) const {
    for (size_t i = 0; i < runs(); ++i) Write(dir, i);
  }
};

}  // namespace ukemi::sweep_test
