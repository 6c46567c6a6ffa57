// Timing of `ukemi sweep` and `ukemi merge` (docs/benchmarks.md "sweep_bench"): runs per second
// of a 100-run sweep with --jobs 1 and --jobs 2 (and the speed-up), and the time `ukemi merge`
// takes for the outputs of 10,000 runs (synthesized run folders: run.json + summary.json).
// Spawns the built `ukemi`, so the figures include process start, parsing, robot loading and
// file output: what a user sees. Prints the median of each figure over the repetitions.
//
//   sweep_bench [--repetitions N] [--merge-runs N] [--work DIR]
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/common/median.h"
#include "tests/sweep/synthetic_sweep.h"

namespace {

namespace fs = std::filesystem;

/// CPU seconds (user + system) of the waited-for children so far.
double ChildCpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

double LoadAverage() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

using ukemi::bench::Median;

/// Wall seconds of `command`; exits the program if it ends with a code above `max_code`.
double Time(const std::string& command, int max_code) {
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) > max_code) {
    std::fprintf(stderr, "sweep_bench: failed (status %d): %s\n", status, command.c_str());
    std::exit(1);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int repetitions = 3;
  size_t merge_runs = 10000;
  fs::path work = fs::temp_directory_path() / "ukemi_sweep_bench";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--repetitions")
      repetitions = std::max(1, std::atoi(argv[i + 1]));
    else if (flag == "--merge-runs")
      merge_runs = static_cast<size_t>(std::atol(argv[i + 1]));
    else if (flag == "--work")
      work = argv[i + 1];
  }
  const std::string ukemi = UKEMI_EXE;
  // 100 runs of small_push (tests/sweep/small_push_plain.fall: scenes/small_push.fall asserts
  // rest at 3 s, which 0.3 s runs cannot reach), each 0.3 s simulated: 10 N to 1000 N.
  const std::string sweep = ukemi + " sweep " UKEMI_SOURCE_DIR "/tests/sweep/small_push_plain.fall" +
                            " --set duration=0.3s --set push.1.start=0.05s"
                            " --vary 'push.1.magnitude from 10 N to 1000 N step 10 N' --quiet";
  std::printf("sweep_bench: 100-run sweep (small_push, 0.3 s each), %d repetitions\n", repetitions);
  std::vector<double> rate[2], cpu[2];
  for (int r = 0; r < repetitions; ++r)
    for (int jobs = 1; jobs <= 2; ++jobs) {
      const fs::path out = work / ("sweep" + std::to_string(jobs));
      fs::remove_all(out);
      const double load = LoadAverage(), cpu0 = ChildCpu();
      const double s = Time(
          sweep + " --jobs " + std::to_string(jobs) + " --out " + out.string() + " >/dev/null 2>&1",
          1);
      const double c = ChildCpu() - cpu0;
      rate[jobs - 1].push_back(100 / s);
      cpu[jobs - 1].push_back(c / 100);
      std::printf(
          "  repetition %d, --jobs %d: %.2f s wall, %.2f runs/s, %.3f CPU s/run "
          "(load average before: %.2f)\n",
          r + 1, jobs, s, 100 / s, c / 100, load);
      std::fflush(stdout);
    }
  const double r1 = Median(rate[0]), r2 = Median(rate[1]);

  std::printf("sweep_bench: merge of %zu synthesized runs\n", merge_runs);
  ukemi::sweep_test::SyntheticSweep synthetic;
  synthetic.magnitudes = merge_runs / 100;
  synthetic.directions = 100;
  const fs::path merge_dir = work / "merge";
  fs::remove_all(merge_dir);
  synthetic.WriteAll(merge_dir.string());
  std::vector<double> merge;
  for (int r = 0; r < std::max(3, repetitions); ++r) {
    const double s = Time(ukemi + " merge " + merge_dir.string() + " --quiet >/dev/null 2>&1", 1);
    merge.push_back(s);
    std::printf("  repetition %d: %.3f s\n", r + 1, s);
  }
  std::printf("\n| figure | median |\n|---|---|\n");
  std::printf("| --jobs 1 | %.2f runs/s |\n| --jobs 2 | %.2f runs/s |\n", r1, r2);
  std::printf("| speed-up | %.2fx |\n", r2 / r1);
  std::printf("| CPU per run, --jobs 1 / 2 | %.3f s / %.3f s |\n", Median(cpu[0]), Median(cpu[1]));
  std::printf("| merge, %zu runs | %.3f s |\n", synthetic.runs(), Median(merge));
  fs::remove_all(work);
  return 0;
}
