// Registry: named factories for an extension point (metrics, assigners).
//
// Filled explicitly — foa::plugins::RegisterBuiltins(), a user's own
// registration call, or a runtime plugin's registration function — never by
// static self-registering objects, which vanish from static libraries.
//
//   foa::MetricRegistry metrics;
//   metrics.Register("baseline", "1 / baseline, m^-1",
//                    [] { return std::make_unique<BaselineMetric>(); });
//   std::unique_ptr<foa::ErrorMetric> metric = metrics.Create("baseline");
//
// A factory may take numeric parameters by name (line-ptas's "epsilon"):
//
//   assigners.Register("line-ptas", "Table 2", {{"epsilon", "in (0, 1], default 0.5"}},
//                      [](const foa::Parameters& parameters, std::string* why)
//                          -> std::unique_ptr<foa::Assigner> { ... });
//   auto ptas = assigners.Create("line-ptas", {{"epsilon", 0.25}});
//
// Warnings:
//  1. Registering a name twice throws InputError; so does Create() with an
//     unknown name, and its message lists the known names.
//  2. A parameter the entry does not declare, or a value its factory
//     refuses (the factory returns null with why), throws InputError.
//  3. Not synchronised: register everything before using the registry from
//     several threads (Create() is const and safe to call concurrently).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "foa/input_error.h"

namespace foa {

// Numeric parameters of a factory, by name.
using Parameters = std::map<std::string, double, std::less<>>;

// A parameter an entry takes: its name and what it means (range, unit,
// default), for listings.
struct ParameterInfo {
  std::string name;
  std::string description;
};

template <typename Interface>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Interface>()>;
  // Returns the instance for `parameters` (those given; absent ones take
  // their defaults), or null with what is wrong in *why.
  using ParameterizedFactory =
      std::function<std::unique_ptr<Interface>(const Parameters& parameters, std::string* why)>;

  // `kind` names what is registered ("metric", "assigner") in messages.
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void Register(std::string name, std::string description, Factory factory) {
    Register(std::move(name), std::move(description), {},
             [factory = std::move(factory)](const Parameters&, std::string*) { return factory(); });
  }

  void Register(std::string name, std::string description, std::vector<ParameterInfo> parameters,
                ParameterizedFactory factory) {
    if (entries_.contains(name)) {
      throw InputError("registry", name, kind_ + " '" + name + "' is registered already");
    }
    entries_.emplace(std::move(name),
                     Entry{std::move(description), std::move(parameters), std::move(factory)});
  }

  bool Contains(std::string_view name) const { return entries_.find(name) != entries_.end(); }

  // A new instance; throws InputError naming the known names when `name` is
  // not registered, and warning 2's errors. `source` is where the name came
  // from (a file or "command line"), `location` the field or option that
  // held it, `parameter_location` the one that held the parameters (empty:
  // `location`).
  std::unique_ptr<Interface> Create(std::string_view name, const std::string& source = "registry",
                                    const std::string& location = "") const {
    return Create(name, Parameters{}, source, location);
  }

  std::unique_ptr<Interface> Create(std::string_view name, const Parameters& parameters,
                                    const std::string& source = "registry",
                                    const std::string& location = "",
                                    const std::string& parameter_location = "") const {
    const Entry& entry = Find(name, source, location);
    const std::string& at = parameter_location.empty() ? location : parameter_location;
    for (const auto& [parameter, unused] : parameters) {
      bool declared = false;
      std::string declared_names;
      for (const ParameterInfo& info : entry.parameters) {
        declared = declared || info.name == parameter;
        declared_names += (declared_names.empty() ? "" : ", ") + info.name;
      }
      if (!declared) {
        throw InputError(source, at,
                         kind_ + " '" + std::string(name) + "' takes no parameter '" + parameter +
                             "'" +
                             (declared_names.empty() ? " (it takes none)"
                                                     : " (it takes: " + declared_names + ")"));
      }
    }
    std::string why;
    std::unique_ptr<Interface> instance = entry.factory(parameters, &why);
    if (instance == nullptr) {
      throw InputError(source, at, kind_ + " '" + std::string(name) + "': " + why);
    }
    return instance;
  }

  // Registered names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const auto& [name, unused] : entries_) result.push_back(name);
    return result;
  }

  const std::string& description(std::string_view name) const {
    return Find(name, "registry", std::string(name)).description;
  }

  // The parameters `name` takes (empty for most).
  const std::vector<ParameterInfo>& parameters(std::string_view name) const {
    return Find(name, "registry", std::string(name)).parameters;
  }

 private:
  struct Entry {
    std::string description;
    std::vector<ParameterInfo> parameters;
    ParameterizedFactory factory;
  };

  const Entry& Find(std::string_view name, const std::string& source,
                    const std::string& location) const {
    auto entry = entries_.find(name);
    if (entry == entries_.end()) {
      std::string known;
      for (const auto& [known_name, unused] : entries_) {
        known += (known.empty() ? "" : ", ") + known_name;
      }
      throw InputError(source, location,
                       "unknown " + kind_ + " '" + std::string(name) + "' (known: " + known + ")");
    }
    return entry->second;
  }

  std::string kind_;
  std::map<std::string, Entry, std::less<>> entries_;
};

class ErrorMetric;
class Assigner;

struct MetricRegistry : Registry<ErrorMetric> {
  MetricRegistry() : Registry("metric") {}
};
struct AssignerRegistry : Registry<Assigner> {
  AssignerRegistry() : Registry("assigner") {}
};

}  // namespace foa
