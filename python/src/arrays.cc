// foa.Candidates: an explicit instance from numpy arrays, checked by the
// library's own explicit-instance checks (foa/io/instance_json.h), and the
// structured track arrays the module hands back.
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "foa/input_error.h"
#include "foa/io/instance_json.h"

namespace foa::python {
namespace {

const char* const kSource = "foa.Candidates";
constexpr const char* kColumns[] = {"sensor_a", "sensor_b", "target", "error"};

// (sensor_a, sensor_b, target, error) over CandidateTrack's own layout, so a
// vector of tracks is an array of this dtype without a copy.
const py::dtype& TrackDtype() {
  static const py::dtype* const dtype = [] {
    py::dict fields;
    fields["names"] = py::make_tuple("sensor_a", "sensor_b", "target", "error");
    fields["formats"] = py::make_tuple("<i4", "<i4", "<i4", "<f8");
    fields["offsets"] =
        py::make_tuple(offsetof(CandidateTrack, sensor_a), offsetof(CandidateTrack, sensor_b),
                       offsetof(CandidateTrack, target), offsetof(CandidateTrack, error));
    fields["itemsize"] = sizeof(CandidateTrack);
    return new py::dtype(py::dtype::from_args(fields));
  }();
  return *dtype;
}

[[noreturn]] void Fail(const std::string& location, const std::string& message) {
  throw InputError(kSource, location, message);
}

// `column` as a 1-D numpy array of int32 or int64 (indices) or float64
// (errors): the caller's array itself when its dtype is one of these, else
// numpy's conversion of it.
py::array Column(py::handle column, int field) {
  const char* name = kColumns[field];
  py::array array = py::array::ensure(column);
  if (!array) Fail(name, "must be an array");
  if (array.ndim() != 1) {
    Fail(name, "must be one-dimensional, got " + std::to_string(array.ndim()) + " dimensions");
  }
  const char kind = array.dtype().kind();
  if (field < 3) {
    if (kind != 'i' && kind != 'u') {
      Fail(name,
           "must be an integer array, got dtype " + py::str(array.dtype()).cast<std::string>());
    }
    if (array.dtype().is(py::dtype::of<std::int32_t>()) ||
        array.dtype().is(py::dtype::of<std::int64_t>()) ||
        array.dtype().equal(py::dtype::of<std::int32_t>()) ||
        array.dtype().equal(py::dtype::of<std::int64_t>())) {
      return array;
    }
    return py::array_t<std::int64_t, py::array::forcecast>::ensure(array);
  }
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    Fail(name, "must be a number array, got dtype " + py::str(array.dtype()).cast<std::string>());
  }
  if (array.dtype().equal(py::dtype::of<double>())) return array;
  return py::array_t<double, py::array::forcecast>::ensure(array);
}

// One column read in place (any strides) as doubles: int32, int64 or
// float64, as Column() leaves it.
class ColumnReader {
 public:
  explicit ColumnReader(const py::array& array)
      : data_(static_cast<const char*>(array.data())),
        stride_(array.strides(0)),
        type_(array.dtype().equal(py::dtype::of<std::int32_t>())   ? Type::kInt32
              : array.dtype().equal(py::dtype::of<std::int64_t>()) ? Type::kInt64
                                                                   : Type::kDouble) {}

  double operator[](std::size_t i) const {
    const char* element = data_ + static_cast<py::ssize_t>(i) * stride_;
    switch (type_) {
      case Type::kInt32:
        return Load<std::int32_t>(element);
      case Type::kInt64:
        return static_cast<double>(Load<std::int64_t>(element));
      case Type::kDouble:
        break;
    }
    return Load<double>(element);
  }

  // Elements first, first + 1, ... into `field` of each of `out`: one loop
  // per dtype, no branch per element.
  void Read(std::size_t first, std::span<io::RawTrack> out, double io::RawTrack::*field) const {
    switch (type_) {
      case Type::kInt32:
        return ReadAs<std::int32_t>(first, out, field);
      case Type::kInt64:
        return ReadAs<std::int64_t>(first, out, field);
      case Type::kDouble:
        return ReadAs<double>(first, out, field);
    }
  }

 private:
  enum class Type { kInt32, kInt64, kDouble };
  template <typename T>
  static T Load(const char* element) {
    T value;
    std::memcpy(&value, element, sizeof(T));
    return value;
  }

  template <typename T>
  void ReadAs(std::size_t first, std::span<io::RawTrack> out, double io::RawTrack::*field) const {
    const char* element = data_ + static_cast<py::ssize_t>(first) * stride_;
    for (io::RawTrack& track : out) {
      track.*field = static_cast<double>(Load<T>(element));
      element += stride_;
    }
  }

