#include "foa/io/instance_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "foa/candidate_set.h"
#include "foa/input_error.h"
#include "foa/io/text_file.h"
#include "json_reader.h"

namespace foa::io {
namespace {

using internal::ChildPointer;
using internal::Describe;
using internal::Json;
using internal::JsonReader;

// Candidate ids are int32 (CandidateSet).
constexpr std::size_t kMaxTracks = INT32_MAX - 1;

// /tracks/<index>: [a, b, k, error], its numbers as given (CheckTracks
// checks them once the counts are known: the members may come in any order).
RawTrack ReadRawTrack(const JsonReader& reader, const Json& element, std::size_t index) {
  // The common case, read without building any pointer text: three
  // non-negative integer literals (nlohmann reads them as unsigned) and a
  // number. Anything else goes through the checks below, which name the
  // problem.
  auto is_index = [](const Json& value) { return value.is_number_unsigned(); };
  if (element.is_array() && element.size() == 4 && is_index(element[0]) && is_index(element[1]) &&
      is_index(element[2]) && element[3].is_number()) {
    return {element[0].get<double>(), element[1].get<double>(), element[2].get<double>(),
            element[3].get<double>()};
  }
  const std::string pointer = ChildPointer("/tracks", index);
  if (!element.is_array() || element.size() != 4) {
    reader.Fail(pointer, "must be a track [a, b, k, error], got " +
                             (element.is_array()
                                  ? "an array of " + std::to_string(element.size()) + " elements"
                                  : Describe(element)));
  }
  auto field = [&pointer](std::size_t i) { return ChildPointer(pointer, i); };
  return {reader.NonNegativeInteger(element[0], field(0)),
          reader.NonNegativeInteger(element[1], field(1)),
          reader.NonNegativeInteger(element[2], field(2)), reader.Number(element[3], field(3))};
}

std::string Range(int count) { return "[0, " + std::to_string(count) + ")"; }

// An error as a message shows it: JSON's text of the number, "nan" or "inf".
std::string FormatError(double error) {
  if (std::isnan(error)) return "nan";
  if (std::isinf(error)) return error > 0 ? "inf" : "-inf";
  return std::floor(error) == error ? internal::FormatInteger(error) : Json(error).dump();
}

void ReadDescription(const JsonReader& reader, const Json& root) {
  if (const Json* description = JsonReader::Find(root, "description")) {
    reader.String(*description, "/description");
  }
}

ExplicitInstance ReadExplicit(const JsonReader& reader, const Json& root,
                              const std::vector<RawTrack>& raw) {
  reader.ExpectObject(root, "", "an explicit instance",
                      {"num_sensors", "num_targets", "tracks", "description"});
  ExplicitInstance instance;
  instance.num_sensors =
      reader.Count(reader.Require(root, "", "num_sensors"), "/num_sensors", kMaxCount);
  instance.num_targets =
      reader.Count(reader.Require(root, "", "num_targets"), "/num_targets", kMaxCount);
  // Its elements were streamed into `raw`; what is left is the placeholder.
  reader.ExpectArray(root["tracks"], "/tracks", "tracks [a, b, k, error]", kMaxTracks);
  ReadDescription(reader, root);
  instance.tracks =
      CheckTracks(raw, instance.num_sensors, instance.num_targets, reader.source(),
                  [](std::size_t track, int field) {
                    const std::string pointer = ChildPointer("/tracks", track);
                    return field < 0 ? pointer : ChildPointer(pointer, std::size_t(field));
                  });
  return instance;
}

Sensor ReadSensor(const JsonReader& reader, const Json& value, const std::string& pointer) {
  reader.ExpectObject(value, pointer, "a sensor",
                      {"kind", "position", "heading", "fov", "max_range", "sigma"});
  const std::string kind_pointer = ChildPointer(pointer, "kind");
  const std::string kind = reader.String(reader.Require(value, pointer, "kind"), kind_pointer);
  if (kind != "bearing" && kind != "range") {
    reader.Fail(kind_pointer,
                "unknown sensor kind '" + internal::Printable(kind) + "' (known: bearing, range)");
  }
  const Vec2 position =
      reader.Point(reader.Require(value, pointer, "position"), ChildPointer(pointer, "position"));
  Sensor sensor = kind == "bearing" ? Sensor::Bearing(position) : Sensor::Range(position);

  // Absent fields keep the kind's defaults (sensor.h).
  auto read = [&](const char* key, double* field, bool bearing_only) {
    if (const Json* member = JsonReader::Find(value, key)) {
      if (bearing_only && sensor.kind != SensorKind::kBearing) {
        reader.Fail(ChildPointer(pointer, key), "applies to bearing sensors only");
      }
      *field = reader.Number(*member, ChildPointer(pointer, key));
    }
  };
  read("heading", &sensor.heading, /*bearing_only=*/true);
  read("fov", &sensor.field_of_view, /*bearing_only=*/true);
  read("max_range", &sensor.max_range, /*bearing_only=*/false);
  read("sigma", &sensor.sigma, /*bearing_only=*/false);

  std::string why;
  if (!sensor.IsValid(&why)) reader.FailWithField(pointer, why, {{"field_of_view", "fov"}});
  return sensor;
}

Mat2 ReadMatrix(const JsonReader& reader, const Json& value, const std::string& pointer) {
  const char* shape = "must be a 2 x 2 matrix [[xx, xy], [yx, yy]], got ";
  if (!value.is_array() || value.size() != 2) reader.Fail(pointer, shape + Describe(value));
  Mat2 matrix;
  for (std::size_t row = 0; row < 2; ++row) {
    const std::string row_pointer = ChildPointer(pointer, row);
    if (!value[row].is_array() || value[row].size() != 2) {
      reader.Fail(row_pointer, "must be a matrix row [a, b], got " + Describe(value[row]));
    }
    for (std::size_t column = 0; column < 2; ++column) {
      matrix(static_cast<int>(row), static_cast<int>(column)) =
          reader.Number(value[row][column], ChildPointer(row_pointer, column));
    }
  }
  return matrix;
}

TargetBelief ReadTarget(const JsonReader& reader, const Json& value, const std::string& pointer) {
  reader.ExpectObject(value, pointer, "a target", {"position", "covariance"});
  TargetBelief belief;
  belief.mean =
      reader.Point(reader.Require(value, pointer, "position"), ChildPointer(pointer, "position"));
  if (const Json* covariance = JsonReader::Find(value, "covariance")) {
    belief.covariance = ReadMatrix(reader, *covariance, ChildPointer(pointer, "covariance"));
  }
  std::string why;
  if (!belief.IsValid(&why)) reader.FailWithField(pointer, why);
  return belief;
}

std::vector<Vec2> ReadPoints(const JsonReader& reader, const Json& value,
                             const std::string& pointer, std::string_view what) {
  reader.ExpectArray(value, pointer, what, kMaxCount);
  std::vector<Vec2> points;
  points.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    points.push_back(reader.Point(value[i], ChildPointer(pointer, i)));
  }
  return points;
}

Occluder ReadOccluder(const JsonReader& reader, const Json& value, const std::string& pointer) {
  reader.ExpectObject(value, pointer, "an occluder", {"segment", "polygon", "disc"});
  if (value.size() != 1) {
    reader.Fail(pointer, value.empty() ? "needs a shape: segment, polygon or disc"
                                       : "has more than one shape; an occluder is one segment, "
                                         "polygon or disc");
  }
  Occluder occluder;
  if (const Json* segment = JsonReader::Find(value, "segment")) {
    const std::string shape_pointer = ChildPointer(pointer, "segment");
    const std::vector<Vec2> ends = ReadPoints(reader, *segment, shape_pointer, "two points");
    if (ends.size() != 2) {
      reader.Fail(shape_pointer, "must be a segment [[x, y], [x, y]], got " +
                                     std::to_string(ends.size()) + " points");
    }
    occluder = Segment{ends[0], ends[1]};
  } else if (const Json* polygon = JsonReader::Find(value, "polygon")) {
    occluder = Polygon{
        ReadPoints(reader, *polygon, ChildPointer(pointer, "polygon"), "the polygon's vertices")};
  } else {
    const std::string shape_pointer = ChildPointer(pointer, "disc");
    const Json& disc = value["disc"];
    reader.ExpectObject(disc, shape_pointer, "a disc", {"center", "radius"});
    const std::string radius_pointer = ChildPointer(shape_pointer, "radius");
    const Json& radius_value = reader.Require(disc, shape_pointer, "radius");
    const double radius = reader.Number(radius_value, radius_pointer);
    if (radius < 0) reader.Fail(radius_pointer, "must be >= 0, got " + radius_value.dump());
    occluder = Disc{reader.Point(reader.Require(disc, shape_pointer, "center"),
                                 ChildPointer(shape_pointer, "center")),
                    radius};
  }
  std::string why;
  if (!IsValid(occluder, &why)) reader.FailWithField(pointer, why);
  return occluder;
}

// The lists of a scene, read element by element as the parser streams them
// (never a JSON tree of them: a sensor's tree takes ten times its text).
struct SceneLists {
  std::vector<Sensor> sensors;
  std::vector<TargetBelief> beliefs;
  std::vector<Occluder> occluders;
};

// The streamed array `key` of a scene: each element read by read_element
// into *elements, at most kMaxCount of them.
template <typename Element, typename ReadElement>
internal::StreamedArray StreamList(const JsonReader& reader, const char* key,
                                   ReadElement read_element, std::vector<Element>* elements) {
  return {key, [&reader, key, read_element, elements](const Json& element, std::size_t index) {
            const std::string pointer = ChildPointer("", key);
            if (index >= static_cast<std::size_t>(kMaxCount)) {
              reader.Fail(pointer,
                          "has more elements than the limit of " + std::to_string(kMaxCount));
            }
            elements->push_back(read_element(reader, element, ChildPointer(pointer, index)));
          }};
}

SceneInstance ReadScene(const JsonReader& reader, const Json& root, SceneLists&& lists) {
  reader.ExpectObject(root, "", "a scene instance",
                      {"sensors", "targets", "occluders", "metric", "threshold", "description"});
  // The lists' elements are in `lists`; the tree holds empty placeholders,
  // or what the member was when it was no array.
  reader.ExpectArray(reader.Require(root, "", "sensors"), "/sensors", "sensors", kMaxCount);
  reader.ExpectArray(reader.Require(root, "", "targets"), "/targets", "targets", kMaxCount);
  if (const Json* occluders = JsonReader::Find(root, "occluders")) {
    reader.ExpectArray(*occluders, "/occluders", "occluders", kMaxCount);
  }
  SceneInstance instance;
  instance.scene.sensors = std::move(lists.sensors);
  instance.beliefs = std::move(lists.beliefs);
  instance.scene.occluders = std::move(lists.occluders);
  if (const Json* metric = JsonReader::Find(root, "metric")) {
    instance.metric = reader.String(*metric, "/metric");
  }
  if (const Json* threshold = JsonReader::Find(root, "threshold")) {
    instance.threshold = reader.Number(*threshold, "/threshold");
    if (instance.threshold < 0) {
      reader.Fail("/threshold", "must be >= 0, got " + threshold->dump());
    }
  }
  ReadDescription(reader, root);
  return instance;
}

}  // namespace

