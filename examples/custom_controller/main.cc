// Runs a scenario (scenes/front_fall.fall by default) with the CrouchOnTilt controller,
// selected the way a scenario file would select it (`controller external crouch_on_tilt`),
// prints the verdicts and writes summary.json, timeseries.csv and junit.xml.
//   custom_controller [SCENE] [OUT_DIR]     exit code: as `ukemi run` (0 all expectations held)
#include <ukemi/ukemi.h>

#include <cstdio>
#include <memory>
#include <string>

#include "crouch_on_tilt.h"

int main(int argc, char** argv) {
  const std::string scene_path = argc > 1 ? argv[1] : DEFAULT_SCENE;
  const std::string out_dir = argc > 2 ? argv[2] : "results/custom_controller";

  // The controllers this program offers to scenario files.
  ukemi::ControllerRegistry controllers;
  controllers.Register("crouch_on_tilt",
                       [](const ukemi::RobotModel& model, const ukemi::ControllerSpec& spec) {
                         return std::make_unique<CrouchOnTilt>(model, spec.detect_threshold);
                       });

  // front_fall.fall names a built-in strategy; switch it to ours like `--set` would.
  ukemi::LoadOptions load;
  load.sets = {"controller.external=crouch_on_tilt"};
  const ukemi::LoadedScene scene = ukemi::LoadScene(scene_path, load);
  if (!scene.ok()) {
    std::fputs(scene.FormatDiagnostics().c_str(), stderr);
    return 2;
  }

  ukemi::RunOptions run;
  run.controllers = &controllers;
  const ukemi::RunResult result = ukemi::Simulate(scene, run);
  std::fputs(result.messages.c_str(), stderr);
  if (!result.simulated) return static_cast<int>(result.code);

  std::printf("%s with %s (ukemi %s)\n", result.report.scenario.c_str(),
              result.report.strategy.c_str(), ukemi::LibraryVersion());
  for (const ukemi::ExpectationResult& e : result.report.expectations)
    std::printf("  %s  expect %s  (line %d: %s)\n", e.passed ? "PASS" : "FAIL", e.text.c_str(),
                e.line, e.detail.c_str());
  const ukemi::Metrics& m = result.report.metrics;
  if (m.fall_detected_s) std::printf("  crouched at t = %.3f s\n", *m.fall_detected_s);
  if (m.imu_peak_mps2) std::printf("  IMU peak %.1f m/s^2\n", *m.imu_peak_mps2);

  const ukemi::OutputStatus written = ukemi::WriteOutputs(result, {out_dir, "", {}});
  std::fputs(written.messages.c_str(), stderr);
  if (!written.ok) return 3;
  std::printf("  outputs: %s\n", written.out_dir.c_str());
  return static_cast<int>(result.code);
}
