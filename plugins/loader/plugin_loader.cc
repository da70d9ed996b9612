#include "foa/plugins/loader/plugin_loader.h"

#include <dlfcn.h>

#include <exception>
#include <filesystem>
#include <system_error>

#include "foa/input_error.h"
#include "foa/logger.h"
#include "foa/plugin_api.h"

namespace foa::plugins {
namespace {

namespace fs = std::filesystem;

// The option the path came from, as the command line names it.
const char* const kOption = "--plugin";

// The dynamic loader's last error, without the "PATH: " it often starts
// with: the InputError names the path already.
std::string LoaderError(const std::string& opened_path) {
  const char* error = dlerror();
  std::string message = error != nullptr ? error : "unknown error";
  const std::string prefix = opened_path + ": ";
  if (message.starts_with(prefix)) message.erase(0, prefix.size());
  return message;
}

}  // namespace

void LoadPlugin(const std::string& path, MetricRegistry& metrics, AssignerRegistry& assigners) {
  auto fail = [&path](const std::string& message) { throw InputError(path, kOption, message); };
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) fail("no such file");
  if (fs::is_directory(status)) fail("is a directory, not a shared library");
  // dlopen would wait on a FIFO for a writer, and read a device without end.
  if (!fs::is_regular_file(status)) fail("is not a regular file, so not a shared library");

  // An absolute path, so that dlopen never searches the library path.
  const std::string absolute = fs::absolute(path, error).string();
  if (error) fail("cannot make the path absolute: " + error.message());
  dlerror();  // clear any stale error
  void* library = dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) fail("cannot load it as a shared library: " + LoaderError(absolute));
  void* symbol = dlsym(library, kPluginEntryPoint);
  if (symbol == nullptr) {
    fail(std::string("exports no function ") + kPluginEntryPoint +
         ", so it is not a foa plugin (a plugin declares one with FOA_DECLARE_PLUGIN, "
         "foa/plugin_api.h)");
  }
  // POSIX guarantees that a function's address survives the round trip
  // through dlsym's void*.
  const auto entry_point = reinterpret_cast<PluginEntryPoint>(symbol);

  const PluginContext context{.abi_version = kPluginAbiVersion,
                              .metrics = &metrics,
                              .assigners = &assigners,
                              .logger = logger()};
  int plugin_version = 0;
  try {
    plugin_version = entry_point(&context);
  } catch (const InputError& thrown) {
    fail("registration failed: " + thrown.message());
  } catch (const std::exception& thrown) {
    fail(std::string("registration failed: ") + thrown.what());
  } catch (...) {
    fail("registration failed: it threw something that is not a std::exception");
  }
  if (plugin_version != kPluginAbiVersion) {
    fail("built against foa plugin ABI version " + std::to_string(plugin_version) +
         ", but this foa has plugin ABI version " + std::to_string(kPluginAbiVersion) +
         ": rebuild the plugin against this foa");
  }
  logger()->debug("{}: plugin loaded", path);
}

}  // namespace foa::plugins
