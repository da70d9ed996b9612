// A shared library whose entry point is misspelt (foa_register_plugins), for
// the loader's tests: it is refused as "not a foa plugin" and never called.
#include "foa/plugin_api.h"

extern "C" FOA_PLUGIN_EXPORT int foa_register_plugins(const foa::PluginContext* /*context*/) {
  return foa::kPluginAbiVersion;
}
