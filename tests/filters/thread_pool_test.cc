// The particle filter's worker threads (filters/src/internal/thread_pool.h).
#include "internal/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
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

}  // namespace
}  // namespace foa::filters::internal
