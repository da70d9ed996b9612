// foa.register_metric(): an error metric written in Python, called once per
// chunk of targets with all their pairs as numpy arrays (no Python call per
// target or per pair), then used by name like a built-in.
#include <pybind11/eigen.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "bindings.h"
#include "foa/error_metric.h"
#include "foa/input_error.h"

namespace foa::python {
namespace {

// Calls fn(positions, kinds, sigmas, target, means, covariances, a, b) for
// a batch of n targets (ErrorMetric::EvaluateBatch): one row per (target,
// sensor that sees it), the targets in turn, each one's sensors ascending —
// positions (R, 2), kinds (R,) int8 (foa.BEARING, foa.RANGE), sigmas (R,),
// and target (R,) int32, the row of means and covariances the sensor row
// belongs to; means (n, 2), covariances (n, 2, 2) (NaN for a target without
// one); a and b (P,) int32, the sensor rows of each pair, each target's
// pairs in EvaluatePairs' order, the targets in turn. fn returns an error
// per pair. With `vectorized` false, fn gets one pair at a time (a and b of
// length 1, the same other arrays).
class PythonMetric final : public ErrorMetric {
 public:
  PythonMetric(std::string name, py::object function, bool vectorized)
      : name_(std::move(name)), function_(std::move(function)), vectorized_(vectorized) {}

  ~PythonMetric() override {
    py::gil_scoped_acquire gil;
    function_ = py::object();
  }

  // One target is a batch of one.
  void EvaluatePairs(const Scene& scene, const TargetBelief& belief, std::span<const int> sensors,
                     std::span<double> errors) const override {
    const int targets[] = {0};
    const std::int64_t sensor_begin[] = {0, static_cast<std::int64_t>(sensors.size())};
    const std::int64_t pair_begin[] = {0, static_cast<std::int64_t>(errors.size())};
    EvaluateBatch(scene, {.beliefs = std::span<const TargetBelief>(&belief, 1),
                          .targets = targets,
                          .sensors = sensors,
                          .sensor_begin = sensor_begin,
                          .pair_begin = pair_begin,
                          .errors = errors});
  }

  void EvaluateBatch(const Scene& scene, const PairBatch& batch) const override {
    if (batch.errors.empty()) return;
    py::gil_scoped_acquire gil;
    const int n = batch.size();
    const auto rows = static_cast<py::ssize_t>(batch.sensors.size());
    py::array_t<double> positions({rows, py::ssize_t{2}});
    py::array_t<std::int8_t> kinds(rows);
    py::array_t<double> sigmas(rows);
    py::array_t<std::int32_t> row_target(rows);
    py::array_t<double> means({py::ssize_t{n}, py::ssize_t{2}});
    py::array_t<double> covariances({py::ssize_t{n}, py::ssize_t{2}, py::ssize_t{2}});
    const auto pairs = static_cast<py::ssize_t>(batch.errors.size());
    py::array_t<std::int32_t> a(pairs);
    py::array_t<std::int32_t> b(pairs);
    auto position = positions.mutable_unchecked<2>();
    auto kind = kinds.mutable_unchecked<1>();
    auto sigma = sigmas.mutable_unchecked<1>();
    auto owner = row_target.mutable_unchecked<1>();
    auto mean = means.mutable_unchecked<2>();
    auto covariance = covariances.mutable_unchecked<3>();
    auto first = a.mutable_unchecked<1>();
    auto second = b.mutable_unchecked<1>();
    py::ssize_t pair = 0;
    for (int t = 0; t < n; ++t) {
      const TargetBelief& belief = batch.belief(t);
      const Mat2 p =
          belief.covariance.value_or(Mat2::Constant(std::numeric_limits<double>::quiet_NaN()));
      for (int i = 0; i < 2; ++i) {
        mean(t, i) = belief.mean[i];
        for (int j = 0; j < 2; ++j) covariance(t, i, j) = p(i, j);
      }
      const auto begin = static_cast<py::ssize_t>(batch.sensor_begin[t]);
      const auto end = static_cast<py::ssize_t>(batch.sensor_begin[t + 1]);
      for (py::ssize_t row = begin; row < end; ++row) {
        const Sensor& sensor = scene.sensors[batch.sensors[row]];
        position(row, 0) = sensor.position.x();
        position(row, 1) = sensor.position.y();
        kind(row) = sensor.kind == SensorKind::kBearing ? 0 : 1;
        sigma(row) = sensor.sigma;
        owner(row) = t;
        for (py::ssize_t j = row + 1; j < end; ++j, ++pair) {
          first(pair) = static_cast<std::int32_t>(row);
          second(pair) = static_cast<std::int32_t>(j);
        }
      }
    }
    if (vectorized_) {
      Store(function_(positions, kinds, sigmas, row_target, means, covariances, a, b), 0, batch);
      return;
    }
    for (py::ssize_t k = 0; k < pairs; ++k) {
      const py::slice one(k, k + 1, 1);
      Store(function_(positions, kinds, sigmas, row_target, means, covariances, a[one], b[one]), k,
            batch);
    }
  }

 private:
  // The errors fn returned for the batch's pairs from `first_pair` on (all
  // of them, or the one), checked.
  void Store(const py::object& returned, py::ssize_t first_pair, const PairBatch& batch) const {
    const std::span<double> errors =
        vectorized_ ? batch.errors : batch.errors.subspan(static_cast<std::size_t>(first_pair), 1);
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
        const auto [i, j] = PairSensors(batch, first_pair + static_cast<py::ssize_t>(k));
        Fail("returned " + py::repr(py::float_(error)).cast<std::string>() + " for sensors " +
             std::to_string(i) + " and " + std::to_string(j) +
             "; an error is >= 0 or +inf, never NaN");
      }
      errors[k] = error;
    }
  }

  // The scene's sensors of the batch's pair `pair`: its target's entry t,
  // then the rows (i, j) of its place among the entry's m sensors, in
  // EvaluatePairs' order.
  static std::pair<int, int> PairSensors(const PairBatch& batch, py::ssize_t pair) {
    const auto t =
        static_cast<int>(std::upper_bound(batch.pair_begin.begin(), batch.pair_begin.end(), pair) -
                         batch.pair_begin.begin() - 1);
    const std::span<const int> sensors = batch.sensors_of(t);
    const std::size_t m = sensors.size();
    std::size_t i = 0;
    auto left = static_cast<std::size_t>(pair - batch.pair_begin[t]);
    while (left >= m - 1 - i) left -= m - 1 - i++;
    return {sensors[i], sensors[i + 1 + left]};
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
             "Registers fn(positions, kinds, sigmas, target, means, covariances, a, b) -> "
             "errors as the metric `name`: once per chunk of targets, all the pairs of the "
             "sensors that see each at once (docs/python.md). The builder and every assigner "
             "then use it by name.");
}

}  // namespace foa::python
