// foa.register_metric(): an error metric written in Python, called once per
// target with all the pairs of the sensors that see it as numpy arrays (no
// Python call per pair), then used by name like a built-in.
#include <pybind11/eigen.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "bindings.h"
#include "foa/error_metric.h"
#include "foa/input_error.h"

namespace foa::python {
namespace {

// Calls fn(positions, kinds, sigmas, mean, covariance, a, b) for one target:
// positions (m, 2), kinds (m,) int8 (foa.BEARING, foa.RANGE) and sigmas (m,)
// of its m visible sensors; its mean (2,) and covariance (2, 2) or None; a
// and b (NumPairs(m),) int32, the rows of each pair, in EvaluatePairs'
// order. fn returns an error per pair. With `vectorized` false, fn gets one
// pair at a time (a and b of length 1).
class PythonMetric final : public ErrorMetric {
 public:
  PythonMetric(std::string name, py::object function, bool vectorized)
      : name_(std::move(name)), function_(std::move(function)), vectorized_(vectorized) {}

  ~PythonMetric() override {
    py::gil_scoped_acquire gil;
    function_ = py::object();
  }

  void EvaluatePairs(const Scene& scene, const TargetBelief& belief, std::span<const int> sensors,
                     std::span<double> errors) const override {
    py::gil_scoped_acquire gil;
    const auto m = static_cast<py::ssize_t>(sensors.size());
    py::array_t<double> positions({m, py::ssize_t{2}});
    py::array_t<std::int8_t> kinds(m);
    py::array_t<double> sigmas(m);
    auto position = positions.mutable_unchecked<2>();
    auto kind = kinds.mutable_unchecked<1>();
    auto sigma = sigmas.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < m; ++i) {
      const Sensor& sensor = scene.sensors[sensors[i]];
      position(i, 0) = sensor.position.x();
      position(i, 1) = sensor.position.y();
      kind(i) = sensor.kind == SensorKind::kBearing ? 0 : 1;
      sigma(i) = sensor.sigma;
    }
    const auto pairs = static_cast<py::ssize_t>(errors.size());
    py::array_t<std::int32_t> a(pairs);
    py::array_t<std::int32_t> b(pairs);
    auto first = a.mutable_unchecked<1>();
    auto second = b.mutable_unchecked<1>();
    py::ssize_t pair = 0;
    for (py::ssize_t i = 0; i < m; ++i) {
      for (py::ssize_t j = i + 1; j < m; ++j, ++pair) {
        first(pair) = static_cast<std::int32_t>(i);
        second(pair) = static_cast<std::int32_t>(j);
      }
    }
    const py::object mean = py::cast(belief.mean);
    const py::object covariance =
        belief.covariance ? py::cast(*belief.covariance) : py::object(py::none());
    if (vectorized_) {
      Store(function_(positions, kinds, sigmas, mean, covariance, a, b), 0, errors, sensors);
      return;
    }
    for (py::ssize_t k = 0; k < pairs; ++k) {
      const py::slice one(k, k + 1, 1);
      Store(function_(positions, kinds, sigmas, mean, covariance, a[one], b[one]), k,
            errors.subspan(k, 1), sensors);
    }
  }

 private:
  // The errors fn returned for the pairs from `first_pair` on, checked.
  void Store(const py::object& returned, py::ssize_t first_pair, std::span<double> errors,
             std::span<const int> sensors) const {
    const auto values = py::array_t<double, py::array::forcecast>::ensure(returned);
    if (!values || values.ndim() != 1 ||
        values.shape(0) != static_cast<py::ssize_t>(errors.size())) {
      Fail("must return one error per pair, " + std::to_string(errors.size()) + " values, got " +
           py::repr(returned).cast<std::string>().substr(0, 80));
    }
    const auto view = values.unchecked<1>();
    for (std::size_t k = 0; k < errors.size(); ++k) {
      const double error = view(static_cast<py::ssize_t>(k));
      if (!(error >= 0)) {
        const auto [i, j] = Pair(first_pair + static_cast<py::ssize_t>(k), sensors.size());
        Fail("returned " + py::repr(py::float_(error)).cast<std::string>() + " for sensors " +
             std::to_string(sensors[i]) + " and " + std::to_string(sensors[j]) +
             "; an error is >= 0 or +inf, never NaN");
      }
      errors[k] = error;
    }
  }

  // The rows (i, j) of pair `pair` of m sensors, in EvaluatePairs' order.
  static std::pair<std::size_t, std::size_t> Pair(py::ssize_t pair, std::size_t m) {
    std::size_t i = 0;
    auto left = static_cast<std::size_t>(pair);
    while (left >= m - 1 - i) left -= m - 1 - i++;
    return {i, i + 1 + left};
  }

  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError("foa.register_metric", name_, message);
  }

  std::string name_;
  py::object function_;
  bool vectorized_;
};

void RegisterMetric(const std::string& name, py::object function, bool vectorized,
                    const std::string& description) {
  if (!PyCallable_Check(function.ptr())) {
    throw InputError("foa.register_metric", name, "fn must be callable");
  }
  // The registry keeps the factory for the life of the process, and with it
  // one reference to fn.
  auto shared =
      std::shared_ptr<py::object>(new py::object(std::move(function)), [](py::object* object) {
        py::gil_scoped_acquire gil;
        delete object;
      });
  Registries().metrics.Register(name,
                                description.empty() ? "a metric written in Python" : description,
                                [name, shared, vectorized]() -> std::unique_ptr<ErrorMetric> {
                                  py::gil_scoped_acquire gil;
                                  return std::make_unique<PythonMetric>(name, *shared, vectorized);
                                });
}

}  // namespace

void BindPythonMetric(py::module_& module) {
  module.attr("BEARING") = 0;
  module.attr("RANGE") = 1;
  module.def("register_metric", &RegisterMetric, py::arg("name"), py::arg("fn"),
             py::arg("vectorized") = true, py::arg("description") = "",
             "Registers fn(positions, kinds, sigmas, mean, covariance, a, b) -> errors as the "
             "metric `name`: once per target, all pairs of the sensors that see it at once "
             "(docs/python.md). The builder and every assigner then use it by name.");
}

}  // namespace foa::python
