// foa.solve() and foa.Assignment: one assigner run on an instance, the
// GIL released while it builds and solves; the answer as numpy arrays and
// as the JSON of `foa solve` (the library's own formatter).
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.h"
#include "foa/assigner.h"
#include "foa/error_metric.h"
#include "foa/input_error.h"
#include "foa/io/assignment_json.h"
#include "foa/valid_track_builder.h"

namespace foa::python {
namespace {

const char* const kSource = "foa.solve";

[[noreturn]] void Fail(const std::string& argument, const std::string& message) {
  throw InputError(kSource, argument, message);
}

std::string Format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// An answer and what it was solved over: to_json() needs them all.
struct Assignment {
  AssignmentResult result;
  std::shared_ptr<const CandidateSet> candidates;
  std::string assigner;
  Objective objective = Objective::kMaxTracks;
  std::optional<std::string> metric;
  std::optional<double> threshold;

  std::vector<CandidateTrack> Tracks() const {
    std::vector<CandidateTrack> tracks;
    tracks.reserve(result.track_ids.size());
    for (int id : result.track_ids) tracks.push_back((*candidates)[id]);
    return tracks;
  }
};

}  // namespace

py::dict Stats(const AssignmentResult& result, int num_candidates) {
  const AssignerStats& stats = result.stats;
  py::dict dict;
  dict["status"] = SolveStatusName(result.status);
  if (!result.message.empty()) dict["message"] = result.message;
  dict["num_candidates"] = num_candidates;
  auto put = [&dict](const char* name, const auto& value) {
    if (value) dict[name] = *value;
  };
  put("proven_optimal", stats.proven_optimal);
  put("upper_bound", stats.upper_bound);
  put("lower_bound", stats.lower_bound);
  put("gap", stats.gap);
  put("components", stats.components);
  put("largest_component", stats.largest_component);
  put("reassignments", stats.reassignments);
  put("penalized_error", stats.penalized_error);
  for (const AssignerFigures::Figure& figure : stats.figures.figures()) {
    std::visit([&](auto value) { dict[py::str(figure.name)] = value; }, figure.value);
  }
  return dict;
}

namespace {

// The warm start: the candidate ids of `initial`'s tracks (an Assignment,
// or rows (sensor_a, sensor_b, target)), checked by the assignment reader.
std::vector<int> InitialIds(const py::object& initial, const CandidateSet& candidates) {
  std::vector<CandidateTrack> tracks;
  if (py::isinstance<Assignment>(initial)) {
    tracks = initial.cast<const Assignment&>().Tracks();
  } else {
    py::array rows = py::array::ensure(initial);
    if (rows && rows.dtype().attr("names").is_none()) {
      rows = py::array_t<long long, py::array::forcecast>::ensure(initial);
      if (!rows || rows.ndim() != 2 || (rows.shape(1) != 3 && rows.size() != 0)) {
        Fail("initial", "must be an Assignment or rows (sensor_a, sensor_b, target)");
      }
      const auto view = py::array_t<long long>(rows).unchecked<2>();
      for (py::ssize_t i = 0; i < view.shape(0); ++i) {
        tracks.push_back({static_cast<std::int32_t>(view(i, 0)),
                          static_cast<std::int32_t>(view(i, 1)),
                          static_cast<std::int32_t>(view(i, 2)), 0.0});
      }
    } else {
      for (py::handle row : initial) {  // a structured array of tracks
        tracks.push_back({row["sensor_a"].cast<std::int32_t>(),
                          row["sensor_b"].cast<std::int32_t>(), row["target"].cast<std::int32_t>(),
                          0.0});
      }
    }
  }
  std::string text = "{\"tracks\": [";
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    text += (i > 0 ? ", " : "") + std::string("{\"sensors\": [") +
            std::to_string(tracks[i].sensor_a) + ", " + std::to_string(tracks[i].sensor_b) +
            "], \"target\": " + std::to_string(tracks[i].target) + "}";
  }
  text += "]}";
  return io::ParseAssignment(text, "initial", candidates);
}

Assignment Solve(const py::object& instance, const std::string& assigner_name,
                 const std::string& objective_name, const py::object& initial, double threshold,
                 double time_limit, bool bound, int num_threads, double switch_cost,
                 const std::optional<std::string>& metric_name, const py::kwargs& params) {
  if (!(threshold >= 0)) Fail("threshold", "must be a number >= 0, got " + Format(threshold));
  if (!(time_limit > 0)) {
    Fail("time_limit", "must be a number of seconds > 0, got " + Format(time_limit));
  }
  if (num_threads < 1 || num_threads > kMaxThreads) {
    Fail("num_threads", "must be an integer in [1, " + std::to_string(kMaxThreads) + "], got " +
                            std::to_string(num_threads));
  }
  if (!(switch_cost >= 0 && switch_cost <= kMaxTrackError)) {
    Fail("switch_cost", "must be a number in [0, 1e300], got " + Format(switch_cost));
  }
  if (switch_cost > 0 && initial.is_none()) {
    Fail("switch_cost", "needs initial, the assignment whose tracks it keeps");
  }
  const ModuleRegistries& registries = Registries();
  const std::unique_ptr<Assigner> assigner = registries.assigners.Create(
      assigner_name, ToParameters(params, kSource), kSource, "assigner", "params");
  const std::optional<Objective> objective = ParseObjective(objective_name);
  if (!objective) {
    Fail("objective", "unknown objective '" + objective_name + "' (known: max-tracks, min-error)");
  }
  const AssignerTraits traits = assigner->traits();
  if (!traits.Supports(*objective)) {
    Fail("objective",
         "assigner '" + assigner_name + "' does not support objective " + objective_name);
  }
  if (switch_cost > 0 && traits.needs_scene) {
    Fail("switch_cost", "assigner '" + assigner_name +
                            "' reads the scene, not the candidates' errors, so it cannot weigh a "
                            "switch cost");
  }

  Assignment answer;
  answer.assigner = assigner_name;
  answer.objective = *objective;
  const SceneInstance* scene_instance = nullptr;
  if (py::isinstance<Candidates>(instance)) {
    if (metric_name) Fail("metric", "applies to scene instances only");
    if (traits.needs_scene) {
      Fail("assigner", "assigner '" + assigner_name + "' needs a scene instance");
    }
    answer.candidates = instance.cast<const Candidates&>().set;
    if (std::isfinite(threshold)) {
      answer.threshold = threshold;
      const std::span<const CandidateTrack> all = answer.candidates->tracks();
      if (std::any_of(all.begin(), all.end(), [threshold](const CandidateTrack& track) {
            return track.error > threshold;
          })) {
        std::vector<CandidateTrack> kept;
        std::copy_if(all.begin(), all.end(), std::back_inserter(kept),
                     [threshold](const CandidateTrack& track) { return track.error <= threshold; });
        answer.candidates = std::make_shared<const CandidateSet>(
            answer.candidates->num_sensors(), answer.candidates->num_targets(), std::move(kept));
      }
    }
  } else if (py::isinstance<SceneInstance>(instance)) {
    scene_instance = &instance.cast<const SceneInstance&>();
    answer.metric = metric_name.value_or(scene_instance->metric);
    answer.threshold = std::min(scene_instance->threshold, threshold);
  } else {
    Fail("instance", "must be a foa.Candidates or a foa.SceneInstance");
  }
  const std::unique_ptr<ErrorMetric> metric =
      answer.metric ? registries.metrics.Create(*answer.metric, kSource, "metric") : nullptr;

  {
    py::gil_scoped_release release;
    if (scene_instance != nullptr) {
      ValidTrackBuilder::Options options;
      options.threshold = *answer.threshold;
      options.num_threads = num_threads;
      answer.candidates = std::make_shared<const CandidateSet>(ValidTrackBuilder(options).Build(
          *scene_instance->scene, scene_instance->beliefs, *metric));
    }
  }
  AssignmentProblem problem{
      .candidates = *answer.candidates,
      .objective = *objective,
      .scene = scene_instance ? scene_instance->scene.get() : nullptr,
      .beliefs = scene_instance ? std::span<const TargetBelief>(scene_instance->beliefs)
                                : std::span<const TargetBelief>(),
      .initial = initial.is_none() ? std::vector<int>() : InitialIds(initial, *answer.candidates),
      .time_limit_seconds = time_limit,
      .bound = bound,
      .num_threads = num_threads,
      .switch_cost = switch_cost};
  py::gil_scoped_release release;
  answer.result = assigner->Solve(problem);
  return answer;
}

}  // namespace

