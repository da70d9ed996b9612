// foa.assigners(), foa.metrics(), foa.load_plugin(): the module's registries.
// The only file of the module that includes the plugins' headers.
#include <pybind11/stl.h>

#include "bindings.h"
#include "foa/assigner.h"
#include "foa/error_metric.h"
#include "foa/plugins/builtins.h"
#include "foa/plugins/loader/plugin_loader.h"

namespace foa::python {

ModuleRegistries& Registries() {
  // Never destroyed: a loaded plugin's factories live as long as the process.
  static ModuleRegistries* const registries = [] {
    auto* filled = new ModuleRegistries;
    plugins::RegisterBuiltins(filled->metrics, filled->assigners);
    return filled;
  }();
  return *registries;
}

void LoadPlugin(const std::string& path) {
  plugins::LoadPlugin(path, Registries().metrics, Registries().assigners);
}

namespace {

py::object Optional(const std::optional<double>& value) {
  return value ? py::object(py::float_(*value)) : py::object(py::none());
}

py::dict AssignerInfo(const std::string& name) {
  const AssignerRegistry& assigners = Registries().assigners;
  const AssignerTraits traits = assigners.Create(name)->traits();
  py::list objectives;
  for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
    if (traits.Supports(objective)) objectives.append(ObjectiveName(objective));
  }
  py::dict parameters;
  for (const ParameterInfo& parameter : assigners.parameters(name)) {
    parameters[py::str(parameter.name)] = parameter.description;
  }
  py::dict info;
  info["name"] = name;
  info["description"] = assigners.description(name);
  info["objectives"] = objectives;
  info["exact"] = traits.exact;
  info["max_tracks_ratio"] = Optional(traits.max_tracks_ratio);
  info["min_error_ratio"] = Optional(traits.min_error_ratio);
  info["needs_scene"] = traits.needs_scene;
  info["decomposable"] = traits.decomposable;
  info["parameters"] = parameters;
  info["summary"] = traits.summary;
  return info;
}

}  // namespace

void BindRegistries(py::module_& module) {
  module.def(
      "assigners",
      [] {
        py::list list;
        for (const std::string& name : Registries().assigners.names()) {
          list.append(AssignerInfo(name));
        }
        return list;
      },
      "Every registered assigner, sorted by name, as `foa assigners` lists them: a dict of "
      "name, description, objectives, exact, max_tracks_ratio, min_error_ratio (None when "
      "not proven), needs_scene, decomposable, parameters (name: meaning) and summary.");
  module.def(
      "metrics",
      [] {
        py::list list;
        for (const std::string& name : Registries().metrics.names()) {
          py::dict info;
          info["name"] = name;
          info["description"] = Registries().metrics.description(name);
          list.append(info);
        }
        return list;
      },
      "Every registered metric, sorted by name, as `foa metrics` lists them: a dict of name "
      "and description.");
  module.def("load_plugin", &LoadPlugin, py::arg("path"),
             "Loads a runtime plugin (.so) and registers its metrics and assigners beside the "
             "built-ins, as `foa --plugin` does; its errors are ValueError with the same line.");
}

}  // namespace foa::python
