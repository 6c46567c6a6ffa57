#include "ukemi/outputs.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>

#include "api/run_and_write.h"
#include "plot/run_plots.h"
#include "report/atomic_write.h"
#include "report/console_summary.h"
#include "report/junit_xml.h"
#include "report/summary_json.h"
#include "report/timeseries_csv.h"
#include "report_html/report_page.h"
#include "ukemi/exit_code.h"
#ifdef UKEMI_HAVE_RENDER
#include "engine/render/video.h"
#endif

namespace ukemi {
namespace fs = std::filesystem;

struct OutputClaim {
  std::shared_ptr<PathLock> lock;
};

namespace {

/// `path` without trailing separators ("out/" → "out").
fs::path WithFileName(const std::string& path) {
  fs::path p(path);
  while (!p.has_filename() && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
  return p;
}

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}
bool StartsWith(const std::string& s, const std::string& start) {
  return s.compare(0, start.size(), start) == 0;
}

/// A file a run (or a sweep's run) writes into its folder.
bool IsRunFileName(const std::string& name) {
  return name == "summary.json" || name == "timeseries.csv" || name == "junit.xml" ||
         name == "run.json" || name == "report.html" ||
         (StartsWith(name, "plot_") && EndsWith(name, ".png")) ||
         (StartsWith(name, "snapshot_") && EndsWith(name, ".png")) || EndsWith(name, ".mp4");
}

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

/// Whether `a` and `b` name the same place (lexically, after making them absolute).
bool SamePlace(const fs::path& a, const fs::path& b) {
  std::error_code ec1, ec2;
  const fs::path x = fs::absolute(a, ec1).lexically_normal();
  const fs::path y = fs::absolute(b, ec2).lexically_normal();
  return !ec1 && !ec2 && WithFileName(x.string()) == WithFileName(y.string());
}

}  // namespace

std::string RunFolderProblem(const std::string& dir) {
  const fs::path p = WithFileName(dir);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..")
    return "'" + dir + "' cannot be replaced as a whole by a run's folder: name a folder";
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(p, ec);
  if (status.type() == fs::file_type::not_found || (ec && !fs::exists(status))) return "";
  if (fs::is_symlink(status))
    return "'" + p.string() + "' is a symbolic link: give the folder it points to";
  if (!fs::is_directory(status)) return "'" + p.string() + "' exists and is not a folder";
  for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    long pid = 0;
    if (IsTemporaryName(entry, pid)) continue;
    std::error_code type_ec;
    if (IsRunFileName(entry) && it->is_regular_file(type_ec)) continue;
    return "'" + p.string() + "' holds '" + entry +
           "', which no run writes: it is not replaced; give another --out, or remove that "
           "folder";
  }
  if (ec) return "cannot read the folder '" + p.string() + "': " + ec.message();
  return "";
}

