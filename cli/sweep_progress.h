#pragma once
// The progress line of `ukemi sweep` on a terminal (stderr): runs done of the shard's total,
// failures so far, and the estimated time left from the mean duration of the runs done. Silent
// when disabled. Thread-safe.
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>

namespace ukemi {

class SweepProgress {
 public:
  /// `total`: runs of this invocation, of which `already` were finished by an earlier one.
  SweepProgress(bool enabled, size_t total, size_t already);

  /// A run ended (`failed`: it did not pass).
  void RunFinished(bool failed);
  /// Erases the line, runs `print`, redraws the line.
  void PrintAbove(const std::function<void()>& print);
  /// Erases the line for good.
  void Close();

 private:
  void DrawLocked();
  void ClearLocked();

  bool enabled_;
  size_t total_, already_, done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_;
  size_t drawn_width_ = 0;
  std::mutex mutex_;
};

}  // namespace ukemi
