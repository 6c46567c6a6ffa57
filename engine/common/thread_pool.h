#pragma once
// The one pool of worker threads of ukemi: the preview's per-contact work (thesis Fig. 4.3: one
// CPU per contact computes its polytope, then its LMPC) and the scenes a batch runs at once
// (ukemi/parallel.h: `ukemi run --jobs`, compare, sweeps). A pool of T threads is the calling
// thread plus T − 1 workers; with one thread everything runs on the caller, in order: the serial
// switch.
//
// Determinism is the callers' part: each f(i) must write only its own slot and use only its own
// state (its own QP solver, for instance); the pool adds no shared state, so the results are the
// same bit for bit with any number of threads.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ukemi {

class ThreadPool {
 public:
  /// `threads` ≥ 1 (smaller values mean 1): the caller plus threads − 1 workers.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// f(0), …, f(n − 1), each exactly once, spread over the workers and the caller, then
  /// returns. An exception thrown by an f is rethrown here (the first one, after every index
  /// has run). One Run or RunOrdered at a time.
  void Run(int n, const std::function<void(int)>& f);

  /// work(0), …, work(n − 1) like Run, and done(i) for every i in increasing order, one at a
  /// time, as soon as work(0) … work(i) have returned: on the thread that completed that
  /// prefix (the caller with one thread: work(0), done(0), work(1), done(1), …). done never
  /// runs concurrently with another done. After an exception (from a work or a done) no
  /// further done is called; the first one is rethrown once every work has run.
  void RunOrdered(size_t n, const std::function<void(size_t)>& work,
                  const std::function<void(size_t)>& done);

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

}  // namespace ukemi
