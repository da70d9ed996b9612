// The particle filter's worker threads (filters/src/internal/thread_pool.h).
#include "internal/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <vector>

namespace foa::filters::internal {
namespace {

TEST(ThreadPoolTest, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    for (int round = 0; round < 50; ++round) {
      const int count = round % 7 == 0 ? round / 7 : 300 + round;  // includes 0 and 1
      std::vector<std::atomic<int>> runs(count);
      pool.ParallelFor(count, [&](int i) { runs[i].fetch_add(1); });
      for (int i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1) << threads << " " << i;
    }
  }
}

// A task that runs out of memory on a worker thread ended the process
// (std::terminate: two lines and SIGABRT, where foa promises one line and
// exit status 1); on the calling thread it left ParallelFor while the
// workers still ran the task. Now the first exception of any thread reaches
// the caller after every thread has stopped, and the pool is usable again.
TEST(ThreadPoolTest, AnExceptionOfAnyThreadReachesTheCallerOnceAllStop) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    for (int round = 0; round < 20; ++round) {
      std::atomic<int> started{0};
      EXPECT_THROW(pool.ParallelFor(64,
                                    [&](int) {
                                      started.fetch_add(1);
                                      throw std::bad_alloc();
                                    }),
                   std::bad_alloc);
      EXPECT_GE(started.load(), 1);
      std::vector<std::atomic<int>> runs(100);
      pool.ParallelFor(100, [&](int i) { runs[i].fetch_add(1); });
      for (int i = 0; i < 100; ++i) ASSERT_EQ(runs[i].load(), 1) << threads << " " << i;
    }
  }
}

}  // namespace
}  // namespace foa::filters::internal