Parameters ToParameters(const py::kwargs& params, const std::string& source) {
  Parameters parameters;
  for (const auto& [key, value] : params) {
    const std::string keyword = key.cast<std::string>();
    std::string name = keyword;
    std::replace(name.begin(), name.end(), '_', '-');
    // A parameter is a number: an int or a float, not a bool or a string.
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))) {
      throw InputError(source, keyword,
                       "must be a number, got " + py::repr(value).cast<std::string>());
    }
    parameters.emplace(std::move(name), value.cast<double>());
  }
  return parameters;
}

void BindSolve(py::module_& module) {
  py::class_<Assignment>(module, "Assignment", "The answer of foa.solve().")
      .def_property_readonly(
          "tracks", [](const Assignment& self) { return TrackArray(self.Tracks()); },
          "The chosen tracks, ordered by target: a structured array (sensor_a, sensor_b, "
          "target, error).")
      .def_property_readonly("track_ids",
                             [](const Assignment& self) { return self.result.track_ids; })
      .def_property_readonly("num_tracks",
                             [](const Assignment& self) { return self.result.num_tracks; })
      .def_property_readonly("total_error",
                             [](const Assignment& self) { return self.result.total_error; })
      .def_property_readonly("max_error",
                             [](const Assignment& self) { return self.result.max_error; })
      .def_property_readonly("untracked_targets",
                             [](const Assignment& self) {
                               return py::array_t<int>(
                                   static_cast<py::ssize_t>(self.result.untracked_targets.size()),
                                   self.result.untracked_targets.data());
                             })
      .def_property_readonly("seconds", [](const Assignment& self) { return self.result.seconds; })
      .def_property_readonly(
          "status", [](const Assignment& self) { return SolveStatusName(self.result.status); },
          "solved, time-limit-reached, precondition-failed or unsupported-objective.")
      .def_property_readonly("message", [](const Assignment& self) { return self.result.message; })
      .def_property_readonly("num_candidates",
                             [](const Assignment& self) { return self.candidates->size(); })
      .def_property_readonly(
          "stats",
          [](const Assignment& self) { return Stats(self.result, self.candidates->size()); },
          "The JSON's stats: status, message, num_candidates, the bounds, "
          "components and every figure the assigner set.")
      .def(
          "to_json",
          [](const Assignment& self) {
            return io::FormatAssignment(self.result, *self.candidates, self.assigner,
                                        self.objective, self.metric, self.threshold);
          },
          "The assignment JSON of `foa solve` for this answer, byte for byte.")
      .def("brief_report", [](const Assignment& self) { return self.result.BriefReport(); })
      .def("__repr__", [](const Assignment& self) {
        return "<foa.Assignment: " + self.result.BriefReport() + ">";
      });

  module.def("solve", &Solve, py::arg("instance"), py::arg("assigner") = "2-local",
             py::arg("objective") = "max-tracks", py::arg("initial") = py::none(),
             py::arg("threshold") = std::numeric_limits<double>::infinity(),
             py::arg("time_limit") = std::numeric_limits<double>::infinity(),
             py::arg("bound") = false, py::arg("num_threads") = 1, py::arg("switch_cost") = 0.0,
             py::arg("metric") = py::none(),
             "Solves a foa.Candidates or foa.SceneInstance with a registered assigner, its "
             "parameters as keyword arguments (epsilon=0.25); the options are those of `foa "
             "solve`. The GIL is released while the candidates are built and the assigner runs.");
}

}  // namespace foa::python
