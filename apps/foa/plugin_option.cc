#include "plugin_option.h"

void AddPluginOption(CLI::App* command, std::vector<std::string>* paths) {
  command
      ->add_option("--plugin", *paths,
                   "Load the runtime plugin LIB (a shared library, docs/plugins.md) after the "
                   "built-in metrics and assigners, so that its names can be used; repeatable")
      ->type_name("LIB")
      ->allow_extra_args(false);
}
