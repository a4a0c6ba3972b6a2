// core/parallel.h: an exception thrown inside an OpenMP parallel region (std::bad_alloc above all) is passed on
// after the region instead of calling std::terminate (issue 25: an abort, signal 6, under `ulimit -v`).
#include "symskel/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>
#include <vector>

namespace symskel::core {
namespace {

TEST(ParallelFailure, ABadAllocInsideAParallelLoopIsRethrownAfterIt) {
  ParallelFailure failure;
  std::vector<int> done(10000, 0);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < 10000; ++i) {
    failure.run([&] {
      if (i == 4321) throw std::bad_alloc();
      done[i] = 1;
    });
  }
  EXPECT_TRUE(failure.failed());
  EXPECT_THROW(failure.rethrow(), std::bad_alloc);
}

TEST(ParallelFailure, KeepsOneOfSeveralExceptionsAndSkipsTheRest) {
  ParallelFailure failure;
  std::atomic<int> ran{0};
#pragma omp parallel for schedule(static, 1)
  for (int i = 0; i < 1000; ++i) {
    failure.run([&] {
      ++ran;
      throw std::runtime_error("iteration failed");
    });
  }
  EXPECT_LT(ran.load(), 1000);  // after the first failure the remaining iterations are skipped
  EXPECT_THROW(failure.rethrow(), std::runtime_error);
}

TEST(ParallelFailure, NothingToRethrowWhenEveryIterationSucceeds) {
  ParallelFailure failure;
  std::vector<int> values(1000, 0);
#pragma omp parallel for
  for (int i = 0; i < 1000; ++i) failure.run([&] { values[i] = i; });
  EXPECT_FALSE(failure.failed());
  EXPECT_NO_THROW(failure.rethrow());
  EXPECT_EQ(values[999], 999);
}

}  // namespace
}  // namespace symskel::core
