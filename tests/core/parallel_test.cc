// foa::ParallelFor, the shared pool every parallel stage runs on
// (foa/parallel.h).
#include "foa/parallel.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <new>
#include <thread>
#include <vector>

namespace foa {
namespace {

TEST(ParallelForTest, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 4}) {
    for (int round = 0; round < 50; ++round) {
      const int count = round % 7 == 0 ? round / 7 : 300 + round;  // includes 0 and 1
      std::vector<std::atomic<int>> runs(count);
      ParallelFor(count, threads, [&](int i) { runs[i].fetch_add(1); });
      for (int i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1) << threads << " " << i;
    }
  }
}

TEST(ParallelForTest, OneThreadRunsInOrderOnTheCaller) {
  std::vector<int> seen;
  const std::thread::id caller = std::this_thread::get_id();
  ParallelFor(100, 1, [&](int i) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    seen.push_back(i);
  });
  ASSERT_EQ(seen.size(), 100u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

// Inside an arena of 8 threads (more than this machine may have cores), a
// loop of num_threads = 3 never has more than 3 tasks running at once.
TEST(ParallelForTest, NeverRunsMoreThanItsThreadsAtOnce) {
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 8);
  tbb::task_arena eight(8);
  for (int threads : {1, 2, 3}) {
    std::atomic<int> running{0};
    std::atomic<int> most{0};
    eight.execute([&] {
      ParallelFor(60, threads, [&](int) {
        const int now = ++running;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --running;
      });
    });
    EXPECT_LE(most.load(), threads);
    EXPECT_GE(most.load(), 1);
  }
}

// The first exception of any thread reaches the caller once all have
// stopped, no index starts after it, and the next loop runs in full.
TEST(ParallelForTest, AnExceptionStopsTheLoopAndReachesTheCaller) {
  for (int threads : {1, 2, 4}) {
    for (int round = 0; round < 10; ++round) {
      std::atomic<int> started{0};
      EXPECT_THROW(ParallelFor(1000, threads,
                               [&](int i) {
                                 started.fetch_add(1);
                                 if (i == 0) throw std::bad_alloc();
                                 std::this_thread::sleep_for(std::chrono::microseconds(100));
                               }),
                   std::bad_alloc);
      EXPECT_GE(started.load(), 1);
      EXPECT_LT(started.load(), 1000) << threads;
      std::vector<std::atomic<int>> runs(100);
      ParallelFor(100, threads, [&](int i) { runs[i].fetch_add(1); });
      for (int i = 0; i < 100; ++i) ASSERT_EQ(runs[i].load(), 1) << threads << " " << i;
    }
  }
}

// Loops inside loops, and loops from several threads at once, all finish,
// and a task's thread_local state is still its own after an inner loop: a
// waiting thread runs only its own loop's indices (warning 4). Eight pool
// threads, so that inner lanes are stolen while their loop's caller waits.
TEST(ParallelForTest, NestedAndConcurrentLoopsKeepEachThreadsOwnState) {
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 8);
  tbb::task_arena eight(8);
  thread_local int owner = -1;
  std::atomic<int> inner_runs{0};
  std::atomic<int> foreign{0};
  const auto outer = [&](int base) {
    eight.execute([&] {
      ParallelFor(40, 8, [&](int i) {
        owner = base + i;
        ParallelFor(30, 8, [&](int) {
          inner_runs.fetch_add(1);
          std::this_thread::sleep_for(std::chrono::microseconds(20));
        });
        if (owner != base + i) foreign.fetch_add(1);
      });
    });
  };
  std::vector<std::thread> callers;
  for (int c = 0; c < 3; ++c) callers.emplace_back(outer, 1000 * c);
  for (std::thread& caller : callers) caller.join();
  EXPECT_EQ(inner_runs.load(), 3 * 40 * 30);
  EXPECT_EQ(foreign.load(), 0);
}

}  // namespace
}  // namespace foa
