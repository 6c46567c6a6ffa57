// The public API's batch side (include/ukemi/): RunInOrder's ordering and errors, the exit
// code order, output-folder names, shards, merging nothing, the 1-DoF gains, a comparison and a
// small sweep end to end with an observer that stops them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ukemi/ukemi.h"

namespace ukemi {
namespace {
namespace fs = std::filesystem;

TEST(RunInOrder, DeliversEveryItemInOrderWithAnyNumberOfJobs) {
  for (int jobs : {1, 2, 4, 9}) {
    for (size_t n : {size_t{0}, size_t{1}, size_t{7}, size_t{40}}) {
      std::vector<int> worked(n, 0);
      std::vector<size_t> delivered;
      std::atomic<int> in_done{0};
      RunInOrder(
          n, jobs,
          [&](size_t i) {
            // Later items finish first: delivery must still follow the input order.
            std::this_thread::sleep_for(std::chrono::microseconds(50 * ((n - i) % 5)));
            ++worked[i];
          },
          [&](size_t i) {
            EXPECT_EQ(in_done++, 0) << "done runs one at a time";
            EXPECT_EQ(worked[i], 1);
            delivered.push_back(i);
            --in_done;
          });
      ASSERT_EQ(delivered.size(), n) << jobs;
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(delivered[i], i);
    }
  }
}

TEST(RunInOrder, SerialWithOneJob) {
  std::vector<std::string> log;
  RunInOrder(
      3, 1, [&](size_t i) { log.push_back("w" + std::to_string(i)); },
      [&](size_t i) { log.push_back("d" + std::to_string(i)); });
  EXPECT_EQ(log, (std::vector<std::string>{"w0", "d0", "w1", "d1", "w2", "d2"}));
}

TEST(RunInOrder, RethrowsAndStopsDelivering) {
  for (int jobs : {1, 3}) {
    std::atomic<int> worked{0};
    std::vector<size_t> delivered;
    EXPECT_THROW(RunInOrder(
                     6, jobs,
                     [&](size_t i) {
                       ++worked;
                       if (i == 2) throw std::runtime_error("boom");
                     },
                     [&](size_t i) { delivered.push_back(i); }),
                 std::runtime_error);
    for (size_t i : delivered) EXPECT_LT(i, 2u) << jobs;
    if (jobs > 1) {
      EXPECT_EQ(worked.load(), 6);
    }
  }
}

TEST(WorseExitCode, FollowsTheToolsOrder) {
  EXPECT_EQ(WorseExitCode(ExitCode::kOk, ExitCode::kExpectationFailed),
            ExitCode::kExpectationFailed);
  EXPECT_EQ(WorseExitCode(ExitCode::kInvalidInput, ExitCode::kRuntimeFailure),
            ExitCode::kInvalidInput);
  EXPECT_EQ(WorseExitCode(ExitCode::kRuntimeFailure, ExitCode::kInterrupted),
            ExitCode::kInterrupted);
}

TEST(OutDirs, SlugsAreUniqueAndInvalidScenesGetNone) {
  EXPECT_EQ(Slugify("Front fall (200 N)"), "front_fall_200_n");
  EXPECT_EQ(DefaultOutDir("A b"), (fs::path("results") / "a_b").string());
  LoadedScene a, b, bad;
  a.scenario.emplace();
  a.scenario->name = "Same";
  b.scenario.emplace();
  b.scenario->name = "same";
  EXPECT_EQ(SceneOutDirs({a, bad, b}, "out"),
            (std::vector<std::string>{"out/same", "", "out/same_2"}));
  EXPECT_EQ(SceneOutDirs({a}, "mine"), std::vector<std::string>{"mine"});
}

TEST(Sweep, ShardsParse) {
  ASSERT_TRUE(ParseShard("3/100"));
  EXPECT_EQ(ParseShard("3/100")->index, 3u);
  EXPECT_EQ(ParseShard("3/100")->count, 100u);
  EXPECT_FALSE(ParseShard("4/4"));
  EXPECT_FALSE(ParseShard("x"));
}

TEST(MergeSweep, NoRunsIsAnErrorNotAThrow) {
  const fs::path dir =
      fs::temp_directory_path() / ("ukemi_batch_test_empty_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const MergeResult merged = MergeSweep({dir.string()}, dir.string(), "imu_peak_mps2");
  EXPECT_EQ(merged.code, ExitCode::kInvalidInput);
  EXPECT_FALSE(merged.error.empty());
  EXPECT_TRUE(merged.files.empty());
  fs::remove_all(dir);
}

TEST(Gains1d, ThesisProblemIsFeasibleAndBadInputIsAValue) {
  Gains1dProblem p;
  p.mass_kg = 1;
  p.v0_mps = -5;
  p.z_min_m = -0.5;
  p.f_max_N = 60;
  const Gains1dResult r = SolveGains1d(p);
  EXPECT_EQ(r.code, ExitCode::kOk) << r.error;
  EXPECT_TRUE(r.feasible);
  EXPECT_GT(r.stiffness_N_per_m, 0);
  EXPECT_NE(r.report.find("K = "), std::string::npos);
  p.mass_kg = -1;
  const Gains1dResult bad = SolveGains1d(p);
  EXPECT_EQ(bad.code, ExitCode::kInvalidInput);
  EXPECT_FALSE(bad.error.empty());
}

/// Counts what it sees; stops everything once `stop` is set.
class Counter : public RunObserver {
 public:
  void RunsPlanned(size_t count) override { planned = count; }
  void RunStarted(size_t, const std::string&, double duration_s) override {
    std::lock_guard<std::mutex> lock(mutex);
    ++started;
    EXPECT_GT(duration_s, 0);
  }
  bool RunAdvanced(size_t, double) override { return !stop; }
  void RunEnded(size_t) override {
    std::lock_guard<std::mutex> lock(mutex);
    ++ended;
  }
  bool StopRequested() override { return stop; }
  std::mutex mutex;
  size_t planned = 0;
  int started = 0, ended = 0;
  std::atomic<bool> stop{false};
};

/// hrp4like pushed in the back; shortened to 0.3 s with the push at 0.05 s by kShort.
const std::string kPlain = UKEMI_SOURCE_DIR "/tests/sweep/small_push_plain.fall";
const std::vector<std::string> kShort = {"duration=0.3 s", "push.1.start=0.05 s"};

TEST(Compare, RunsEachStrategyInOrderAndWritesCompareJson) {
  const fs::path dir =
      fs::temp_directory_path() / ("ukemi_batch_test_compare_" + std::to_string(getpid()));
  fs::remove_all(dir);
  Counter counter;
  CompareOptions options;
  options.load.sets = kShort;
  options.strategies = {"none", "no_such_strategy", "stiff"};
  options.out_dir = dir.string();
  options.jobs = 2;
  options.observer = &counter;
  std::vector<size_t> seen;
  options.on_run = [&](size_t i, const RunResult&) { seen.push_back(i); };
  const Comparison c = Compare(kPlain, options);
  EXPECT_EQ(seen, (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(counter.planned, 2u);
  EXPECT_EQ(counter.started, 2);
  EXPECT_EQ(counter.ended, 2);
  ASSERT_EQ(c.runs.size(), 3u);
  EXPECT_EQ(c.runs[1].code, ExitCode::kInvalidInput);
  EXPECT_EQ(c.runs[1].report.strategy, "no_such_strategy");
  EXPECT_EQ(c.code, ExitCode::kInvalidInput);
  EXPECT_TRUE(c.runs[0].simulated);
  EXPECT_TRUE(fs::exists(fs::path(c.run_dirs[2]) / "summary.json"));
  EXPECT_EQ(c.run_dirs[1], "");
  EXPECT_NE(FormatComparison(c).find("stiff"), std::string::npos);
  EXPECT_TRUE(WriteComparisonJson(c).ok);
  EXPECT_TRUE(fs::exists(dir / "compare.json"));
  fs::remove_all(dir);
}

TEST(Sweep, PreparesRunsResumesAndStops) {
  const fs::path dir =
      fs::temp_directory_path() / ("ukemi_batch_test_sweep_" + std::to_string(getpid()));
  fs::remove_all(dir);
  SweepOptions options;
  options.load.sets = kShort;
  options.load.variations = {"push.1.magnitude from 10 N to 30 N step 10 N"};
  options.out_dir = dir.string();
  options.timeseries = false;
  options.jobs = 2;
  const SweepState state = PrepareSweep(kPlain, options);
  ASSERT_EQ(state.code, ExitCode::kOk) << state.messages << state.error;
  EXPECT_EQ(state.runs, 3u);
  EXPECT_EQ(state.todo.size(), 3u);
  std::vector<size_t> seen;
  const SweepStatus status =
      RunSweep(state, options, [&](const SweepRunOutcome& r) { seen.push_back(r.index); });
  EXPECT_EQ(seen, (std::vector<size_t>{0, 1, 2}));
  EXPECT_TRUE(status.complete());
  EXPECT_TRUE(fs::exists(dir / "runs" / "2" / "run.json"));
  EXPECT_FALSE(fs::exists(dir / "runs" / "2" / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir / "shard-0-of-1.json"));

  const SweepState again = PrepareSweep(kPlain, options);  // Everything finished before.
  EXPECT_EQ(again.finished_before, 3u);
  EXPECT_TRUE(again.todo.empty());
  const MergeResult merged = MergeSweep({dir.string()}, dir.string(), "imu_peak_mps2");
  EXPECT_TRUE(merged.error.empty()) << merged.error;
  EXPECT_NE(merged.summary.find("3 of 3 runs"), std::string::npos) << merged.summary;

  fs::remove_all(dir / "runs" / "1");
  Counter stopped;
  stopped.stop = true;
  options.observer = &stopped;
  const SweepState one_left = PrepareSweep(kPlain, options);
  ASSERT_EQ(one_left.todo, std::vector<size_t>{1});
  const SweepStatus interrupted = RunSweep(one_left, options, nullptr);
  EXPECT_FALSE(interrupted.complete());
  EXPECT_EQ(interrupted.finished, 2u);
  EXPECT_EQ(stopped.started, 0);
  fs::remove_all(dir);
}

TEST(CheckScene, CountsTheSweepsRuns) {
  LoadOptions load;
  load.sets = kShort;
  load.variations = {"push.1.magnitude from 10 N to 30 N step 10 N"};
  const SceneCheck check = CheckScene(kPlain, load);
  EXPECT_EQ(check.result.code, ExitCode::kOk) << check.result.messages;
  EXPECT_EQ(check.sweep_runs, 3u);
}

}  // namespace
}  // namespace ukemi
