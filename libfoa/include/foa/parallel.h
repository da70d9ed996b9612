// ParallelFor: how every parallel stage of foa runs on several threads. The
// valid-track builder, the assigners' components, the filter bank and a
// particle filter's blocks all hand their loops to the process's one shared
// pool of worker threads (oneTBB's), so that stages that run at once — two
// demo worlds' builders, say, or a bank whose particle filters are threaded
// themselves — share the machine's cores instead of each starting threads of
// its own.
//
//   foa::ParallelFor(static_cast<int>(filters.size()), num_threads,
//                    [&](int k) { filters[k].Predict(dt); });
//
// Warnings:
//  1. task(i) runs once for every i in [0, count), on at most num_threads
//     threads at once, the caller's included, and never on more than the
//     machine has cores: which thread runs an index varies, so a task's
//     result must depend on its index only.
//  2. Indices are handed out one at a time, in ascending order, from one
//     counter: an expensive index first keeps the threads ending together.
//  3. A task that throws stops the loop: no index starts after it, and the
//     first exception is rethrown here once every running task has returned.
//  4. Reentrant: a task may call ParallelFor, and several threads may call
//     it at once. While it waits, the calling thread runs only this loop's
//     indices, never another loop's, so what it keeps per thread
//     (thread_local scratch) stays its own.
//  5. With num_threads == 1 or count <= 1 every task runs on the calling
//     thread, in order, and no pool thread is started.
#pragma once

#include <functional>

namespace foa {

// num_threads >= 1 (FOA_CHECK); count <= 0 runs nothing.
void ParallelFor(int count, int num_threads, const std::function<void(int)>& task);

}  // namespace foa
