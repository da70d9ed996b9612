// foa.AttentionPlanner: one focus-of-attention step in one call — the
// library's AttentionPlanner (valid tracks, warm start, assigner), beliefs
// in, the sensor pair of each target out, the GIL released while it runs.
#include <pybind11/stl.h>

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "foa/attention_planner.h"
#include "foa/filters/filter_bank.h"
#include "foa/input_error.h"

namespace foa::python {
namespace {

using Summary = AttentionPlanner::Summary;

[[noreturn]] void Fail(const std::string& location, const std::string& message) {
  throw InputError("planner", location, message);
}

// The planner and the Python metric objects it may call: those need the GIL
// when the planner is destroyed.
struct PyPlanner {
  std::unique_ptr<AttentionPlanner> planner;
};

PyPlanner MakePlanner(const std::string& metric, const std::string& assigner,
                      const std::string& objective, double threshold, int num_threads,
                      const std::string& warm_start, double switch_cost, double time_limit,
                      bool bound, const py::kwargs& params) {
  AttentionPlanner::Options options;
  options.metric = metric;
  options.assigner = assigner;
  options.assigner_parameters = ToParameters(params, "planner");
  const std::optional<Objective> parsed = ParseObjective(objective);
  if (!parsed) {
    Fail("objective", "unknown objective '" + objective + "' (known: max-tracks, min-error)");
  }
  options.objective = *parsed;
  options.builder.threshold = threshold;
  options.builder.num_threads = num_threads;
  if (warm_start != "greedy" && warm_start != "previous") {
    Fail("warm_start", "unknown warm start '" + warm_start + "' (known: greedy, previous)");
  }
  options.warm_start = warm_start == "greedy" ? AttentionPlanner::WarmStart::kGreedy
                                              : AttentionPlanner::WarmStart::kPrevious;
  options.switch_cost = switch_cost;
  options.time_limit_seconds = time_limit;
  options.bound = bound;
  return {
      std::make_unique<AttentionPlanner>(options, Registries().metrics, Registries().assigners)};
}

Summary Plan(PyPlanner& self, const Scene& scene, const py::object& beliefs) {
  std::vector<TargetBelief> copied;
  if (py::isinstance<filters::FilterBank>(beliefs)) {
    copied = beliefs.cast<const filters::FilterBank&>().Beliefs();
  } else {
    for (py::handle belief : beliefs) copied.push_back(ToBelief(belief));
  }
  py::gil_scoped_release release;
  Summary summary = self.planner->Plan(scene, copied);
  // PlanSummary does not show the candidates: a list of summaries kept over
  // a run would hold every step's.
  summary.candidates = CandidateSet();
  return summary;
}

}  // namespace

void BindPlanner(py::module_& module) {
  py::class_<Summary>(module, "PlanSummary", "What one AttentionPlanner.plan() step did.")
      .def_property_readonly(
          "tracks", [](const Summary& self) { return TrackArray(self.tracks); },
          "The sensor pair of each tracked target, ordered by target.")
      .def_readonly("num_candidates", &Summary::num_candidates)
      .def_readonly("warm_start_tracks", &Summary::warm_start_tracks)
      .def_property_readonly(
          "status", [](const Summary& self) { return SolveStatusName(self.assignment.status); })
      .def_property_readonly("num_tracks",
                             [](const Summary& self) { return self.assignment.num_tracks; })
      .def_property_readonly("total_error",
                             [](const Summary& self) { return self.assignment.total_error; })
      .def_property_readonly("untracked_targets",
                             [](const Summary& self) { return self.assignment.untracked_targets; })
      .def_property_readonly(
          "stats", [](const Summary& self) { return Stats(self.assignment, self.num_candidates); })
      .def_readonly("metric_seconds", &Summary::metric_seconds)
      .def_readonly("build_seconds", &Summary::build_seconds)
      .def_readonly("assign_seconds", &Summary::assign_seconds)
      .def("brief_report", &Summary::BriefReport);

  py::class_<PyPlanner>(module, "AttentionPlanner",
                        "One focus-of-attention step per plan() call: the valid tracks of the "
                        "beliefs, greedy's (or the previous step's) warm start, the assigner.")
      .def(py::init(&MakePlanner), py::kw_only(), py::arg("metric") = "posterior-det",
           py::arg("assigner") = "2-local", py::arg("objective") = "max-tracks",
           py::arg("threshold") = std::numeric_limits<double>::infinity(),
           py::arg("num_threads") = 1, py::arg("warm_start") = "greedy",
           py::arg("switch_cost") = 0.0,
           py::arg("time_limit") = std::numeric_limits<double>::infinity(),
           py::arg("bound") = false,
           "The options of foa::AttentionPlanner::Options; the assigner's parameters as "
           "keyword arguments. Bad names or values raise ValueError.")
      .def("plan", &Plan, py::arg("scene"), py::arg("beliefs"),
           "One step: beliefs is a foa.filters.FilterBank or a list of TargetBelief (or "
           "means [x, y]), target k at position k.")
      .def(
          "reset", [](PyPlanner& self) { self.planner->Reset(); },
          "Forgets the previous assignment (warm_start='previous').");
}

}  // namespace foa::python
