#include "foa/io/assignment_json.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <span>
#include <variant>

#include "foa/io/text_file.h"
#include "json_reader.h"

namespace foa::io {
namespace {

using internal::ChildPointer;
using internal::Describe;
using internal::Json;
using internal::JsonReader;

// JSON text of a scalar: numbers round-trip exactly, strings are escaped.
template <typename T>
std::string Scalar(const T& value) {
  return Json(value).dump();
}

void AppendKey(std::string* out, std::string_view indent, std::string_view key) {
  *out += indent;
  *out += Scalar(key);
  *out += ": ";
}

void AppendMember(std::string* out, std::string_view indent, std::string_view key,
                  const std::string& value, bool last = false) {
  AppendKey(out, indent, key);
  *out += value;
  *out += last ? "\n" : ",\n";
}

// The stats members in formats.md's order; an assigner's other figures
// follow, in the order it set them.
constexpr std::array<std::string_view, 15> kStatsOrder = {
    "status",         "message",    "num_candidates",    "improving_swaps", "passes",
    "proven_optimal", "nodes",      "upper_bound",       "lower_bound",     "gap",
    "iterations",     "components", "largest_component", "reassignments",   "penalized_error"};

std::size_t StatsRank(std::string_view name) {
  return std::find(kStatsOrder.begin(), kStatsOrder.end(), name) - kStatsOrder.begin();
}

// "[a, b, c]": IntegerListSize() bytes, which AppendIntegerList() writes
// straight into the answer's text, reserved once: a list of 10^7 untracked
// targets is 89 MB of text, which a string of its own, copied or growing by
// doubling, would hold twice.
int DigitsOf(int value, char (&digits)[16]) {
  return static_cast<int>(std::to_chars(digits, digits + sizeof digits, value).ptr - digits);
}

std::size_t IntegerListSize(std::span<const int> values) {
  char digits[16];
  std::size_t size = values.empty() ? 2 : 2 * values.size();  // brackets and ", "s
  for (int value : values) size += DigitsOf(value, digits);
  return size;
}

void AppendIntegerList(std::string* out, std::span<const int> values) {
  char digits[16];
  *out += "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) *out += ", ";
    out->append(digits, DigitsOf(values[i], digits));
  }
  *out += "]";
}

std::string Stats(const AssignmentResult& result, const CandidateSet& candidates) {
  std::vector<std::pair<std::string_view, std::string>> members;
  members.emplace_back("status", Scalar(SolveStatusName(result.status)));
  if (!result.message.empty()) members.emplace_back("message", Scalar(result.message));
  members.emplace_back("num_candidates", Scalar(candidates.size()));
  const AssignerStats& stats = result.stats;
  if (stats.proven_optimal) members.emplace_back("proven_optimal", Scalar(*stats.proven_optimal));
  if (stats.upper_bound) members.emplace_back("upper_bound", Scalar(*stats.upper_bound));
  if (stats.lower_bound) members.emplace_back("lower_bound", Scalar(*stats.lower_bound));
  if (stats.gap) members.emplace_back("gap", Scalar(*stats.gap));
  if (stats.components) members.emplace_back("components", Scalar(*stats.components));
  if (stats.largest_component) {
    members.emplace_back("largest_component", Scalar(*stats.largest_component));
  }
  if (stats.reassignments) members.emplace_back("reassignments", Scalar(*stats.reassignments));
  if (stats.penalized_error) {
    members.emplace_back("penalized_error", Scalar(*stats.penalized_error));
  }
  for (const AssignerFigures::Figure& figure : stats.figures.figures()) {
    members.emplace_back(figure.name,
                         std::visit([](auto value) { return Scalar(value); }, figure.value));
  }
  std::stable_sort(members.begin(), members.end(), [](const auto& x, const auto& y) {
    return StatsRank(x.first) < StatsRank(y.first);
  });
  std::string text = "{\n";
  for (std::size_t i = 0; i < members.size(); ++i) {
    AppendMember(&text, "    ", members[i].first, members[i].second, i + 1 == members.size());
  }
  return text + "  }";
}

// /tracks/<index>: {"sensors": [a, b], "target": k, ...}.
struct ListedTrack {
  double sensor_a;
  double sensor_b;
  double target;
};

ListedTrack ReadListedTrack(const JsonReader& reader, const Json& element,
                            const std::string& pointer) {
  if (!element.is_object()) {
    reader.Fail(pointer,
                "must be a track {\"sensors\": [a, b], \"target\": k}, got " + Describe(element));
  }
  const std::string sensors_pointer = ChildPointer(pointer, "sensors");
  const Json& sensors = reader.Require(element, pointer, "sensors");
  if (!sensors.is_array() || sensors.size() != 2) {
    reader.Fail(sensors_pointer,
                "must be a sensor pair [a, b], got " + Describe(sensors) +
                    (sensors.is_array() ? " of " + std::to_string(sensors.size()) : std::string()));
  }
  return {reader.NonNegativeInteger(sensors[0], ChildPointer(sensors_pointer, std::size_t{0})),
          reader.NonNegativeInteger(sensors[1], ChildPointer(sensors_pointer, std::size_t{1})),
          reader.NonNegativeInteger(reader.Require(element, pointer, "target"),
                                    ChildPointer(pointer, "target"))};
}

}  // namespace

