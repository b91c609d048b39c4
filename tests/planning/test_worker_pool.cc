// WorkerPool: every index once, the caller taking part, and the first
// exception ending the loop.
#include "cograsp/planning/worker_pool.h"

#include <atomic>
#include <stdexcept>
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
  try {
    pool.ParallelFor(n, [&](int i) {
      ++started;
      if (i == thrower) throw std::runtime_error("stop at " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "stop at " + std::to_string(thrower));
  }
  // Indices are handed out in order, so at most the thrower, the ones before
  // it and one per other thread in flight ran; none of the rest.
  EXPECT_LE(started.load(), thrower + GetParam().threads);
  // The pool still works afterwards.
  std::atomic<int> after{0};
  pool.ParallelFor(n, [&](int) { ++after; });
  EXPECT_EQ(after.load(), n);
}

INSTANTIATE_TEST_SUITE_P(Sizes, WorkerPoolTest,
                         ::testing::Values(PoolCase{1, 50}, PoolCase{2, 1000}, PoolCase{4, 20000}));

}  // namespace
}  // namespace cograsp
