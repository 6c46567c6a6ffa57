#include "cli/interrupt.h"

#include <atomic>
#include <csignal>

namespace ukemi {
namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void OnSigint(int) {
  g_interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);
}

}  // namespace

void InstallInterruptHandler() { std::signal(SIGINT, OnSigint); }

bool InterruptRequested() { return g_interrupted.load(); }

}  // namespace ukemi