std::string FormatAssignment(const AssignmentResult& result, const CandidateSet& candidates,
                             std::string_view assigner, Objective objective,
                             std::optional<std::string_view> metric,
                             std::optional<double> threshold, const FileIndices* indices) {
  const auto sensor = [indices](int s) { return indices != nullptr ? indices->sensors[s] : s; };
  const auto target = [indices](int k) { return indices != nullptr ? indices->targets[k] : k; };
  std::string tracks = "[";
  for (std::size_t i = 0; i < result.track_ids.size(); ++i) {
    const CandidateTrack& track = candidates[result.track_ids[i]];
    tracks += i == 0 ? "\n" : ",\n";
    tracks += "    {\"sensors\": [" + std::to_string(sensor(track.sensor_a)) + ", " +
              std::to_string(sensor(track.sensor_b)) +
              "], \"target\": " + std::to_string(target(track.target)) +
              ", \"error\": " + Scalar(track.error) + "}";
  }
  tracks += result.track_ids.empty() ? "]" : "\n  ]";

  const std::string stats = Stats(result, candidates);

  // The lists are most of the text: reserved once, it is never copied.
  std::string text;
  text.reserve(tracks.size() + IntegerListSize(result.untracked_targets) + stats.size() + 1024);
  text += "{\n";
  AppendMember(&text, "  ", "assigner", Scalar(assigner));
  AppendMember(&text, "  ", "objective", Scalar(ObjectiveName(objective)));
  if (metric) AppendMember(&text, "  ", "metric", Scalar(*metric));
  if (threshold) AppendMember(&text, "  ", "threshold", Scalar(*threshold));
  AppendMember(&text, "  ", "tracks", tracks);
  AppendMember(&text, "  ", "num_tracks", Scalar(result.num_tracks));
  AppendMember(&text, "  ", "total_error", Scalar(result.total_error));
  AppendMember(&text, "  ", "max_error", Scalar(result.max_error));
  AppendKey(&text, "  ", "untracked_targets");
  AppendIntegerList(&text, result.untracked_targets);
  text += ",\n";
  AppendMember(&text, "  ", "seconds", Scalar(result.seconds));
  AppendMember(&text, "  ", "stats", stats, /*last=*/true);
  text += "}\n";
  return text;
}

std::vector<int> ParseAssignment(std::string_view text, const std::string& source,
                                 const CandidateSet& candidates, const FileIndices* indices) {
  // The candidates' index of the file's `index` among `file` (ascending),
  // or -1; the identity without indices.
  const auto candidate_index = [](const std::vector<int>* file, double index) {
    if (index > INT_MAX) return -1;
    if (file == nullptr) return static_cast<int>(index);
    const auto found = std::lower_bound(file->begin(), file->end(), static_cast<int>(index));
    return found != file->end() && *found == index ? static_cast<int>(found - file->begin()) : -1;
  };
  const std::vector<int>* file_sensors = indices != nullptr ? &indices->sensors : nullptr;
  const std::vector<int>* file_targets = indices != nullptr ? &indices->targets : nullptr;
  const JsonReader reader(source);
  std::vector<int> ids;
  // Which listed track (its index in the file) holds each sensor and target.
  std::vector<int> sensor_owner(candidates.num_sensors(), -1);
  std::vector<int> target_owner(candidates.num_targets(), -1);
  const internal::StreamedArray streamed{
      "tracks", [&](const Json& element, std::size_t index) {
        const std::string pointer = ChildPointer("/tracks", index);
        const ListedTrack track = ReadListedTrack(reader, element, pointer);
        const int sensor_a = candidate_index(file_sensors, track.sensor_a);
        const int sensor_b = candidate_index(file_sensors, track.sensor_b);
        const int target = candidate_index(file_targets, track.target);
        const int id = sensor_a >= 0 && sensor_b >= 0 && target >= 0
                           ? candidates.Find(sensor_a, sensor_b, target)
                           : -1;
        if (id < 0) {
          reader.Fail(pointer, "sensors " + internal::FormatInteger(track.sensor_a) + " and " +
                                   internal::FormatInteger(track.sensor_b) + " with target " +
                                   internal::FormatInteger(track.target) +
                                   " is not a candidate track of this instance");
        }
        const CandidateTrack& candidate = candidates[id];
        // `key` of `file` (the file's indices), for the message.
        auto claim = [&](std::vector<int>& owner, const std::vector<int>* file, int key,
                         const char* what) {
          if (owner[key] >= 0) {
            reader.Fail(pointer, std::string("uses ") + what + " " +
                                     std::to_string(file != nullptr ? (*file)[key] : key) +
                                     ", as /tracks/" + std::to_string(owner[key]) + " does");
          }
          owner[key] = static_cast<int>(index);
        };
        claim(sensor_owner, file_sensors, candidate.sensor_a, "sensor");
        claim(sensor_owner, file_sensors, candidate.sensor_b, "sensor");
        claim(target_owner, file_targets, candidate.target, "target");
        ids.push_back(id);
      }};
  const Json root = internal::ParseDocument(text, source, std::span(&streamed, 1));
  if (!root.is_object()) {
    reader.Fail("", "an assignment must be a JSON object, got " + Describe(root));
  }
  reader.ExpectArray(reader.Require(root, "", "tracks"), "/tracks", "tracks", INT_MAX);
  return ids;
}

std::vector<int> ReadAssignment(const std::string& path, const CandidateSet& candidates,
                                std::int64_t max_input_bytes, const FileIndices* indices) {
  return ParseAssignment(ReadTextFile(path, max_input_bytes), path, candidates, indices);
}

}  // namespace foa::io
