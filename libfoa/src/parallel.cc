#include "foa/parallel.h"

#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>

#include "foa/check.h"

namespace foa {

void ParallelFor(int count, int num_threads, const std::function<void(int)>& task) {
  FOA_CHECK(num_threads >= 1) << "num_threads = " << num_threads;
  const int lanes = std::min(num_threads, count);
  if (lanes <= 1) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  // `lanes` tasks each take indices from `next` until none is left, so at
  // most `lanes` threads run the loop however many the pool has. A lane
  // that never gets a thread finds nothing left: a lane is not a promise of
  // a thread, only a limit.
  std::atomic<int> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  const auto lane = [&] {
    try {
      for (int i = next++; i < count; i = next++) task(i);
    } catch (...) {
      next = count;
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  // Isolated, so that while this thread waits for the lanes it takes no
  // task of an enclosing loop (warning 4).
  tbb::this_task_arena::isolate([&] {
    tbb::task_group group;
    for (int l = 1; l < lanes; ++l) group.run(lane);
    lane();
    group.wait();
  });
  if (failure) std::rethrow_exception(failure);
}

}  // namespace foa
