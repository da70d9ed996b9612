// foa.filters: the four per-target filters (through MakeFilter, so any
// motion model), their measurements, and the FilterBank that steps one
// filter per target — the tracker's half of the planner loop.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "foa/filters/filter_bank.h"
#include "foa/filters/filter_factory.h"
#include "foa/filters/measurement.h"
#include "foa/input_error.h"

namespace foa::python {
namespace {

using filters::ControlInput;
using filters::Filter;
using filters::FilterBank;
using filters::FilterOptions;
using filters::FilterType;
using filters::Measurement;
using filters::MotionType;
using filters::UpdateReport;

[[noreturn]] void Fail(const std::string& location, const std::string& message) {
  throw InputError("foa.filters", location, message);
}

MotionType ParseMotion(const std::string& name) {
  for (MotionType motion : {MotionType::kRandomWalk, MotionType::kConstantVelocity}) {
    if (name == filters::MotionTypeName(motion)) return motion;
  }
  Fail("motion", "unknown motion '" + name + "' (known: random-walk, constant-velocity)");
}

FilterType ParseType(const std::string& name) {
  for (FilterType type : {FilterType::kKalman, FilterType::kExtendedKalman,
                          FilterType::kUnscentedKalman, FilterType::kParticle}) {
    if (name == filters::FilterTypeName(type)) return type;
  }
  Fail("type", "unknown filter type '" + name + "' (known: kalman, ekf, ukf, particle)");
}

FilterOptions MakeOptions(FilterType type, const std::string& motion, double process_noise,
                          double initial_speed_sigma, int num_particles, std::uint64_t seed) {
  FilterOptions options;
  options.type = type;
  options.motion = ParseMotion(motion);
  options.process_noise = process_noise;
  options.initial_speed_sigma = initial_speed_sigma;
  options.particle.num_particles = num_particles;
  options.particle.seed = seed;
  std::string why;
  if (!options.IsValid(&why)) Fail("", why);
  return options;
}

// A prior: a foa.TargetBelief with a covariance, which MakeFilter needs.
TargetBelief Prior(py::handle prior) {
  TargetBelief belief = ToBelief(prior);
  if (!belief.covariance) Fail("prior", "needs a covariance");
  return belief;
}

ControlInput Control(const Vec2& value, const std::optional<Mat2>& covariance) {
  ControlInput control{value, covariance.value_or(Mat2::Zero())};
  std::string why;
  if (!control.IsValid(&why)) Fail("control", why);
  return control;
}

py::dict Report(const UpdateReport& report) {
  py::dict dict;
  dict["num_fused"] = report.num_fused;
  dict["num_rejected"] = report.num_rejected;
  dict["effective_sample_size"] = report.effective_sample_size;
  dict["resampled"] = report.resampled;
  dict["weight_collapse"] = report.weight_collapse;
  return dict;
}

// One filter; the four Python classes differ in the type they make.
struct PyFilter {
  std::unique_ptr<Filter> filter;
};
template <FilterType kType>
struct TypedFilter : PyFilter {};

template <FilterType kType>
void BindFilter(py::module_& module, const char* name, const char* doc) {
  py::class_<TypedFilter<kType>, PyFilter>(module, name, doc)
      .def(
          py::init([](py::handle prior, const std::string& motion, double process_noise,
                      double initial_speed_sigma, int num_particles, std::uint64_t seed) {
            TypedFilter<kType> made;
            made.filter = filters::MakeFilter(
                MakeOptions(kType, motion, process_noise, initial_speed_sigma, num_particles, seed),
                Prior(prior));
            return made;
          }),
          py::arg("prior"), py::arg("motion") = "random-walk", py::arg("process_noise") = 1.0,
          py::arg("initial_speed_sigma") = 1.0, py::arg("num_particles") = 1000,
          py::arg("seed") = 0);
}

}  // namespace

void BindFilters(py::module_& module) {
  py::module_ sub = module.def_submodule("filters", "The per-target filters and the FilterBank.");

  py::class_<Measurement>(sub, "Measurement", "A bearing, a range or a position fix.")
      .def_static(
          "from_sensor",
          [](const Scene& scene, int sensor, double value) {
            if (sensor < 0 || sensor >= scene.num_sensors()) {
              Fail("sensor", "index " + std::to_string(sensor) + " out of range [0, " +
                                 std::to_string(scene.num_sensors()) + ")");
            }
            return Measurement::FromSensor(scene.sensors[sensor], value);
          },
          py::arg("scene"), py::arg("sensor"), py::arg("value"),
          "What sensor `sensor` of the scene measured: a bearing (rad) or a range (m), with "
          "its position and sigma.")
      .def_static("position_fix", &Measurement::PositionFix, py::arg("position"),
                  py::arg("covariance"))
      .def_property_readonly(
          "kind", [](const Measurement& self) { return filters::MeasurementKindName(self.kind); });

  py::class_<PyFilter>(sub, "Filter", "One target's filter.")
      .def(
          "predict",
          [](PyFilter& self, double dt, std::optional<Vec2> control,
             std::optional<Mat2> control_covariance) {
            if (!(dt >= 0)) Fail("dt", "must be >= 0");
            self.filter->Predict(dt, Control(control.value_or(Vec2::Zero()), control_covariance));
          },
          py::arg("dt"), py::arg("control") = py::none(),
          py::arg("control_covariance") = py::none(),
          "Moves the belief dt s ahead, with a control input (a displacement for the random "
          "walk, an acceleration for constant velocity) and its covariance.")
      .def(
          "update",
          [](PyFilter& self, const std::vector<Measurement>& measurements) {
            return Report(self.filter->Update(measurements));
          },
          py::arg("measurements"))
      .def_property_readonly("belief", [](const PyFilter& self) { return self.filter->belief(); })
      .def_property_readonly("position_mean",
                             [](const PyFilter& self) { return self.filter->PositionMean(); });
  BindFilter<FilterType::kKalman>(sub, "KalmanFilter", "A Kalman filter (position fixes).");
  BindFilter<FilterType::kExtendedKalman>(sub, "ExtendedKalmanFilter", "An EKF.");
  BindFilter<FilterType::kUnscentedKalman>(sub, "UnscentedKalmanFilter", "A UKF.");
  BindFilter<FilterType::kParticle>(sub, "ParticleFilter", "A particle filter.");

  py::class_<FilterBank>(sub, "FilterBank",
                         "One filter per target, stepped together; targets added and removed "
                         "between steps, each with an id never reused.")
      .def(py::init([](const std::string& type, const std::string& motion, double process_noise,
                       double initial_speed_sigma, int num_particles, std::uint64_t seed,
                       int num_threads) {
             if (num_threads < 1) Fail("num_threads", "must be >= 1");
             return std::make_unique<FilterBank>(
                 MakeOptions(ParseType(type), motion, process_noise, initial_speed_sigma,
                             num_particles, seed),
                 num_threads);
           }),
           py::arg("type") = "ekf", py::arg("motion") = "random-walk",
           py::arg("process_noise") = 1.0, py::arg("initial_speed_sigma") = 1.0,
           py::arg("num_particles") = 1000, py::arg("seed") = 0, py::arg("num_threads") = 1)
      .def(
          "add", [](FilterBank& self, py::handle prior) { return self.Add(Prior(prior)); },
          py::arg("prior"), "Appends a target with its prior (a TargetBelief); returns its id.")
      .def(
          "remove",
          [](FilterBank& self, FilterBank::TargetId id) {
            if (self.PositionOf(id) < 0) Fail("id", "no target " + std::to_string(id));
            self.Remove(id);
          },
          py::arg("id"))
      .def("__len__", &FilterBank::size)
      .def_property_readonly("ids",
                             [](const FilterBank& self) {
                               return std::vector<FilterBank::TargetId>(self.ids().begin(),
                                                                        self.ids().end());
                             })
      .def("position_of", &FilterBank::PositionOf, py::arg("id"))
      .def(
          "predict",
          [](FilterBank& self, double dt, std::optional<Eigen::MatrixX2d> controls) {
            if (!(dt >= 0)) Fail("dt", "must be >= 0");
            if (!controls) {
              py::gil_scoped_release release;
              self.Predict(dt);
              return;
            }
            if (controls->rows() != self.size()) {
              Fail("controls", "needs one row per target, " + std::to_string(self.size()));
            }
            std::vector<ControlInput> inputs;
            for (Eigen::Index k = 0; k < controls->rows(); ++k) {
              inputs.push_back(Control(controls->row(k).transpose(), std::nullopt));
            }
            py::gil_scoped_release release;
            self.Predict(dt, inputs);
          },
          py::arg("dt"), py::arg("controls") = py::none(),
          "Every filter predicts dt s ahead; controls: one row (x, y) per target.")
      .def(
          "update",
          [](FilterBank& self, const std::vector<std::vector<Measurement>>& measurements) {
            if (static_cast<int>(measurements.size()) != self.size()) {
              Fail("measurements", "needs one list per target, " + std::to_string(self.size()));
            }
            std::vector<UpdateReport> reports;
            {
              py::gil_scoped_release release;
              reports = self.Update(measurements);
            }
            py::list list;
            for (const UpdateReport& report : reports) list.append(Report(report));
            return list;
          },
          py::arg("measurements"), "measurements[k]: the list of target k's measurements.")
      .def("beliefs", &FilterBank::Beliefs, "Every filter's belief, by position.");
}

}  // namespace foa::python
