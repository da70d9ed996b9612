// What the launcher's environment says (campaign.h), and MpiWorld's loader
// (internal/mpi_world.h): the MPI module is opened only when a launcher
// started this process as one of several ranks. Built without MPI
// (FOA_HAVE_MPI 0) there is no module, and JoinIfLaunched() is null.
#include "internal/mpi_world.h"

#include <dlfcn.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include "foa/input_error.h"
#include "foa/simulation/campaign.h"

namespace foa::simulation {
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

}  // namespace

const bool kBuiltWithMpi = FOA_HAVE_MPI;

LauncherRank RankFromLauncher() {
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                   std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const std::optional<int> r = IntegerVariable(rank), s = IntegerVariable(size);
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

namespace internal {

std::unique_ptr<MpiWorld> MpiWorld::JoinIfLaunched() {
  if (!kBuiltWithMpi || RankFromLauncher().size <= 1) return nullptr;
#if FOA_HAVE_MPI
  // The module in the build tree, else where it is installed; FOA_MPI_MODULE
  // names another. Never closed: MPI does not survive being unloaded.
  std::string tried;
  void* module = nullptr;
  const char* chosen = std::getenv("FOA_MPI_MODULE");
  for (const char* path : {chosen, FOA_MPI_MODULE_BUILD_PATH, FOA_MPI_MODULE_INSTALL_PATH}) {
    if (path == nullptr || *path == '\0') continue;
    module = dlopen(path, RTLD_NOW | RTLD_GLOBAL);
    if (module != nullptr) break;
    tried += std::string(tried.empty() ? "" : "; ") + dlerror();
    if (path == chosen) break;  // a module named explicitly is the only one tried
  }
  if (module == nullptr) {
    throw InputError("campaign", "", "cannot load foa's MPI module: " + tried);
  }
  using Join = MpiWorld* (*)();
  const auto join = reinterpret_cast<Join>(dlsym(module, "foa_campaign_mpi_join"));
  if (join == nullptr) {
    throw InputError("campaign", "", std::string("not foa's MPI module: ") + dlerror());
  }
  return std::unique_ptr<MpiWorld>(join());
#else
  return nullptr;
#endif
}

}  // namespace internal
}  // namespace foa::simulation
