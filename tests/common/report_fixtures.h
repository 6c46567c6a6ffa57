#pragma once
// A RunReport with one passing and one failing expectation, for the report writer tests.
#include "expect/evaluate_expectations.h"
#include "report/run_report.h"
#include "tests/common/recording_fixtures.h"

namespace ukemi::testing {

inline RunReport MakeReport() {
  RunReport report;
  report.scenario = "drop <1 m> & \"friends\"";
  report.file = "scenes/test.fall";
  report.strategy = "stiff";
  report.complete = true;
  report.sim_time_s = 1.0;
  report.wall_time_s = 0.1;
  ExpectationResult ok;
  ok.kind = ExpectationKind::kNoJointLimitHit;
  ok.text = "no joint limit hit";
  ok.file = report.file;
  ok.line = 5;
  ok.passed = true;
  ok.measured = 0;
  ok.limit = 0;
  ExpectationResult bad;
  bad.kind = ExpectationKind::kImuPeakBelow;
  bad.text = "imu peak < 8 g";
  bad.file = report.file;
  bad.line = 6;
  bad.measured = 312.5;
  bad.limit = 78.4532;
  bad.unit = "m/s^2";
  bad.detail = "IMU peak 312.5 m/s^2 (31.9 g)";
  report.expectations = {ok, bad};
  report.metrics = ComputeMetrics(MakeRecording());
  return report;
}

}  // namespace ukemi::testing
