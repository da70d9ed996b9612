// MpiWorld: the MPI job a campaign's process is one rank of, and the three
// messages its ranks exchange (campaign.h): a worker of rank r > 0 asks
// rank 0 for a cell (kRequest), rank 0 answers with a cell index or -1, no
// more (kCell), and the worker sends the finished cell's JSON (kResult)
// before its next request. Only the thread that joined calls MPI on rank 0;
// on the other ranks every call is under one mutex (MPI_THREAD_SERIALIZED).
//
// Waiting is by MPI_Iprobe and a sleep of a millisecond, not a blocking
// receive: Open MPI's blocking calls spin, and a spinning rank 0 would take
// a core from the workers.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "foa/simulation/campaign.h"

namespace foa::simulation::internal {

class MpiWorld {
 public:
  // The job's world when a launcher started this process with more than one
  // rank and the build has MPI; else null.
  static std::unique_ptr<MpiWorld> JoinIfLaunched();
  ~MpiWorld();  // MPI_Finalize
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0's `ok` on every rank (a collective call).
  bool BroadcastFromRoot(bool ok);

  // Rank 0: answers the other ranks' requests from `next` and hands their
  // results to `finish` until each of their `workers_per_rank` workers has
  // been told there is no more.
  void ServeCells(const std::function<std::optional<long long>()>& next,
                  const std::function<void(const std::string&)>& finish, int workers_per_rank);

  // Ends every rank of the job (MPI_Abort), after `why` on stderr: for a
  // failure of rank 0 while other ranks wait on it.
  [[noreturn]] void Abort(const std::string& why);

  // Ranks > 0, from any thread: sends `finished` (a cell's JSON) when
  // given, then asks for the next cell; nullopt: no more.
  std::optional<long long> NextCell(const std::string* finished);

 private:
  MpiWorld(int rank, int size) : rank_(rank), size_(size) {}

  int rank_;
  int size_;
  std::mutex mutex_;  // ranks > 0: one exchange at a time
};

}  // namespace foa::simulation::internal
