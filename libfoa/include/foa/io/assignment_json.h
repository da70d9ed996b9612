// Assignment JSON: the answer of `foa solve` as a file, and reading such a
// file back as a warm start (`foa solve --initial`). docs/formats.md lists
// every field.
//
//   {
//     "assigner": "2-local",
//     "objective": "max-tracks",
//     "metric": "posterior-det", "threshold": 2.5,    (when the instance has them)
//     "tracks": [
//       {"sensors": [0, 1], "target": 0, "error": 0.5}
//     ],
//     "num_tracks": 1, "total_error": 0.5, "max_error": 0.5,
//     "untracked_targets": [1], "seconds": 1.5e-05,
//     "stats": {"status": "solved", "num_candidates": 3, "improving_swaps": 0, "passes": 1}
//   }
//
//   std::string text = foa::io::FormatAssignment(result, candidates, "2-local",
//                                                foa::Objective::kMaxTracks);
//   std::vector<int> initial = foa::io::ReadAssignment("previous.json", candidates);
//
// Warnings:
//  1. Reading uses only each track's "sensors" and "target": the other
//     members are figures derived from them and are ignored, so the output
//     of any foa version (or a hand-written {"tracks": [...]}) is accepted.
//  2. Every listed track must be a candidate of the instance being solved,
//     and no two may share a sensor or a target; otherwise InputError names
//     "/tracks/<i>".
//  3. A figure that is not finite (a total error overflowing a double) is
//     written as null: JSON has no infinity.
//  4. Candidates may be renumbered (FileIndices): Solve() keeps only the
//     sensors and targets an explicit instance's tracks use, so what a file
//     declares and never uses costs no memory. Given the FileIndices, both
//     directions speak the file's indices.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foa/assigner.h"
#include "foa/candidate_set.h"
#include "foa/io/text_file.h"

namespace foa::io {

// The file's sensor and target indices of renumbered candidates (warning 4):
// candidate sensor s is the file's sensors[s], candidate target k the
// file's targets[k]; both ascending.
struct FileIndices {
  std::vector<int> sensors;
  std::vector<int> targets;
};

// The assignment JSON of `result`, solved by `assigner` over `candidates`
// for `objective`, with the metric that rated them and delta_0 when given;
// one track per line, ends with a newline. With `indices` the tracks' sensors
// and targets are written as the file's; result.untracked_targets is
// written as it is.
std::string FormatAssignment(const AssignmentResult& result, const CandidateSet& candidates,
                             std::string_view assigner, Objective objective,
                             std::optional<std::string_view> metric = std::nullopt,
                             std::optional<double> threshold = std::nullopt,
                             const FileIndices* indices = nullptr);

// The candidate ids of the tracks an assignment file lists, in file order:
// a packing of `candidates`. `source` names the text in error messages.
std::vector<int> ParseAssignment(std::string_view text, const std::string& source,
                                 const CandidateSet& candidates,
                                 const FileIndices* indices = nullptr);

// ParseAssignment() of the file at `path`, of at most `max_input_bytes`
// (ReadTextFile).
std::vector<int> ReadAssignment(const std::string& path, const CandidateSet& candidates,
                                std::int64_t max_input_bytes = kDefaultMaxInputBytes,
                                const FileIndices* indices = nullptr);

}  // namespace foa::io
