#pragma once
/// @file A fixed pool of worker threads for data-parallel loops (both cores).

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cograsp {

/// Runs ParallelFor loops on a fixed set of threads. One loop at a time; the
/// calling thread takes part. The first exception thrown by the body ends the
/// loop: indices not yet started are skipped, and ParallelFor rethrows it once
/// the running ones have returned. The bodies still running when that happens
/// can see it through Stopping() and end early. A thread out of work polls for
/// 50 µs before it sleeps, so loops that follow each other closely do not wait
/// for wake-ups.
class WorkerPool {
 public:
  /// @p threads total threads including the caller; 0 = hardware concurrency.
  explicit WorkerPool(int threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Calls body(i) for every i in [0, n), spread over the threads.
  void ParallelFor(int n, const std::function<void(int)>& body);

  /// True once an exception has ended the current loop: no further index
  /// starts. Long bodies may poll it to give up early.
  bool Stopping() const { return stopping_.load(std::memory_order_acquire); }

  /// Threads that run a loop, the caller included.
  int size() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void WorkerLoop();
  void RunIndices();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* body_ = nullptr;
  int n_ = 0, next_ = 0;
  // Written under mutex_; atomic because threads poll them before they wait on
  // wake_ / done_ (a new loop often starts within microseconds).
  std::atomic<int> active_{0};
  std::atomic<long> generation_{0};
  bool stop_ = false;
  std::exception_ptr error_;
  std::atomic<bool> stopping_{false};
};

}  // namespace cograsp
