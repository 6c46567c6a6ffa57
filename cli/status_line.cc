#include "cli/status_line.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "cli/interrupt.h"

namespace ukemi {
namespace {

constexpr size_t kBarWidth = 24;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

}  // namespace

StatusLine::StatusLine(bool enabled) : enabled_(enabled) {}

bool StatusLine::StderrIsTerminal() { return ::isatty(STDERR_FILENO) != 0; }

void StatusLine::RunsPlanned(size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!runs_mode_) scenes_ = count;
}

void StatusLine::CountRuns(size_t total, size_t already) {
  std::lock_guard<std::mutex> lock(mutex_);
  runs_mode_ = true;
  runs_ = total;
  runs_before_ = already;
  runs_start_ = std::chrono::steady_clock::now();
  DrawLocked(true);
}

void StatusLine::RunFinished(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++runs_done_;
  runs_failed_ += failed ? 1 : 0;
  DrawLocked(true);
}

void StatusLine::RunStarted(size_t index, const std::string& name, double duration_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (runs_mode_) return;  // A sweep's runs are counted, not shown.
  Slot slot;
  slot.name = name;
  slot.duration_s = duration_s;
  slot.start = std::chrono::steady_clock::now();
  slot.running = true;
  slot_of_[index] = slots_.size();
  slots_.push_back(slot);
  DrawLocked(true);
}

bool StatusLine::RunAdvanced(size_t index, double t_s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = slot_of_.find(index);
    if (it != slot_of_.end()) {
      slots_[it->second].t_s = t_s;
      DrawLocked(false);
    }
  }
  return !InterruptRequested();
}

void StatusLine::RunEnded(size_t index) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = slot_of_.find(index);
  if (it == slot_of_.end()) return;
  slots_[it->second].running = false;
  slot_of_.erase(it);
  ++scenes_finished_;
  DrawLocked(true);
}

bool StatusLine::StopRequested() { return InterruptRequested(); }

void StatusLine::PrintAbove(const std::function<void()>& print) {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearLocked();
  print();
  std::fflush(stdout);
  std::fflush(stderr);
  DrawLocked(true);
}

void StatusLine::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearLocked();
  enabled_ = false;
}

void StatusLine::ClearLocked() {
  if (!enabled_ || drawn_width_ == 0) return;
  std::fprintf(stderr, "\r%s\r", std::string(drawn_width_, ' ').c_str());
  std::fflush(stderr);
  drawn_width_ = 0;
}

std::string StatusLine::ScenesLocked(std::chrono::steady_clock::time_point now) const {
  std::string line;
  if (scenes_ > 1) line = fmt::format("[{}/{}]", scenes_finished_, scenes_);
  for (const Slot& s : slots_) {
    if (!s.running) continue;
    const double wall = std::chrono::duration<double>(now - s.start).count();
    const double fraction = s.duration_s > 0 ? std::clamp(s.t_s / s.duration_s, 0.0, 1.0) : 0.0;
    const size_t filled = static_cast<size_t>(fraction * kBarWidth + 0.5);
    if (!line.empty()) line += "  ";
    line += fmt::format("{} ", s.name);
    if (scenes_ <= 1)
      line += "[" + std::string(filled, '#') + std::string(kBarWidth - filled, ' ') + "] ";
    line += fmt::format("{:.2f}/{:.2f} s", s.t_s, s.duration_s);
    if (wall > 0.05) line += fmt::format(" {:.1f}x", s.t_s / wall);
  }
  return line;
}

std::string StatusLine::RunsLocked(std::chrono::steady_clock::time_point now) const {
  const size_t done = runs_before_ + runs_done_;
  const size_t filled = runs_ ? std::min(done * kBarWidth / runs_, kBarWidth) : kBarWidth;
  std::string line = "sweep [" + std::string(filled, '=') + std::string(kBarWidth - filled, ' ') +
                     fmt::format("] {}/{} runs, {} failed", done, runs_, runs_failed_);
  if (runs_done_ > 0 && done < runs_) {
    const double elapsed = std::chrono::duration<double>(now - runs_start_).count();
    const double left =
        elapsed / static_cast<double>(runs_done_) * static_cast<double>(runs_ - done);
    const long s = static_cast<long>(left + 0.5);
    line += fmt::format(", ETA {}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
  }
  return line;
}

void StatusLine::DrawLocked(bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  std::string line = runs_mode_ ? RunsLocked(now) : ScenesLocked(now);
  if (line.empty()) {
    ClearLocked();
    return;
  }
  const size_t width = line.size();
  if (width < drawn_width_) line += std::string(drawn_width_ - width, ' ');
  std::fprintf(stderr, "\r%s", line.c_str());
  std::fflush(stderr);
  drawn_width_ = std::max(width, drawn_width_);
}

}  // namespace ukemi
