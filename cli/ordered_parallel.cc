#include "cli/ordered_parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace ukemi {

void RunOrdered(size_t n, int jobs, const std::function<void(size_t)>& work,
                const std::function<void(size_t)>& done) {
  if (jobs <= 1 || n <= 1) {
    for (size_t i = 0; i < n; ++i) {
      work(i);
      done(i);
    }
    return;
  }
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::condition_variable finished_cv;
  std::vector<char> finished(n, 0);
  std::vector<std::thread> workers;
  const size_t count = std::min(n, static_cast<size_t>(jobs));
  for (size_t w = 0; w < count; ++w) {
    workers.emplace_back([&] {
      for (size_t i = next++; i < n; i = next++) {
        work(i);
        {
          std::lock_guard<std::mutex> lock(mutex);
          finished[i] = 1;
        }
        finished_cv.notify_all();
      }
    });
  }
  for (size_t i = 0; i < n; ++i) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      finished_cv.wait(lock, [&] { return finished[i] != 0; });
    }
    done(i);
  }
  for (std::thread& t : workers) t.join();
}

}  // namespace ukemi