OutputStatus WriteRunFolder(const RunResult& result, const OutputOptions& options,
                            const RunFolderExtras& extras) {
  OutputStatus status;
  if (!result.simulated || !result.robot || !result.scenario) {
    status.error = "nothing to write: " + result.report.file + " was not simulated";
    status.messages = "error: " + status.error + "\n";
    return status;
  }
  const std::string problem = RunFolderProblem(options.out_dir);
  if (!problem.empty()) {
    status.error = problem;
    status.messages = "error: cannot write the outputs: " + problem + "\n";
    return status;
  }
  std::optional<StagedFolder> stage;
  try {
    stage.emplace(options.out_dir, extras.remove_stale);
    const fs::path dir(stage->path());
    WriteSummaryJson((dir / "summary.json").string(), result.report);
    if (options.timeseries)
      WriteTimeseriesCsv((dir / "timeseries.csv").string(), result.recording, &*result.robot);
    WriteJunitXml((dir / "junit.xml").string(), {result.report});
    if (extras.files)
      for (const auto& [name, content] : extras.files(result))
        WriteFileAtomically((dir / name).string(), content);
    if (options.plots) WriteRunPlots(dir.string(), result.recording, *result.robot, result.roles);
    if (options.report)
      WriteReportPage(
          (dir / "report.html").string(), result.scenario->name,
          {PageRun{result.report, result.recording, *result.robot, result.scenario->world.surfaces,
                   result.roles, &result.scenario->video}});
    if (!result.recording.t.empty() && result.code != ExitCode::kInterrupted) {
      OutputOptions staged = options;
      staged.out_dir = dir.string();
      // A video inside the run's folder is made there too, so that it moves with the folder.
      if (!options.video_path.empty() &&
          SamePlace(fs::path(options.video_path).parent_path(), options.out_dir))
        staged.video_path = (dir / fs::path(options.video_path).filename()).string();
      OutputStatus rendered;
      Render(result, staged, rendered);
      status.messages += stage->Shown(rendered.messages);
    }
    stage->Commit();
    status.ok = true;
    status.out_dir = options.out_dir;
  } catch (const std::exception& e) {
    status.error = stage ? stage->Shown(e.what()) : std::string(e.what());
    status.messages += "error: cannot write the outputs: " + status.error + "\n";
    stage.reset();  // Removes what was written.
    // An earlier run's folder must not be taken for this run's outputs (make's
    // .DELETE_ON_ERROR): it goes too.
    std::error_code ec;
    const fs::path target = WithFileName(options.out_dir);
    if (fs::is_directory(fs::symlink_status(target, ec)) &&
        RunFolderProblem(options.out_dir).empty() && fs::remove_all(target, ec) > 0 && !ec)
      status.messages += "  the earlier outputs in " + options.out_dir +
                         " were removed: they were not this run's\n";
  }
  return status;
}

OutputStatus WriteOutputs(const RunResult& result, const OutputOptions& options) {
  return WriteRunFolder(result, options, {});
}

void RecordOutputStatus(RunResult& result, const OutputStatus& written) {
  result.messages += written.messages;
  if (written.ok) return;
  result.code = WorseExitCode(result.code, ExitCode::kRuntimeFailure);
  if (!result.simulated) return;
  const std::string why = "outputs not written: " + written.error;
  result.report.complete = false;
  result.report.failure = result.report.failure.empty() ? why : result.report.failure + "; " + why;
}

OutputStatus WriteRunOutputs(RunResult& result, const OutputOptions& options) {
  const OutputStatus written = WriteOutputs(result, options);
  RecordOutputStatus(result, written);
  return written;
}

std::shared_ptr<OutputClaim> ClaimRunFolder(const std::string& dir, std::string& error) {
  const fs::path p = WithFileName(dir);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") {
    error = RunFolderProblem(dir);
    return nullptr;
  }
  if (p.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec) {
      error = "cannot create folder '" + p.parent_path().string() + "': " + ec.message();
      return nullptr;
    }
  }
  std::shared_ptr<PathLock> lock = PathLock::TryLock(p.string(), error);
  if (!lock) return nullptr;
  RemoveStaleTemporaries(p.string());
  error = RunFolderProblem(p.string());
  if (!error.empty()) return nullptr;
  return std::make_shared<OutputClaim>(OutputClaim{std::move(lock)});
}

std::shared_ptr<OutputClaim> ClaimOutputFolder(const std::string& dir, const std::string& lock_name,
                                               std::string& error) {
  const fs::path p = WithFileName(dir);
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) {
    error = "cannot create folder '" + p.string() + "': " + ec.message();
    return nullptr;
  }
  if (!fs::is_directory(p, ec)) {
    error = "'" + p.string() + "' exists and is not a folder";
    return nullptr;
  }
  std::shared_ptr<PathLock> lock = PathLock::TryLock((p / lock_name).string(), error);
  if (!lock) return nullptr;
  return std::make_shared<OutputClaim>(OutputClaim{std::move(lock)});
}

bool CheckOutputFile(const std::string& path, std::string& error) {
  const fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) {
    fs::create_directories(p.parent_path(), ec);
    if (ec) {
      error = "cannot create folder '" + p.parent_path().string() + "': " + ec.message();
      return false;
    }
  }
  if (fs::is_directory(p, ec)) {
    error = "'" + path + "' is a folder";
    return false;
  }
  const std::string probe = TemporaryPathFor(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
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
