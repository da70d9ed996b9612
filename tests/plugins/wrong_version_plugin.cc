// A runtime plugin built against another plugin ABI version, for the
// loader's tests. It keeps the frozen part of the protocol
// (foa/plugin_api.h), as a plugin built against the next foa would: it
// reports its own version and, the host's being different, registers nothing.
#include "foa/plugin_api.h"

extern "C" FOA_PLUGIN_EXPORT int foa_register_plugin(const foa::PluginContext* /*context*/) {
  return foa::kPluginAbiVersion + 1;
}
