#include "ukemi/outputs.h"

#include <fmt/format.h>

#include <exception>
#include <filesystem>

#include "report/console_summary.h"
#include "report/junit_xml.h"
#include "report/summary_json.h"
#include "report/timeseries_csv.h"
#ifdef UKEMI_HAVE_RENDER
#include "engine/render/video.h"
#endif

namespace ukemi {

namespace {

#ifdef UKEMI_HAVE_RENDER
/// snapshot_0.8s.png for t = 0.8 s (millisecond resolution).
std::string SnapshotName(double t) {
  std::string number = fmt::format("{:.3f}", t);
  while (number.size() > 1 && number.back() == '0') number.pop_back();
  if (number.back() == '.') number.pop_back();
  return "snapshot_" + number + "s.png";
}

void Render(const RunResult& result, const OutputOptions& options, OutputStatus& status) {
  const Scenario& scenario = *result.scenario;
  const RenderInputs in{*result.robot, scenario.world.surfaces, result.recording,
                        result.report.strategy, scenario.name};
  if (!options.video_path.empty()) {
    const RenderStatus s = RenderVideo(in, scenario.video, options.video_path);
    if (!s.ok()) status.messages += "warning: no video: " + s.message + "\n";
  }
  std::vector<double> times = scenario.video.snapshot_times_s;
  times.insert(times.end(), options.snapshot_times_s.begin(), options.snapshot_times_s.end());
  for (double t : times) {
    const std::string png = (std::filesystem::path(options.out_dir) / SnapshotName(t)).string();
    const RenderStatus s = RenderSnapshot(in, scenario.video, t, png);
    if (!s.ok())
      status.messages +=
          "warning: no snapshot at " + fmt::format("{:g}", t) + " s: " + s.message + "\n";
  }
}
#else
void Render(const RunResult& result, const OutputOptions& options, OutputStatus& status) {
  if (!options.video_path.empty() || !options.snapshot_times_s.empty() ||
      !result.scenario->video.snapshot_times_s.empty())
    status.messages +=
        "warning: this build has no renderer (UKEMI_BUILD_RENDER=OFF): no video or "
        "snapshots\n";
}
#endif

}  // namespace

OutputStatus WriteOutputs(const RunResult& result, const OutputOptions& options) {
  OutputStatus status;
  if (!result.simulated || !result.robot || !result.scenario) {
    status.messages = "error: nothing to write: " + result.report.file + " was not simulated\n";
    return status;
  }
  const std::filesystem::path dir(options.out_dir);
  try {
    WriteSummaryJson((dir / "summary.json").string(), result.report);
    WriteTimeseriesCsv((dir / "timeseries.csv").string(), result.recording, &*result.robot);
    WriteJunitXml((dir / "junit.xml").string(), {result.report});
    status.ok = true;
    status.out_dir = options.out_dir;
  } catch (const std::exception& e) {
    status.messages += fmt::format("error: cannot write the outputs: {}\n", e.what());
  }
  if (!result.recording.t.empty() && result.code != ExitCode::kInterrupted)
    Render(result, options, status);
  return status;
}

bool WriteJunit(const std::string& path, const std::vector<RunReport>& reports,
                std::string& error) {
  try {
    WriteJunitXml(path, reports);
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  return true;
}

std::string FormatSummary(const RunResult& result, bool unicode) {
  return FormatConsoleSummary(result.report, unicode);
}

bool StdoutIsUnicodeTerminal() { return StdoutIsUtf8Terminal(); }

}  // namespace ukemi
