#pragma once
// Runs independent items on up to `jobs` threads and reports them in input order.
#include <cstddef>
#include <functional>

namespace ukemi {

/// Calls `work(i)` for i in [0, n) on up to `jobs` worker threads (jobs ≤ 1: on this thread),
/// and `done(i)` on the calling thread in increasing i, each as soon as items 0..i are finished.
/// `work` must not throw.
void RunOrdered(size_t n, int jobs, const std::function<void(size_t)>& work,
                const std::function<void(size_t)>& done);

}  // namespace ukemi
