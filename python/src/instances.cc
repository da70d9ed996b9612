// foa.TargetBelief, foa.Scene, foa.SceneInstance and foa.load_instance: the
// scene form of an instance. Sensors and occluders are given as in the JSON
// scene form (docs/formats.md) and read by the library's own reader, so
// their checks and messages are those of `foa solve`.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>
#include <utility>
#include <variant>

#include "bindings.h"
#include "foa/input_error.h"
#include "foa/io/instance_json.h"

namespace foa::python {
namespace {

// `value` as JSON text, numpy arrays and scalars as lists and numbers.
std::string ToJson(const py::object& value) {
  const py::cpp_function to_list([](py::object other) { return other.attr("tolist")(); });
  return py::module_::import("json")
      .attr("dumps")(value, py::arg("default") = to_list)
      .cast<std::string>();
}

std::shared_ptr<const Scene> MakeScene(const py::object& sensors, const py::object& occluders) {
  py::dict document;
  document["sensors"] = sensors;
  document["targets"] = py::list();
  document["occluders"] = occluders;
  io::Instance instance = io::ParseInstance(ToJson(document), "foa.Scene");
  return std::make_shared<const Scene>(std::move(std::get<io::SceneInstance>(instance.form).scene));
}

py::dict SensorDict(const Sensor& sensor) {
  py::dict entry;
  entry["kind"] = SensorKindName(sensor.kind);
  entry["position"] = py::make_tuple(sensor.position.x(), sensor.position.y());
  if (sensor.kind == SensorKind::kBearing) {
    entry["heading"] = sensor.heading;
    entry["fov"] = sensor.field_of_view;
  }
  entry["max_range"] = sensor.max_range;
  entry["sigma"] = sensor.sigma;
  return entry;
}

py::dict OccluderDict(const Occluder& occluder) {
  py::dict entry;
  auto point = [](const Vec2& p) { return py::make_tuple(p.x(), p.y()); };
  if (const auto* segment = std::get_if<Segment>(&occluder)) {
    entry["segment"] = py::make_tuple(point(segment->from), point(segment->to));
  } else if (const auto* polygon = std::get_if<Polygon>(&occluder)) {
    py::list vertices;
    for (const Vec2& vertex : polygon->vertices) vertices.append(point(vertex));
    entry["polygon"] = vertices;
  } else {
    const Disc& disc = std::get<Disc>(occluder);
    py::dict shape;
    shape["center"] = point(disc.center);
    shape["radius"] = disc.radius;
    entry["disc"] = shape;
  }
  return entry;
}

TargetBelief MakeBelief(const Vec2& mean, const std::optional<Mat2>& covariance) {
  TargetBelief belief;
  belief.mean = mean;
  belief.covariance = covariance;
  std::string why;
  if (!belief.IsValid(&why)) throw InputError("foa.TargetBelief", "", why);
  return belief;
}

py::object LoadInstance(const std::string& path, std::int64_t max_input_bytes) {
  io::Instance instance = io::ReadInstance(path, max_input_bytes);
  if (auto* explicit_form = std::get_if<io::ExplicitInstance>(&instance.form)) {
    return py::cast(Candidates{std::make_shared<const CandidateSet>(
        explicit_form->num_sensors, explicit_form->num_targets, std::move(explicit_form->tracks))});
  }
  io::SceneInstance& scene_form = std::get<io::SceneInstance>(instance.form);
  return py::cast(SceneInstance{
      std::make_shared<const Scene>(std::move(scene_form.scene)), std::move(scene_form.beliefs),
      scene_form.metric.value_or(io::kDefaultMetric), scene_form.threshold});
}

}  // namespace

TargetBelief ToBelief(py::handle belief) {
  if (py::isinstance<TargetBelief>(belief)) return belief.cast<TargetBelief>();
  return MakeBelief(belief.cast<Vec2>(), std::nullopt);
}

void BindInstances(py::module_& module) {
  py::class_<TargetBelief>(module, "TargetBelief",
                           "What a tracker believes about one target: the position mean (m), "
                           "an optional 2 x 2 covariance (m^2), and a particle filter's "
                           "weighted particles.")
      .def(py::init(&MakeBelief), py::arg("mean"), py::arg("covariance") = py::none())
      .def_property_readonly("mean", [](const TargetBelief& self) { return self.mean; })
      .def_property_readonly("covariance", [](const TargetBelief& self) { return self.covariance; })
      .def_property_readonly(
          "particles",
          [](const TargetBelief& self) -> Eigen::MatrixX2d { return self.particles.transpose(); },
          "The particles, one row (x, y) each; empty without.")
      .def_property_readonly(
          "weights", [](const TargetBelief& self) -> Eigen::VectorXd { return self.weights; })
      .def("__repr__", [](const TargetBelief& self) {
        return "<foa.TargetBelief at (" + std::to_string(self.mean.x()) + ", " +
               std::to_string(self.mean.y()) + ")>";
      });

  py::class_<Scene, std::shared_ptr<Scene>>(module, "Scene",
                                            "The sensors and occluders of a network.")
      .def(py::init([](const py::object& sensors, const py::object& occluders) {
             return std::const_pointer_cast<Scene>(MakeScene(sensors, occluders));
           }),
           py::arg("sensors"), py::arg("occluders") = py::list(),
           "sensors: dicts as the JSON scene form's (kind 'bearing' or 'range', position, "
           "heading, fov, max_range, sigma); occluders: dicts with one of segment, polygon, "
           "disc. Checked as `foa solve` checks a scene file.")
      .def_property_readonly("num_sensors", &Scene::num_sensors)
      .def_property_readonly("positions",
                             [](const Scene& self) {
                               Eigen::MatrixX2d positions(self.sensors.size(), 2);
                               for (std::size_t i = 0; i < self.sensors.size(); ++i) {
                                 positions.row(static_cast<Eigen::Index>(i)) =
                                     self.sensors[i].position.transpose();
                               }
                               return positions;
                             })
      .def_property_readonly("sensors",
                             [](const Scene& self) {
                               py::list sensors;
                               for (const Sensor& sensor : self.sensors) {
                                 sensors.append(SensorDict(sensor));
                               }
                               return sensors;
                             })
      .def_property_readonly("occluders",
                             [](const Scene& self) {
                               py::list occluders;
                               for (const Occluder& occluder : self.occluders) {
                                 occluders.append(OccluderDict(occluder));
                               }
                               return occluders;
                             })
      .def("sees", &Scene::Sees, py::arg("sensor"), py::arg("point"),
           "Whether the sensor sees the point: range, field of view, occluders.");

  py::class_<SceneInstance>(module, "SceneInstance",
                            "A scene-form instance: a scene, a belief per target, the metric "
                            "that rates the pairs and delta_0.")
      .def(py::init([](std::shared_ptr<Scene> scene, const py::iterable& targets,
                       std::string metric, double threshold) {
             if (!(threshold >= 0)) {
               throw InputError(
                   "foa.SceneInstance", "threshold",
                   "must be >= 0, got " + py::repr(py::float_(threshold)).cast<std::string>());
             }
             std::vector<TargetBelief> beliefs;
             for (py::handle target : targets) beliefs.push_back(ToBelief(target));
             return SceneInstance{std::move(scene), std::move(beliefs), std::move(metric),
                                  threshold};
           }),
           py::arg("scene"), py::arg("targets"), py::arg("metric") = io::kDefaultMetric,
           py::arg("threshold") = std::numeric_limits<double>::infinity(),
           "targets: foa.TargetBelief objects or means [x, y].")
      .def_property_readonly(
          "scene",
          [](const SceneInstance& self) { return std::const_pointer_cast<Scene>(self.scene); })
      .def_property_readonly("targets", [](const SceneInstance& self) { return self.beliefs; })
      .def_readonly("metric", &SceneInstance::metric)
      .def_readonly("threshold", &SceneInstance::threshold);

  module.def("load_instance", &LoadInstance, py::arg("path"),
             py::arg("max_input_bytes") = io::kDefaultMaxInputBytes,
             "Reads an instance file in either JSON form: a Candidates (explicit form) or a "
             "SceneInstance (scene form); bad input raises ValueError with `foa solve`'s line.");
}

}  // namespace foa::python
