// A fixed set of worker threads for data-parallel loops: ParallelFor(count,
// task) calls task(i) for every i in [0, count) on the workers and the
// calling thread, and returns when all are done. Indices are handed out one
// at a time from a shared counter, so which thread runs an index varies;
// callers make each task's result depend on its index only. A task that
// throws (std::bad_alloc, say) stops the loop: ParallelFor rethrows the
// first exception once every thread has left the task.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace foa::filters::internal {

class ThreadPool {
 public:
  // num_threads >= 1 threads in all, the caller included.
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Not reentrant: one ParallelFor at a time. If tasks throw, the first
  // exception is rethrown here and some indices may not have run.
  void ParallelFor(int count, const std::function<void(int)>& task);

 private:
  void WorkerLoop();
  void RunTasks();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  std::uint64_t generation_ = 0;  // bumped per ParallelFor; guarded by mutex_
  int busy_workers_ = 0;          // guarded by mutex_
  bool stopping_ = false;         // guarded by mutex_
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  std::exception_ptr failure_;  // the first exception of a task; guarded by mutex_
};

}  // namespace foa::filters::internal
