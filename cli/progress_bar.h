#pragma once
// A one-line progress display on stderr, redrawn in place with '\r' (at most 10 times a
// second): simulated time of each running scene and its real-time factor. Silent when disabled
// (stderr is not a terminal, or --quiet). Thread-safe: scenes running in parallel share it.
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace ukemi {

class ProgressBar {
 public:
  /// `enabled`: draw at all; `total_scenes`: shown as "k/n" when greater than 1.
  ProgressBar(bool enabled, int total_scenes);

  /// A scene started simulating `duration_s` seconds; returns its slot for Update/Finish.
  int Start(const std::string& name, double duration_s);
  /// The scene in `slot` reached simulated time `t_s`.
  void Update(int slot, double t_s);
  /// The scene in `slot` ended.
  void Finish(int slot);
  /// Erases the line (before printing other output); the next Update redraws it.
  void Clear();
  /// Erases the line and runs `print` while no other thread can redraw it.
  void PrintAbove(const std::function<void()>& print);

  bool enabled() const { return enabled_; }
  /// Whether stderr is a terminal.
  static bool StderrIsTerminal();

 private:
  struct Slot {
    std::string name;
    double duration_s = 0, t_s = 0;
    std::chrono::steady_clock::time_point start;
    bool running = false;
  };
  void DrawLocked(bool force);
  void ClearLocked();

  bool enabled_;
  int total_;
  int finished_ = 0;
  std::vector<Slot> slots_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_draw_{};
  size_t drawn_width_ = 0;
};

}  // namespace ukemi
