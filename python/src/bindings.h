// The pieces of the Python module `foa` (docs/python.md), one Bind function
// per source file, called in order by module.cc, and what they share.
//
// Errors cross into Python as the library's channels say (STYLE.md §5):
// foa::InputError (bad arrays, names, options, files) becomes ValueError with
// the same one line `foa` prints, foa::InvariantError becomes RuntimeError,
// and an algorithm's outcome stays the Assignment's status.
//
// Warnings:
//  1. The module's registries (Registries()) hold the built-ins, the loaded
//     plugins and the metrics registered from Python. They are filled from
//     Python only, under the GIL; solving reads them with the GIL released.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/candidate_set.h"
#include "foa/registry.h"
#include "foa/scene.h"
#include "foa/target_belief.h"

namespace foa::python {

namespace py = pybind11;

// The module's registries: the built-ins first, then what Python adds.
struct ModuleRegistries {
  MetricRegistry metrics;
  AssignerRegistry assigners;
};
ModuleRegistries& Registries();

// LoadPlugin() into Registries().
void LoadPlugin(const std::string& path);

// An explicit instance: its candidates, immutable once made.
struct Candidates {
  std::shared_ptr<const CandidateSet> set;
};

// A scene-form instance: the scene, a belief per target, the metric that
// rates the pairs and delta_0.
struct SceneInstance {
  std::shared_ptr<const Scene> scene;
  std::vector<TargetBelief> beliefs;
  std::string metric;
  double threshold;
};

// The tracks `tracks` as a structured array (sensor_a, sensor_b, target,
// error): a view of `owner`'s memory when `owner` is given, else a copy.
py::array TrackArray(std::span<const CandidateTrack> tracks, py::handle owner = py::handle());

// The stats of `result` over `num_candidates` candidates as a dict: the
// members of the assignment JSON's "stats".
py::dict Stats(const AssignmentResult& result, int num_candidates);

// An assigner's parameters from keyword arguments, a keyword's underscores
// read as the name's dashes (swap_size=4 is "swap-size"). A value that is not
// an int or a float is an InputError (ValueError) of `source`, naming the
// keyword.
Parameters ToParameters(const py::kwargs& params, const std::string& source);

// A belief from Python: a foa.TargetBelief, or a mean [x, y] (no covariance).
TargetBelief ToBelief(py::handle belief);

void BindArrays(py::module_& module);
void BindInstances(py::module_& module);
void BindSolve(py::module_& module);
void BindRegistries(py::module_& module);
void BindPythonMetric(py::module_& module);
void BindFilters(py::module_& module);
void BindPlanner(py::module_& module);

}  // namespace foa::python
