// MpiWorld (internal/mpi_world.h), and what the launcher's environment says
// (campaign.h). Built without MPI (FOA_HAVE_MPI 0), JoinIfLaunched() is
// always null and the rest of MpiWorld is never reached.
#include "internal/mpi_world.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "foa/check.h"
#include "foa/simulation/campaign.h"

#if FOA_HAVE_MPI
#include <mpi.h>
#endif

namespace foa::simulation::internal {
namespace {

// The environment variable's integer value, or nullopt.
std::optional<int> IntegerVariable(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 1'000'000) return std::nullopt;
  return static_cast<int>(value);
}

#if FOA_HAVE_MPI
enum Tag : int { kRequest = 1, kResult = 2, kCell = 3 };
constexpr auto kPollInterval = std::chrono::milliseconds(1);

// Waits, without spinning, for a message from `source` with `tag` (either
// may be MPI_ANY_*), and returns its status.
MPI_Status AwaitMessage(int source, int tag) {
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return status;
    std::this_thread::sleep_for(kPollInterval);
  }
}
#endif

}  // namespace

}  // namespace foa::simulation::internal

namespace foa::simulation {

LauncherRank RankFromLauncher() {
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                   std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const std::optional<int> r = internal::IntegerVariable(rank),
                             s = internal::IntegerVariable(size);
    if (r && s && *r < *s) return {*r, *s};
  }
  return {};
}

std::string MpiNote() {
  if (kBuiltWithMpi || RankFromLauncher().size <= 1) return "";
  return "foa was built without MPI, so its ranks do not share the cells: rank 0 runs every "
         "cell, the others none. Install libopenmpi-dev and openmpi-bin, then configure and "
         "build again (cmake finds MPI; -DFOA_WITH_MPI=ON is the default).";
}

}  // namespace foa::simulation

namespace foa::simulation::internal {

#if FOA_HAVE_MPI

std::unique_ptr<MpiWorld> MpiWorld::JoinIfLaunched() {
  if (RankFromLauncher().size <= 1) return nullptr;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  FOA_CHECK(provided >= MPI_THREAD_SERIALIZED)
      << "this MPI library does not let threads take turns calling it (MPI_THREAD_SERIALIZED)";
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiWorld>(new MpiWorld(rank, size));
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

bool MpiWorld::BroadcastFromRoot(bool ok) {
  int flag = ok ? 1 : 0;
  MPI_Bcast(&flag, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return flag == 1;
}

void MpiWorld::ServeCells(const std::function<std::optional<long long>()>& next,
                          const std::function<void(const std::string&)>& finish,
                          int workers_per_rank) {
  FOA_CHECK(rank_ == 0) << "only rank 0 serves cells";
  long long workers_left = static_cast<long long>(size_ - 1) * workers_per_rank;
  std::string bytes;
  while (workers_left > 0) {
    MPI_Status status = AwaitMessage(MPI_ANY_SOURCE, MPI_ANY_TAG);
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    bytes.resize(static_cast<std::size_t>(count));
    MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kResult) {
      finish(bytes);
      continue;
    }
    FOA_CHECK(status.MPI_TAG == kRequest) << "unexpected MPI message tag " << status.MPI_TAG;
    const std::optional<long long> cell = next();
    long long answer = cell.value_or(-1);
    MPI_Send(&answer, 1, MPI_LONG_LONG, status.MPI_SOURCE, kCell, MPI_COMM_WORLD);
    if (!cell) --workers_left;
  }
}

void MpiWorld::Abort(const std::string& why) {
  std::fprintf(stderr, "%s\n", why.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 2);
  std::abort();  // MPI_Abort does not return
}

std::optional<long long> MpiWorld::NextCell(const std::string* finished) {
  FOA_CHECK(rank_ > 0) << "rank 0 takes its cells from its own queue";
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

#else  // !FOA_HAVE_MPI

std::unique_ptr<MpiWorld> MpiWorld::JoinIfLaunched() { return nullptr; }
MpiWorld::~MpiWorld() = default;
bool MpiWorld::BroadcastFromRoot(bool ok) { return ok; }
void MpiWorld::ServeCells(const std::function<std::optional<long long>()>&,
                          const std::function<void(const std::string&)>&, int) {
  FOA_CHECK(false) << "built without MPI";
}
std::optional<long long> MpiWorld::NextCell(const std::string*) {
  FOA_CHECK(false) << "built without MPI";
  return std::nullopt;
}
void MpiWorld::Abort(const std::string&) {
  FOA_CHECK(false) << "built without MPI";
  std::abort();
}

#endif

}  // namespace foa::simulation::internal
