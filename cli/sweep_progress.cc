#include "cli/sweep_progress.h"

#include <fmt/format.h>

#include <cstdio>
#include <string>

namespace ukemi {

SweepProgress::SweepProgress(bool enabled, size_t total, size_t already)
    : enabled_(enabled),
      total_(total),
      already_(already),
      start_(std::chrono::steady_clock::now()) {
  std::lock_guard<std::mutex> lock(mutex_);
  DrawLocked();
}

void SweepProgress::RunFinished(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  failed_ += failed ? 1 : 0;
  DrawLocked();
}

void SweepProgress::PrintAbove(const std::function<void()>& print) {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearLocked();
  print();
  std::fflush(stdout);
  DrawLocked();
}

void SweepProgress::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearLocked();
  enabled_ = false;
}

void SweepProgress::ClearLocked() {
  if (!enabled_ || drawn_width_ == 0) return;
  std::fprintf(stderr, "\r%*s\r", static_cast<int>(drawn_width_), "");
  std::fflush(stderr);
  drawn_width_ = 0;
}

void SweepProgress::DrawLocked() {
  if (!enabled_) return;
  const size_t done = already_ + done_;
  constexpr size_t kBar = 24;
  const size_t filled = total_ ? done * kBar / total_ : kBar;
  std::string line = "sweep [" + std::string(filled, '=') + std::string(kBar - filled, ' ') +
                     fmt::format("] {}/{} runs, {} failed", done, total_, failed_);
  if (done_ > 0 && done < total_) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done);
    const long s = static_cast<long>(left + 0.5);
    line += fmt::format(", ETA {}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
  }
  std::fprintf(stderr, "\r%s", line.c_str());
  if (line.size() < drawn_width_)
    std::fprintf(stderr, "%*s", static_cast<int>(drawn_width_ - line.size()), "");
  std::fflush(stderr);
  drawn_width_ = std::max(drawn_width_, line.size());
}

}  // namespace ukemi
