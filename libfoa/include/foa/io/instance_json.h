// Instance JSON: reading a focus-of-attention instance from a file, in
// either of its two forms (docs/formats.md has every field, unit and limit).
//
//  * Explicit form — any cost function, the paper's section 3.1 reduction
//    from 3D-assignment: the candidate tracks are listed directly.
//      {"num_sensors": 4, "num_targets": 2,
//       "tracks": [[0, 1, 0, 0.5], [2, 3, 1, 1.25]]}
//  * Scene form — sensors, targets and occluders; the candidates are built
//    from it with an error metric and a threshold (paper 3.5's valid tracks).
//      {"sensors": [{"kind": "bearing", "position": [0, 0]}, ...],
//       "targets": [{"position": [3, 4]}], "metric": "posterior-det"}
//
// The form is decided by the top-level member "tracks" (explicit) or
// "sensors" (scene); both or neither is an error.
//
//   foa::io::Instance instance = foa::io::ReadInstance("scene.json");
//   if (const auto* scene = std::get_if<foa::io::SceneInstance>(&instance.form)) { ... }
//
// Warnings:
//  1. Every problem with the input throws foa::InputError(source, JSON
//     pointer, message), e.g. "in.json: /tracks/3/0: sensor index 7 out of
//     range [0, 5)". Nothing else is thrown for bad input.
//  2. Strict: unknown member names are errors (a typo such as "sigmaa" must
//     not silently fall back to a default), and so are duplicate keys.
//  3. Sizes are limited before anything is allocated: at most kMaxCount
//     sensors and targets, nesting at most 64 deep. The explicit form's
//     tracks, and a scene's sensors, targets and occluders, are read one at
//     a time, without a JSON tree of them (such a tree takes about ten
//     times the bytes of its text); a scene's candidates are bounded by
//     ValidTrackBuilder::Options.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "foa/candidate_set.h"
#include "foa/candidate_track.h"
#include "foa/io/text_file.h"
#include "foa/scene.h"
#include "foa/target_belief.h"

namespace foa::io {

// The most sensors, and the most targets, an instance may have.
inline constexpr int kMaxCount = 10'000'000;
// The metric of a scene that names none.
inline constexpr const char* kDefaultMetric = "posterior-det";

struct ExplicitInstance {
  int num_sensors = 0;
  int num_targets = 0;
  // In file order, each with sensor_a < sensor_b (a file may list either
  // order), all distinct and in range.
  std::vector<CandidateTrack> tracks;
};

struct SceneInstance {
  Scene scene;
  std::vector<TargetBelief> beliefs;  // one per target, in file order
  // "metric", when the file names one; kDefaultMetric applies otherwise.
  // Not checked against a registry here.
  std::optional<std::string> metric;
  // "threshold", delta_0 >= 0; +inf when absent.
  double threshold = std::numeric_limits<double>::infinity();
};

struct Instance {
  std::string source;  // the file name as given, for later messages
  std::variant<ExplicitInstance, SceneInstance> form;
};

// An explicit track as given, before its checks: indices as doubles (exact
// up to 2^53; any value, negative or out of range, is checked), the error
// as given (NaN included).
struct RawTrack {
  double sensor_a = 0;
  double sensor_b = 0;
  double target = 0;
  double error = 0;
};

// Where field `field` of track `track` is, for messages: field 0 to 3 is
// sensor_a, sensor_b, target and error; -1 is the whole track. A file's
// tracks are at "/tracks/<track>[/<field>]".
using TrackLocator = std::function<std::string(std::size_t track, int field)>;

// The checks ParseInstance() makes on an explicit instance's tracks, for
// tracks that come from elsewhere (the Python module's arrays), with the
// same messages: every index in [0, count), two different sensors, an error
// in [0, kMaxTrackError] (NaN is refused), no (a, b, k) twice. Returns the
// tracks as candidates with sensor_a < sensor_b, in order; throws
// InputError(source, locate(track, field), message) at the first offence
// (the lowest track; for a duplicate, the later copy). Linear in the
// tracks, sensors and targets (FindRepeatedCandidate, foa/candidate_set.h).
std::vector<CandidateTrack> CheckTracks(std::span<const RawTrack> tracks, int num_sensors,
                                        int num_targets, const std::string& source,
                                        const TrackLocator& locate);

// Tracks kept elsewhere (columns of numbers): writes tracks first,
// first + 1, ..., first + out.size() - 1, as given, to `out`.
using TrackSource = std::function<void(std::size_t first, std::span<RawTrack> out)>;

// CheckTracks over `count` tracks read from `read` a few thousand at a time
// (so a column is read in one tight loop), and the candidate set of the
// checked tracks: the same checks and messages, with the repeat test done
// once, by the set's construction.
CandidateSet CheckedCandidateSet(std::size_t count, const TrackSource& read, int num_sensors,
                                 int num_targets, const std::string& source,
                                 const TrackLocator& locate);

// Parses instance JSON text; `source` names it in error messages.
Instance ParseInstance(std::string_view text, const std::string& source);

// Reads and parses the file at `path` (source = path as given), of at most
// `max_input_bytes` (ReadTextFile); an unreadable file is an InputError too.
Instance ReadInstance(const std::string& path,
                      std::int64_t max_input_bytes = kDefaultMaxInputBytes);

}  // namespace foa::io
