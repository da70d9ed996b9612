// The Open MPI side of MpiWorld (internal/mpi_world.h), built as the module
// libfoa_campaign_mpi.so. It links MPI and nothing of foa, so that loading it
// brings no second copy of foa's code into the process.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "internal/mpi_world.h"

namespace foa::simulation::internal {
namespace {

enum Tag : int { kRequest = 1, kResult = 2, kCell = 3 };
// Waiting is by MPI_Iprobe and a sleep of a millisecond, not a blocking
// receive: Open MPI's blocking calls spin, and a spinning rank 0 would take
// a core from its own workers.
constexpr auto kPollInterval = std::chrono::milliseconds(1);

// Waits for a message from `source` with `tag` (either may be MPI_ANY_*).
MPI_Status AwaitMessage(int source, int tag) {
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return status;
    std::this_thread::sleep_for(kPollInterval);
  }
}

class OpenMpiWorld final : public MpiWorld {
 public:
  OpenMpiWorld() {
    // Open MPI tries UCX first, whose probing of network devices takes 0.2
    // of MPI_Init's 0.3 s here; a campaign's messages are a cell number and
    // a cell's JSON, which its ob1 layer (shared memory, TCP) carries as
    // well. A choice made with `mpirun --mca pml ...` or OMPI_MCA_pml stays.
    setenv("OMPI_MCA_pml", "ob1", /*overwrite=*/0);
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error(
          "this MPI library does not let threads take turns calling it (MPI_THREAD_SERIALIZED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~OpenMpiWorld() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  bool BroadcastFromRoot(bool ok) override {
    int flag = ok ? 1 : 0;
    MPI_Bcast(&flag, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return flag == 1;
  }

  void ServeCells(const std::function<std::optional<long long>()>& next,
                  const std::function<void(const std::string&)>& finish,
                  int workers_per_rank) override {
    long long workers_left = static_cast<long long>(size_ - 1) * workers_per_rank;
    std::string bytes;
    while (workers_left > 0) {
      const MPI_Status status = AwaitMessage(MPI_ANY_SOURCE, MPI_ANY_TAG);
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      bytes.resize(static_cast<std::size_t>(count));
      MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kResult) {
        finish(bytes);
        continue;
      }
      if (status.MPI_TAG != kRequest) {
        throw std::logic_error("unexpected MPI message tag " + std::to_string(status.MPI_TAG));
      }
      const std::optional<long long> cell = next();
      long long answer = cell.value_or(-1);
      MPI_Send(&answer, 1, MPI_LONG_LONG, status.MPI_SOURCE, kCell, MPI_COMM_WORLD);
      if (!cell) --workers_left;
    }
  }

  [[noreturn]] void Abort(const std::string& why) override {
    std::fprintf(stderr, "%s\n", why.c_str());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 2);
    std::abort();  // MPI_Abort does not return
  }

  std::optional<long long> NextCell(const std::string* finished) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished != nullptr) {
      MPI_Send(finished->data(), static_cast<int>(finished->size()), MPI_CHAR, 0, kResult,
               MPI_COMM_WORLD);
    }
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kRequest, MPI_COMM_WORLD);
    AwaitMessage(0, kCell);
    long long cell = -1;
    MPI_Recv(&cell, 1, MPI_LONG_LONG, 0, kCell, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (cell < 0) return std::nullopt;
    return cell;
  }

 private:
  int rank_ = 0;
  int size_ = 1;
  std::mutex mutex_;  // ranks > 0: one exchange at a time
};

}  // namespace
}  // namespace foa::simulation::internal

extern "C" foa::simulation::internal::MpiWorld* foa_campaign_mpi_join() {
  return new foa::simulation::internal::OpenMpiWorld();
}
