// MpiWorld: the MPI job a campaign's process is one rank of, and the three
// messages its ranks exchange (campaign.h): a worker of rank r > 0 asks
// rank 0 for a cell (kRequest), rank 0 answers with a cell index or -1, no
// more (kCell), and the worker sends the finished cell's JSON (kResult)
// before its next request. Only the thread that joined calls MPI on rank 0;
// on the other ranks every call is under one mutex (MPI_THREAD_SERIALIZED).
//
// The Open MPI side is a module of its own, libfoa_campaign_mpi.so
// (mpi_module.cc), which JoinIfLaunched() loads only when a launcher started
// this process as one of several ranks. So `foa` and every program linking
// foa::simulation never load libmpi otherwise: loading it (and hwloc and
// udev with it) slows unrelated multithreaded code, e.g. the demo's
// assigners on two threads by about a third (docs/PERFORMANCE.md,
// "Campaigns").
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace foa::simulation::internal {

class MpiWorld {
 public:
  // The job's world when a launcher started this process with more than one
  // rank and the build has MPI; else null. Throws foa::InputError when the
  // module cannot be loaded, std::runtime_error when MPI cannot start.
  static std::unique_ptr<MpiWorld> JoinIfLaunched();
  virtual ~MpiWorld() = default;  // MPI_Finalize

  virtual int rank() const = 0;
  virtual int size() const = 0;

  // Rank 0's `ok` on every rank (a collective call).
  virtual bool BroadcastFromRoot(bool ok) = 0;

  // Rank 0: answers the other ranks' requests from `next` and hands their
  // results to `finish` until each of their `workers_per_rank` workers has
  // been told there is no more.
  virtual void ServeCells(const std::function<std::optional<long long>()>& next,
                          const std::function<void(const std::string&)>& finish,
                          int workers_per_rank) = 0;

  // Ends every rank of the job (MPI_Abort), after `why` on stderr: for a
  // failure of rank 0 while other ranks wait on it.
  [[noreturn]] virtual void Abort(const std::string& why) = 0;

  // Ranks > 0, from any thread: sends `finished` (a cell's JSON) when
  // given, then asks for the next cell; nullopt: no more.
  virtual std::optional<long long> NextCell(const std::string* finished) = 0;
};

}  // namespace foa::simulation::internal

// The module's one entry point: MPI_Init_thread and the world, owned by the
// caller; throws std::runtime_error when MPI cannot start as needed.
extern "C" foa::simulation::internal::MpiWorld* foa_campaign_mpi_join();
