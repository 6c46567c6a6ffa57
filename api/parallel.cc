#include "ukemi/parallel.h"

#include <algorithm>

#include "engine/common/thread_pool.h"

namespace ukemi {

void RunInOrder(size_t n, int jobs, const std::function<void(size_t i)>& work,
                const std::function<void(size_t i)>& done) {
  if (n == 0) return;
  // No more threads than items: a pool's threads start and stop with it.
  const size_t threads = std::min(n, static_cast<size_t>(std::max(jobs, 1)));
  ThreadPool pool(static_cast<int>(threads));
  pool.RunOrdered(n, work, done);
}

}  // namespace ukemi
