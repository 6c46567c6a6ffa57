#include "cli/interrupt.h"

#include <atomic>
#include <csignal>

namespace ukemi {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void OnInterrupt(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);           // The first signal is the one reported.
  for (const int s : kSignals) std::signal(s, SIG_DFL);  // async-signal-safe (POSIX).
}

}  // namespace

void InstallInterruptHandler() {
  for (const int s : kSignals) std::signal(s, OnInterrupt);
}

bool InterruptRequested() { return g_signal.load() != 0; }

int InterruptSignal() { return g_signal.load(); }

}  // namespace ukemi