namespace {

// CheckTracks' checks of each track alone, for `tracks`, the tracks
// first, first + 1, ... of the input: appends them to *candidates. Each
// track takes one test of all its fields; only a track that fails it goes
// through the checks one by one, for the first field's message.
void CheckFields(std::span<const RawTrack> tracks, std::size_t first, int num_sensors,
                 int num_targets, const std::string& source, const TrackLocator& locate,
                 std::vector<CandidateTrack>* candidates) {
  const double sensors = num_sensors;
  const double targets = num_targets;
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    const RawTrack& track = tracks[j];
    const bool in_range = track.sensor_a >= 0 && track.sensor_a < sensors && track.sensor_b >= 0 &&
                          track.sensor_b < sensors && track.target >= 0 && track.target < targets &&
                          track.error >= 0 && track.error <= kMaxTrackError;
    // The indices as int32 (exact for those in range), which must differ.
    const auto a = in_range ? static_cast<std::int32_t>(track.sensor_a) : 0;
    const auto b = in_range ? static_cast<std::int32_t>(track.sensor_b) : 0;
    if (!in_range || a == b) {
      const std::size_t i = first + j;
      auto fail = [&](int field, const std::string& message) {
        throw InputError(source, locate(i, field), message);
      };
      auto check = [&](double index, int count, int field, const char* what) {
        if (!(index >= 0 && index < count)) {
          fail(field, std::string(what) + " index " + internal::FormatInteger(index) +
                          " out of range " + Range(count));
        }
      };
      check(track.sensor_a, num_sensors, 0, "sensor");
      check(track.sensor_b, num_sensors, 1, "sensor");
      check(track.target, num_targets, 2, "target");
      if (!(track.error >= 0)) fail(3, "error must be >= 0, got " + FormatError(track.error));
      if (track.error > kMaxTrackError) {
        fail(3, "error must be <= 1e300 (larger is infinite: leave the track out), got " +
                    FormatError(track.error));
      }
      fail(-1, "both sensors are " + std::to_string(a) + "; a track needs two different sensors");
    }
    candidates->push_back(
        {std::min(a, b), std::max(a, b), static_cast<std::int32_t>(track.target), track.error});
  }
}