  const char* data_;
  py::ssize_t stride_;
  Type type_;
};

int Count(const std::optional<long long>& given, const char* name, std::size_t size,
          const ColumnReader& a, const ColumnReader& b) {
  if (given) {
    if (*given < 0 || *given > io::kMaxCount) {
      Fail(name, "must be an integer in [0, " + std::to_string(io::kMaxCount) + "], got " +
                     std::to_string(*given));
    }
    return static_cast<int>(*given);
  }
  // Not given: one more than the largest index (the checks then catch the
  // negative ones).
  double largest = -1;
  for (std::size_t i = 0; i < size; ++i) largest = std::max({largest, a[i], b[i]});
  return static_cast<int>(std::clamp(largest + 1, 0.0, double{io::kMaxCount}));
}

Candidates MakeCandidates(py::handle sensor_a, py::handle sensor_b, py::handle target,
                          py::handle error, std::optional<long long> num_sensors,
                          std::optional<long long> num_targets) {
  const py::array columns[] = {Column(sensor_a, 0), Column(sensor_b, 1), Column(target, 2),
                               Column(error, 3)};
  const py::ssize_t size = columns[0].shape(0);
  for (int field = 1; field < 4; ++field) {
    if (columns[field].shape(0) != size) {
      Fail(kColumns[field], "has " + std::to_string(columns[field].shape(0)) + " elements and " +
                                kColumns[0] + " " + std::to_string(size) +
                                "; the four arrays are one candidate per position");
    }
  }
  const ColumnReader a(columns[0]), b(columns[1]), k(columns[2]), e(columns[3]);
  const auto count = static_cast<std::size_t>(size);
  const int sensors = Count(num_sensors, "num_sensors", count, a, b);
  const int targets = Count(num_targets, "num_targets", count, k, k);

  py::gil_scoped_release release;
  auto candidates = std::make_shared<const CandidateSet>(io::CheckedCandidateSet(
      count,
      [&](std::size_t first, std::span<io::RawTrack> out) {
        a.Read(first, out, &io::RawTrack::sensor_a);
        b.Read(first, out, &io::RawTrack::sensor_b);
        k.Read(first, out, &io::RawTrack::target);
        e.Read(first, out, &io::RawTrack::error);
      },
      sensors, targets, kSource,
      [](std::size_t track, int field) {
        return field < 0 ? "candidate " + std::to_string(track)
                         : std::string(kColumns[field]) + "[" + std::to_string(track) + "]";
      }));
  return {std::move(candidates)};
}

}  // namespace

py::array TrackArray(std::span<const CandidateTrack> tracks, py::handle owner) {
  const std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(tracks.size())};
  const std::vector<py::ssize_t> strides = {sizeof(CandidateTrack)};
  if (owner) {
    py::array view(TrackDtype(), shape, strides, tracks.data(), owner);
    py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return view;
  }
  py::array copy(TrackDtype(), shape, strides);
  if (!tracks.empty()) std::memcpy(copy.mutable_data(), tracks.data(), tracks.size_bytes());
  return copy;
}

void BindArrays(py::module_& module) {
  py::class_<Candidates>(module, "Candidates",
                         "An explicit instance: candidate tracks (sensor_a, sensor_b, target, "
                         "error), checked as `foa solve` checks a file's tracks.")
      .def(py::init(&MakeCandidates), py::arg("sensor_a"), py::arg("sensor_b"), py::arg("target"),
           py::arg("error"), py::kw_only(), py::arg("num_sensors") = py::none(),
           py::arg("num_targets") = py::none(),
           "One candidate per position of the four 1-D arrays: indices int32 or int64 (read "
           "in place; other integer dtypes are converted), errors float64. num_sensors and "
           "num_targets default to one more than the largest index. A bad value raises "
           "ValueError naming the array and the position, with `foa solve`'s message.")
      .def_property_readonly("num_sensors",
                             [](const Candidates& self) { return self.set->num_sensors(); })
      .def_property_readonly("num_targets",
                             [](const Candidates& self) { return self.set->num_targets(); })
      .def("__len__", [](const Candidates& self) { return self.set->size(); })
      .def_property_readonly(
          "tracks",
          [](py::object self) {
            return TrackArray(self.cast<const Candidates&>().set->tracks(), self);
          },
          "The candidates as a read-only structured array (sensor_a < sensor_b, target, "
          "error), a view of the instance's memory.")
      .def("__repr__", [](const Candidates& self) {
        return "<foa.Candidates: " + std::to_string(self.set->size()) + " candidates, " +
               std::to_string(self.set->num_sensors()) + " sensors, " +
               std::to_string(self.set->num_targets()) + " targets>";
      });
}

}  // namespace foa::python
