// WorkerPool: every index once, the caller taking part, and the first
// exception ending the loop.
#include "cograsp/planning/worker_pool.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace cograsp {
namespace {

struct PoolCase {
  int threads;
  int n;
};

class WorkerPoolTest : public ::testing::TestWithParam<PoolCase> {};

TEST_P(WorkerPoolTest, RunsEveryIndexExactlyOnce) {
  WorkerPool pool(GetParam().threads);
  for (int loop = 0; loop < 3; ++loop) {  // the pool is reused between loops
    std::vector<std::atomic<int>> runs(static_cast<std::size_t>(GetParam().n));
    pool.ParallelFor(GetParam().n, [&](int i) { ++runs[static_cast<std::size_t>(i)]; });
    for (int i = 0; i < GetParam().n; ++i) EXPECT_EQ(runs[static_cast<std::size_t>(i)], 1) << i;
  }
}

TEST_P(WorkerPoolTest, TheFirstExceptionEndsTheLoopAndIsRethrown) {
  WorkerPool pool(GetParam().threads);
  const int n = GetParam().n;
  const int thrower = n / 10;
  std::atomic<int> started{0};
  std::atomic<bool> gave_up{false};
  try {
    pool.ParallelFor(n, [&](int i) {
      ++started;
      if (i == thrower) throw std::runtime_error("stop at " + std::to_string(i));
      if (i < thrower) return;
      // A body after the thrower waits until the pool has recorded the
      // exception, so the result does not depend on how long unwinding takes
      // (long under the sanitizers) against how fast the other threads run.
      const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (!pool.Stopping() && !gave_up) {
        if (std::chrono::steady_clock::now() > limit) {
          gave_up = true;
          return;
        }
        std::this_thread::yield();
      }
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "stop at " + std::to_string(thrower));
  }
  EXPECT_FALSE(gave_up) << "the pool never reported that the loop was ending";
  EXPECT_TRUE(pool.Stopping());
  // Indices are handed out in order and each other thread holds at most one
  // index until the exception is recorded, so at most the thrower, the ones
  // before it and one per other thread ran; none of the rest.
  EXPECT_LE(started.load(), thrower + GetParam().threads);
  // The pool still works afterwards, and a loop without exception never stops.
  std::atomic<int> after{0};
  std::atomic<bool> stopped_early{false};
  pool.ParallelFor(n, [&](int) {
    ++after;
    if (pool.Stopping()) stopped_early = true;
  });
  EXPECT_EQ(after.load(), n);
  EXPECT_FALSE(stopped_early);
  EXPECT_FALSE(pool.Stopping());
}

INSTANTIATE_TEST_SUITE_P(Sizes, WorkerPoolTest,
                         ::testing::Values(PoolCase{1, 50}, PoolCase{2, 1000}, PoolCase{4, 20000}));

}  // namespace
}  // namespace cograsp
