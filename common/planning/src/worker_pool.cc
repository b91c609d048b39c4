#include "cograsp/planning/worker_pool.h"

#include <algorithm>
#include <chrono>

namespace cograsp {
namespace {

// How long a thread that has run out of work polls before it sleeps on a
// condition variable. The loops of a search come a few microseconds apart (the
// caller's sequential work between them); waking a sleeping thread takes tens
// of microseconds on a virtual machine (common/planning/README.md, Threads).
constexpr std::chrono::microseconds kSpin{50};

void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Polls @p done until it holds or kSpin has passed. Only a shortcut: callers
// check their condition again under the mutex afterwards.
template <class Done>
void SpinUntil(const Done& done) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int k = 0;; ++k) {
    if (done()) return;
    CpuRelax();
    if ((k & 63) == 63 && std::chrono::steady_clock::now() > until) return;
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads) {
  if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { WorkerLoop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::RunIndices() {
  for (;;) {
    int i;
    const std::function<void(int)>* body;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= n_) return;
      i = next_++;
      body = body_;
    }
    try {
      (*body)(i);
    } catch (...) {
      // The first exception ends the loop: ParallelFor rethrows it, so the
      // indices not started yet are skipped.
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      next_ = n_;
      stopping_.store(true, std::memory_order_release);
    }
  }
}

void WorkerPool::WorkerLoop() {
  long seen = 0;
  for (;;) {
    SpinUntil([&] { return generation_.load(std::memory_order_acquire) != seen; });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      ++active_;
    }
    RunIndices();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --active_;
    }
    done_.notify_all();
  }
}

void WorkerPool::ParallelFor(int n, const std::function<void(int)>& body) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1) {
    stopping_.store(false, std::memory_order_release);
    try {
      for (int i = 0; i < n; ++i) body(i);
    } catch (...) {
      stopping_.store(true, std::memory_order_release);
      throw;
    }
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    n_ = n;
    next_ = 0;
    error_ = nullptr;
    stopping_.store(false, std::memory_order_release);
    ++generation_;
  }
  wake_.notify_all();
  RunIndices();
  SpinUntil([&] { return active_.load(std::memory_order_acquire) == 0; });
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return active_ == 0 && next_ >= n_; });
    body_ = nullptr;
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace cograsp
