#pragma once
// Watches the simulations that Compare and RunSweep run, several at once with `jobs` > 1: to
// show progress and to stop them (the `ukemi` tool's status line and Ctrl-C). The calls come
// from the simulating threads, so an implementation must be thread-safe.
#include <cstddef>
#include <string>

namespace ukemi {

class RunObserver {
 public:
  virtual ~RunObserver() = default;

  /// Called once, before the first run starts: how many runs are to be simulated (a
  /// comparison's valid scenes, the runs a sweep has left).
  virtual void RunsPlanned(size_t count) { (void)count; }

  /// Run `index` (a strategy's position in a comparison, a run of a sweep) starts simulating
  /// the scenario `name` for `duration_s` [s].
  virtual void RunStarted(size_t index, const std::string& name, double duration_s) {
    (void)index, (void)name, (void)duration_s;
  }
  /// Run `index` reached simulated time `t_s` [s] (about every 50 ms of simulated time).
  /// Returning false stops it: it ends incomplete with ExitCode::kInterrupted.
  virtual bool RunAdvanced(size_t index, double t_s) {
    (void)index, (void)t_s;
    return true;
  }
  /// Run `index` stopped simulating (its outputs are written next).
  virtual void RunEnded(size_t index) { (void)index; }
  /// Polled before each run starts: true leaves the runs not yet started unrun.
  virtual bool StopRequested() { return false; }
};

}  // namespace ukemi
