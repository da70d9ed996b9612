// The `foa` command line's commands as library functions: apps/foa only
// wires command-line arguments to these (docs/cli.md).
//
//   foa::MetricRegistry metrics;
//   foa::AssignerRegistry assigners;
//   foa::plugins::RegisterBuiltins(metrics, assigners);
//   foa::io::SolveOptions options;
//   options.instance_path = "scene.json";
//   options.threshold = 2.5;
//   foa::io::SolveOutcome outcome = foa::io::Solve(options, metrics, assigners);
//   std::cout << outcome.json;
//
// Warnings:
//  1. Bad input — the instance, the warm start, an option out of range, an
//     unknown name — throws foa::InputError whose location is the JSON pointer or the
//     option ("--threshold"); the application prints what() as one line
//     (OneLine) and exits with status 2. A broken invariant
//     (foa::InvariantError) is a bug: exit status 1.
//  2. Solve() writes no file: the caller decides where the JSON goes
//     (stdout, or WriteTextFileAtomically()).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foa/assigner.h"
#include "foa/io/text_file.h"
#include "foa/registry.h"

namespace foa::io {

// What `foa solve` was asked; the defaults are the command line's.
struct SolveOptions {
  std::string instance_path;
  std::string assigner = "2-local";
  // The assigner's parameters (Registry::Create), e.g. {"epsilon", 0.25}
  // for line-ptas from `--param epsilon=0.25` or `--epsilon 0.25`.
  Parameters assigner_parameters;
  // The option that gave each parameter, for messages ("--epsilon"); one
  // not listed is reported at "--param NAME".
  std::map<std::string, std::string, std::less<>> parameter_options;
  std::string objective = "max-tracks";
  // An assignment JSON file to start from; empty for none.
  std::string initial_path;
  // Overrides the scene's metric; scene-form instances only.
  std::optional<std::string> metric;
  // delta_0, >= 0: the largest error of a candidate. For a scene the
  // smaller of this and the file's "threshold" applies; an explicit
  // instance's tracks above it are dropped.
  double threshold = std::numeric_limits<double>::infinity();
  // Wall-clock budget of the assigner, s, > 0.
  double time_limit_seconds = std::numeric_limits<double>::infinity();
  // Threads of the valid-track builder and of a decomposable assigner's
  // components, in [1, kMaxThreads].
  int num_threads = 1;
  // Prove how far the answer may be from the optimum (AssignmentProblem::bound).
  bool bound = false;
  // AssignmentProblem::switch_cost, against the warm start of initial_path.
  double switch_cost = 0.0;
  // The most bytes the instance file, and the warm start's, may hold
  // (ReadTextFile), >= 0.
  std::int64_t max_input_bytes = kDefaultMaxInputBytes;
};

struct SolveOutcome {
  AssignmentResult result;
  int num_candidates = 0;
  std::string json;  // FormatAssignment() of the result
};

// Reads the instance (and warm start), builds or prunes the candidates,
// runs the assigner. Throws InputError for anything wrong with the options
// or the files, before any solving starts, and when the assigner reports
// that the instance fails its precondition (SolveStatus::kPreconditionFailed,
// e.g. cameras not collinear for line-2approx), with the assigner's message.
SolveOutcome Solve(const SolveOptions& options, const MetricRegistry& metrics,
                   const AssignerRegistry& assigners);

// Text for `foa assigners`: every registered assigner with its description
// and traits (objectives, exact, proven ratios, needs a scene, summary), and
// each parameter it declares as "--param NAME=X: meaning".
std::string ListAssigners(const AssignerRegistry& assigners);
// Text for `foa metrics`: every registered metric with its description.
std::string ListMetrics(const MetricRegistry& metrics);

// "a, b, c": names for a help text or a message.
std::string JoinNames(const std::vector<std::string>& names);

// `message` with control characters (newlines) escaped: one line of stderr.
std::string OneLine(std::string_view message);

}  // namespace foa::io