// Fails on `repeat` of `candidates`, naming the later copy and the earlier
// one. (b, a, k) repeats (a, b, k) too: the candidates hold a < b.
[[noreturn]] void FailRepeat(std::span<const CandidateTrack> candidates,
                             const RepeatedCandidate& repeat, const std::string& source,
                             const TrackLocator& locate) {
  const CandidateTrack& track = candidates[repeat.later];
  throw InputError(source, locate(static_cast<std::size_t>(repeat.later), -1),
                   "duplicates " + locate(static_cast<std::size_t>(repeat.earlier), -1) +
                       " (sensors " + std::to_string(track.sensor_a) + " and " +
                       std::to_string(track.sensor_b) + ", target " + std::to_string(track.target) +
                       ")");
}

}  // namespace

std::vector<CandidateTrack> CheckTracks(std::span<const RawTrack> tracks, int num_sensors,
                                        int num_targets, const std::string& source,
                                        const TrackLocator& locate) {
  std::vector<CandidateTrack> candidates;
  candidates.reserve(tracks.size());
  CheckFields(tracks, 0, num_sensors, num_targets, source, locate, &candidates);
  if (const auto repeat = FindRepeatedCandidate(num_sensors, num_targets, candidates)) {
    FailRepeat(candidates, *repeat, source, locate);
  }
  return candidates;
}

