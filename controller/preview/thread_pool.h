#pragma once
// A fixed pool of worker threads for the preview's per-contact work (thesis Fig. 4.3: one CPU per
// contact computes its polytope, then its LMPC). Run(n, f) calls f(0) … f(n − 1), each exactly
// once, spread over the workers and the calling thread, and returns when all are done. With one
// thread everything runs on the caller, in order: the serial switch.
//
// Determinism is the callers' part: each f(i) must write only its own slot and use only its own
// state (its own QP solver, for instance); the pool adds no shared state, so the results are the
// same bit for bit with any number of threads.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ukemi::preview {

class ThreadPool {
 public:
  /// `threads` ≥ 1 (smaller values mean 1): the caller plus threads − 1 workers.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// f(0), …, f(n − 1), then returns. An exception thrown by an f is rethrown here (the first
  /// one, after every index has run or been skipped).
  void Run(int n, const std::function<void(int)>& f);

 private:
  void Work();
  /// Runs indices until none is left; returns after the last one it ran.
  void Drain(std::unique_lock<std::mutex>& lock);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int next_ = 0, count_ = 0, running_ = 0;
  long long generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace ukemi::preview
