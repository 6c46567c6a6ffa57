#pragma once
// Independent jobs on several threads, their results handed back in input order: how the
// `ukemi` tool runs its scenes with --jobs, and how Compare and RunSweep run theirs. Built on
// ukemi's one thread pool (engine/common/thread_pool.h, also the adaptive_mpc preview's), which
// stays internal: a function is all a caller needs of it, and it keeps threads out of the
// installed plain-data headers. It is public, not hidden inside the batch functions, because a
// caller's own per-run work (the tool's `run` and `check`: simulate, write, draw its status
// line, print in order) is its own.
#include <cstddef>
#include <functional>

namespace ukemi {

/// Calls work(i) for every i in [0, n) on up to `jobs` threads (the calling thread and
/// jobs − 1 others; jobs ≤ 1: all on the caller, as work(0), done(0), work(1), ...), and done(i)
/// in increasing i, one at a time, as soon as work(0) … work(i) have returned. done runs on
/// whichever thread finished that prefix, never two at once, so it may print and update the
/// caller's state without a lock; work(i) must touch only item i's state. Returns when every
/// done has run. An exception from work or done is rethrown (the first one) after every work
/// has run; no done is called after it.
void RunInOrder(size_t n, int jobs, const std::function<void(size_t i)>& work,
                const std::function<void(size_t i)>& done);

}  // namespace ukemi