CandidateSet CheckedCandidateSet(std::size_t count, const TrackSource& read, int num_sensors,
                                 int num_targets, const std::string& source,
                                 const TrackLocator& locate) {
  constexpr std::size_t kChunk = 4096;  // 128 KiB of raw tracks
  std::vector<RawTrack> chunk(std::min(count, kChunk));
  std::vector<CandidateTrack> tracks;
  tracks.reserve(count);
  for (std::size_t first = 0; first < count; first += kChunk) {
    const std::span<RawTrack> part = std::span(chunk).first(std::min(kChunk, count - first));
    read(first, part);
    CheckFields(part, first, num_sensors, num_targets, source, locate, &tracks);
  }
  std::optional<RepeatedCandidate> repeat;
  CandidateSet candidates(num_sensors, num_targets, std::move(tracks), &repeat);
  if (repeat) FailRepeat(candidates.tracks(), *repeat, source, locate);
  return candidates;
}

Instance ParseInstance(std::string_view text, const std::string& source) {
  const JsonReader reader(source);
  std::vector<RawTrack> raw;
  SceneLists lists;
  const internal::StreamedArray streamed[] = {
      {"tracks",
       [&reader, &raw](const Json& element, std::size_t index) {
         if (index >= kMaxTracks) {
           reader.Fail("/tracks", "more than " + std::to_string(kMaxTracks) + " tracks");
         }
         raw.push_back(ReadRawTrack(reader, element, index));
       }},
      StreamList(reader, "sensors", ReadSensor, &lists.sensors),
      StreamList(reader, "targets", ReadTarget, &lists.beliefs),
      StreamList(reader, "occluders", ReadOccluder, &lists.occluders)};
  const Json root = internal::ParseDocument(text, source, streamed);

  if (!root.is_object()) {
    reader.Fail("", "an instance must be a JSON object, got " + Describe(root));
  }
  const bool has_tracks = root.contains("tracks");
  const bool has_sensors = root.contains("sensors");
  if (has_tracks && has_sensors) {
    reader.Fail("",
                "has both \"tracks\" (explicit form) and \"sensors\" (scene form); "
                "an instance is one or the other");
  }
  if (!has_tracks && !has_sensors) {
    reader.Fail("", "has neither \"tracks\" (explicit form) nor \"sensors\" (scene form)");
  }
  Instance instance{source, {}};
  if (has_tracks) {
    instance.form = ReadExplicit(reader, root, raw);
  } else {
    instance.form = ReadScene(reader, root, std::move(lists));
  }
  return instance;
}

Instance ReadInstance(const std::string& path, std::int64_t max_input_bytes) {
  return ParseInstance(ReadTextFile(path, max_input_bytes), path);
}

}  // namespace foa::io
