#include "cli/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fmt/format.h>

namespace ukemi {
namespace {

constexpr int kBarWidth = 24;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

}  // namespace

ProgressBar::ProgressBar(bool enabled, int total_scenes)
    : enabled_(enabled), total_(total_scenes) {}

bool ProgressBar::StderrIsTerminal() { return ::isatty(STDERR_FILENO) != 0; }

int ProgressBar::Start(const std::string& name, double duration_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  Slot slot;
  slot.name = name;
  slot.duration_s = duration_s;
  slot.start = std::chrono::steady_clock::now();
  slot.running = true;
  slots_.push_back(slot);
  DrawLocked(true);
  return static_cast<int>(slots_.size()) - 1;
}

void ProgressBar::Update(int slot, double t_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (slot < 0 || slot >= static_cast<int>(slots_.size())) return;
  slots_[static_cast<size_t>(slot)].t_s = t_s;
  DrawLocked(false);
}

void ProgressBar::Finish(int slot) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (slot < 0 || slot >= static_cast<int>(slots_.size())) return;
  slots_[static_cast<size_t>(slot)].running = false;
  ++finished_;
  DrawLocked(true);
}

void ProgressBar::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearLocked();
}

void ProgressBar::PrintAbove(const std::function<void()>& print) {
  std::lock_guard<std::mutex> lock(mutex_);
  ClearLocked();
  print();
  std::fflush(stdout);
  std::fflush(stderr);
}

void ProgressBar::ClearLocked() {
  if (!enabled_ || drawn_width_ == 0) return;
  std::fprintf(stderr, "\r%s\r", std::string(drawn_width_, ' ').c_str());
  std::fflush(stderr);
  drawn_width_ = 0;
}

void ProgressBar::DrawLocked(bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  std::string line;
  if (total_ > 1) line = fmt::format("[{}/{}]", finished_, total_);
  for (const Slot& s : slots_) {
    if (!s.running) continue;
    const double wall = std::chrono::duration<double>(now - s.start).count();
    const double fraction = s.duration_s > 0 ? std::clamp(s.t_s / s.duration_s, 0.0, 1.0) : 0.0;
    const int filled = static_cast<int>(fraction * kBarWidth + 0.5);
    if (!line.empty()) line += "  ";
    line += fmt::format("{} ", s.name);
    if (total_ <= 1)
      line += "[" + std::string(static_cast<size_t>(filled), '#') +
              std::string(static_cast<size_t>(kBarWidth - filled), ' ') + "] ";
    line += fmt::format("{:.2f}/{:.2f} s", s.t_s, s.duration_s);
    if (wall > 0.05) line += fmt::format(" {:.1f}x", s.t_s / wall);
  }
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
