#pragma once
// The one status line of `ukemi` on a terminal: stderr, redrawn in place with '\r', erased
// before anything is printed (PrintAbove) and at the end (Close). Silent when disabled (stderr
// is not a terminal, or --quiet). It shows either
//   scenes (run, compare):  [k/n] then, per running simulation, its simulated time, its
//                           real-time factor and, for a single scene, a bar (at most 10 redraws
//                           a second), or
//   a sweep's runs:         sweep [====    ] 12/40 runs, 1 failed, ETA 0:03:10 (the time left
//                           from the mean duration of the runs done).
// As the library's RunObserver it also carries Ctrl-C (cli/interrupt.h) to the runs: they stop,
// and no new one starts. Thread-safe: runs in parallel share it.
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "ukemi/run_observer.h"

namespace ukemi {

class StatusLine : public RunObserver {
 public:
  explicit StatusLine(bool enabled);

  /// Whether stderr is a terminal.
  static bool StderrIsTerminal();

  /// Shows a sweep's runs instead: `total` in this invocation, `already` of them finished
  /// before it. The running simulations are not shown. Draws the line at once.
  void CountRuns(size_t total, size_t already);
  /// A run of the sweep ended (`failed`: it did not pass).
  void RunFinished(bool failed);

  /// Shows scenes: "k/n" finished of `count` when greater than 1, and the running ones
  /// (ignored once CountRuns was called).
  void RunsPlanned(size_t count) override;
  void RunStarted(size_t index, const std::string& name, double duration_s) override;
  /// Redraws; false after Ctrl-C.
  bool RunAdvanced(size_t index, double t_s) override;
  void RunEnded(size_t index) override;
  /// Ctrl-C was pressed.
  bool StopRequested() override;

  /// Erases the line, runs `print` while no other thread can redraw it, flushes stdout and
  /// stderr, redraws the line.
  void PrintAbove(const std::function<void()>& print);
  /// Erases the line for good.
  void Close();

 private:
  struct Slot {
    std::string name;
    double duration_s = 0, t_s = 0;
    std::chrono::steady_clock::time_point start;
    bool running = false;
  };
  void DrawLocked(bool force);
  void ClearLocked();
  std::string ScenesLocked(std::chrono::steady_clock::time_point now) const;
  std::string RunsLocked(std::chrono::steady_clock::time_point now) const;

  bool enabled_;
  bool runs_mode_ = false;
  size_t scenes_ = 0, scenes_finished_ = 0;
  std::vector<Slot> slots_;           ///< In start order.
  std::map<size_t, size_t> slot_of_;  ///< Run index → slot.
  size_t runs_ = 0, runs_before_ = 0, runs_done_ = 0, runs_failed_ = 0;
  std::chrono::steady_clock::time_point runs_start_{};
  std::chrono::steady_clock::time_point last_draw_{};
  size_t drawn_width_ = 0;
  std::mutex mutex_;
};

}  // namespace ukemi
