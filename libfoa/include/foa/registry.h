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
// Warnings:
//  1. Registering a name twice throws InputError; so does Create() with an
//     unknown name, and its message lists the known names.
//  2. Not synchronised: register everything before using the registry from
//     several threads (Create() is const and safe to call concurrently).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "foa/input_error.h"

namespace foa {

template <typename Interface>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Interface>()>;

  // `kind` names what is registered ("metric", "assigner") in messages.
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void Register(std::string name, std::string description, Factory factory) {
    if (entries_.contains(name)) {
      throw InputError("registry", name, kind_ + " '" + name + "' is registered already");
    }
    entries_.emplace(std::move(name), Entry{std::move(description), std::move(factory)});
  }

  bool Contains(std::string_view name) const { return entries_.find(name) != entries_.end(); }

  // A new instance; throws InputError naming the known names when `name` is
  // not registered. `source` is where the name came from (a file or
  // "command line"), `location` the field or option that held it.
  std::unique_ptr<Interface> Create(std::string_view name, const std::string& source = "registry",
                                    const std::string& location = "") const {
    auto entry = entries_.find(name);
    if (entry == entries_.end()) {
      std::string known;
      for (const auto& [known_name, unused] : entries_) {
        known += (known.empty() ? "" : ", ") + known_name;
      }
      throw InputError(source, location,
                       "unknown " + kind_ + " '" + std::string(name) + "' (known: " + known + ")");
    }
    return entry->second.factory();
  }

  // Registered names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const auto& [name, unused] : entries_) result.push_back(name);
    return result;
  }

  const std::string& description(std::string_view name) const {
    auto entry = entries_.find(name);
    if (entry == entries_.end()) throw InputError("registry", std::string(name), "not registered");
    return entry->second.description;
  }

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };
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
