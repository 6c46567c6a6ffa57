#include "engine/common/thread_pool.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace ukemi {

ThreadPool::ThreadPool(int threads) {
  for (int i = 1; i < std::max(threads, 1); ++i) workers_.emplace_back([this] { Work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::Drain(std::unique_lock<std::mutex>& lock) {
  while (job_ && next_ < count_) {
    const int i = next_++;
    ++running_;
    const std::function<void(int)>* job = job_;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*job)(i);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;
    if (--running_ == 0 && next_ >= count_) done_.notify_all();
  }
}

void ThreadPool::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  long long seen = generation_;
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    Drain(lock);
  }
}

void ThreadPool::Run(int n, const std::function<void(int)>& f) {
  if (n <= 0) return;
  if (workers_.empty()) {  // Serial: in order, on the caller.
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  job_ = &f;
  next_ = 0;
  count_ = n;
  running_ = 0;
  error_ = nullptr;
  ++generation_;
  wake_.notify_all();
  Drain(lock);  // The caller works too.
  done_.wait(lock, [&] { return next_ >= count_ && running_ == 0; });
  job_ = nullptr;
  const std::exception_ptr error = error_;
  error_ = nullptr;
  lock.unlock();
  if (error) std::rethrow_exception(error);
}

void ThreadPool::RunOrdered(size_t n, const std::function<void(size_t)>& work,
                            const std::function<void(size_t)>& done) {
  if (n > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("ThreadPool::RunOrdered: too many items");
  // The delivery state, apart from the pool's: which items are finished, the next one to hand
  // to `done`, and whether a thread is handing them out (the others then leave it to it).
  std::mutex mutex;
  std::vector<char> finished(n, 0);
  size_t next_done = 0;
  bool delivering = false, failed = false;
  Run(static_cast<int>(n), [&](int item) {
    const size_t i = static_cast<size_t>(item);
    try {
      work(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      failed = true;
      throw;
    }
    std::unique_lock<std::mutex> lock(mutex);
    finished[i] = 1;
    if (delivering) return;
    delivering = true;
    while (!failed && next_done < n && finished[next_done]) {
      const size_t k = next_done++;
      lock.unlock();
      try {
        done(k);
      } catch (...) {
        lock.lock();
        failed = true;
        delivering = false;
        throw;
      }
      lock.lock();
    }
    delivering = false;
  });
}

}  // namespace ukemi
