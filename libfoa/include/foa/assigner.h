// Assigner: chooses disjoint candidate tracks — which sensor pair tracks
// which target this step.
//
// Three objects, as OMPL's SpaceInformation / ProblemDefinition / Planner:
// the Scene (sensors, occluders), the AssignmentProblem (this step's
// candidates, the objective, a warm start) and the Assigner. Every assigner
// declares what it can do in AssignerTraits; outcomes (time limit reached,
// precondition not met, objective not supported) come back in the
// AssignmentResult's status and message, never as exceptions.
//
//   foa::AssignmentProblem problem{.candidates = candidates};
//   std::unique_ptr<foa::Assigner> assigner = registry.Create("2-local");
//   foa::AssignmentResult result = assigner->Solve(problem);
//   std::cout << result.BriefReport() << "\n";
//
// The objectives:
//  * kMaxTracks (paper 3.5): as many disjoint tracks as possible; among
//    equal counts, lower total error where the algorithm can.
//  * kMinError (paper 3.1, FOA proper): track every target if possible with
//    the least total error; if not all can be tracked, as many as possible,
//    then the least total error.
// Both rank solutions (count first, then total error); they differ in what
// an algorithm promises: a max-tracks ratio bounds OPT count / our count, a
// min-error ratio bounds our total error / OPT total error.
//
// How near the optimum: with problem.bound set (or from an assigner that
// certifies its answers, such as "lagrangian"), the result carries sensor
// prices that prove an upper bound on the count and, for kMinError, a lower
// bound on the total error (assignment_bound.h); stats.gap is how far the
// answer may be from the optimum.
//
// Stable reassignment: with problem.switch_cost C > 0 a target that keeps
// its track of problem.initial (the previous step's assignment) costs C
// less. Solve() adds C to the error of every other candidate, which ranks
// packings of one count exactly as "C less per kept track" does and keeps
// every error >= 0, so every assigner that reads the candidates' errors
// takes it; stats.penalized_error is the objective it minimized.
//
// Components: when the traits say `decomposable`, Solve() splits the
// candidates into connected components (candidate_components.h), solves
// each alone, on problem.num_threads threads, and joins the answers: their
// stats.figures are summed, proven_optimal holds when it holds for each.
// The answer does not depend on the thread count.
//
// Warnings:
//  1. An assigner object is immutable once made: Solve() is const and may
//     run concurrently on different problems.
//  2. `seconds` is the wall time inside Solve(), including any greedy start
//     and the bound.
//  3. A time limit is shared: the components' searches and the bound all
//     run inside it, each component getting a share by its size.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "foa/assignment_bound.h"
#include "foa/candidate_set.h"
#include "foa/scene.h"
#include "foa/target_belief.h"

namespace foa {

enum class Objective { kMaxTracks, kMinError };

// "max-tracks" or "min-error".
const char* ObjectiveName(Objective objective);
std::optional<Objective> ParseObjective(std::string_view name);

struct AssignerTraits {
  bool supports_max_tracks = false;
  bool supports_min_error = false;
  // The answer is a proven optimum whenever Solve() reports proven_optimal.
  bool exact = false;
  // Proven worst-case ratio OPT count / our count for kMaxTracks (>= 1).
  std::optional<double> max_tracks_ratio;
  // Proven worst-case ratio our total error / OPT total error for kMinError.
  std::optional<double> min_error_ratio;
  // The assigner needs the scene (problem.scene not null).
  bool needs_scene = false;
  // Assign() reads only the candidates, and its answer on independent
  // components is the union of its answers on each: Solve() may split them.
  bool decomposable = false;
  // One line for `foa assigners`: source, guarantee, running time.
  std::string summary;

  bool Supports(Objective objective) const {
    return objective == Objective::kMaxTracks ? supports_max_tracks : supports_min_error;
  }
};

// The most threads any stage of foa takes (AssignmentProblem::num_threads,
// ValidTrackBuilder, FilterBank): more than a machine has cores is a typo.
inline constexpr int kMaxThreads = 1024;

struct AssignmentProblem {
  const CandidateSet& candidates;
  Objective objective = Objective::kMaxTracks;
  // Present when the instance came from a scene (geometric assigners need it).
  const Scene* scene = nullptr;
  std::span<const TargetBelief> beliefs = {};
  // Warm start: ids of a disjoint set of candidates, for assigners that
  // improve a given solution; empty for none.
  std::vector<int> initial = {};
  // Wall-clock budget, s, > 0, for assigners that search; +inf for none.
  double time_limit_seconds = std::numeric_limits<double>::infinity();
  // Prove how far the answer may be from the optimum (header): fills
  // result.certificate and stats.upper_bound, lower_bound and gap.
  bool bound = false;
  // Threads solving the components of a decomposable assigner, in [1,
  // kMaxThreads].
  int num_threads = 1;
  // In [0, kMaxTrackError]: a target keeping its track of `initial` costs
  // this much less (header). Needs an assigner without traits.needs_scene.
  double switch_cost = 0.0;
};

enum class SolveStatus {
  kSolved,               // the algorithm ran to its end
  kTimeLimitReached,     // stopped by the time limit; best answer found so far
  kPreconditionFailed,   // the instance lacks what the assigner needs
  kUnsupportedObjective  // traits().Supports(objective) is false
};

const char* SolveStatusName(SolveStatus status);

// Figures an assigner reports about its own run, by name: the built-ins'
// "improving_swaps" and "passes" (local search), "nodes" (exact search,
// line-ptas) and "iterations" (lagrangian), or a plugin's own. Each is an
// integer count or a real quantity, kept in the order first set; the
// assignment JSON prints them under "stats" (docs/formats.md) and
// BriefReport() lists them.
//
//   result->stats.figures.Set("improving_swaps", swaps);  // in Assign()
//   std::optional<long long> swaps = result.stats.figures.Integer("improving_swaps");
//
// Warnings:
//  1. A name is snake_case (a-z, 0-9, _, starting with a letter) and is not
//     one of AssignerStats' typed members nor status, message or
//     num_candidates (the JSON's): setting one is a broken invariant.
//  2. A decomposable assigner's figures are summed over the components
//     (header, "Components"): report what adds up, such as counts and
//     seconds, not ratios or maxima.
class AssignerFigures {
 public:
  using Value = std::variant<long long, double>;
  struct Figure {
    std::string name;
    Value value;
  };

  // Sets figure `name` to `value`: an integer type makes it a count, a
  // floating-point type a real quantity.
  template <typename T>
  void Set(std::string_view name, T value) {
    Put(name, AsValue(value), /*add=*/false);
  }
  // Adds `value` to figure `name`, set to it when absent; the kinds must agree.
  template <typename T>
  void Add(std::string_view name, T value) {
    Put(name, AsValue(value), /*add=*/true);
  }
  // Adds every figure of `other`, as Add() does.
  void Add(const AssignerFigures& other);

  // The count `name`; absent when not set or a real quantity.
  std::optional<long long> Integer(std::string_view name) const;
  // The real quantity `name`; absent when not set or a count.
  std::optional<double> Real(std::string_view name) const;

  const std::vector<Figure>& figures() const { return figures_; }
  bool empty() const { return figures_.empty(); }

 private:
  template <typename T>
  static Value AsValue(T value) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "a figure is a number");
    if constexpr (std::is_integral_v<T>) {
      return static_cast<long long>(value);
    } else {
      return static_cast<double>(value);
    }
  }
  void Put(std::string_view name, Value value, bool add);

  std::vector<Figure> figures_;
};

// What Solve() and the assigner report beyond the answer. The typed members
// are those foa itself computes or reads (the bounds, the components, the
// warm start's figures, and the proof of optimality an exact assigner
// promises); everything specific to one algorithm is a named figure.
struct AssignerStats {
  std::optional<bool> proven_optimal;  // exact search: optimality proven
  // Proven bounds (assignment_bound.h): no packing has more than
  // upper_bound tracks; none with at least num_tracks tracks has less total
  // error than lower_bound (kMinError only).
  std::optional<long long> upper_bound;
  std::optional<double> lower_bound;
  // How far from the optimum the answer may be, relative: kMaxTracks,
  // (upper_bound - tracks) / upper_bound; kMinError, the larger of that and
  // (total_error - lower_bound) / total_error. 0 proves it optimal.
  std::optional<double> gap;
  std::optional<int> components;         // connected components of the candidates
  std::optional<int> largest_component;  // targets in the largest component
  // With a warm start: its targets whose track changed or was dropped.
  std::optional<int> reassignments;
  // With a switch cost: total_error + switch_cost x (tracks not in the warm
  // start), the objective minimized; lower_bound and gap then refer to it.
  std::optional<double> penalized_error;
  // The assigner's own figures, by name.
  AssignerFigures figures;
};

struct AssignmentResult {
  SolveStatus status = SolveStatus::kSolved;
  std::string message;  // why it stopped, for any status but kSolved

  // The chosen candidate ids, ordered by target.
  std::vector<int> track_ids;
  int num_tracks = 0;
  double total_error = 0.0;
  double max_error = 0.0;              // 0 when there is no track
  std::vector<int> untracked_targets;  // ascending
  double seconds = 0.0;                // wall time inside Solve()
  AssignerStats stats;
  // The prices proving stats.upper_bound and lower_bound; empty without.
  Certificate certificate;

  // One line: status, tracks, errors, time, stats.
  std::string BriefReport() const;
};

// The relative gap of stats.gap for an answer of `num_tracks` tracks and
// `total_error`, from its bounds; absent when a bound it needs is absent.
std::optional<double> RelativeGap(Objective objective, int num_tracks, double total_error,
                                  const CertifiedBounds& bounds);

// Prices proving bounds on `packing` for `objective` (count prices, and for
// kMinError error prices), from PriceAscent steps toward the packing's
// value until the gap is at most `gap`, the steps stall, kMaxCertifySteps
// steps of each kind are made, or `seconds` of wall time pass (the prices
// y = 0 whatever the time: O(N) even then).
inline constexpr int kMaxCertifySteps = 1000;
Certificate Certify(const CandidateSet& candidates, Objective objective,
                    std::span<const int> packing, double gap, double seconds);

// True when `ids` are distinct candidate ids whose tracks share no sensor
// and no target; otherwise the first offence in *why.
bool IsPacking(const CandidateSet& candidates, std::span<const int> ids, std::string* why);

// The targets tracked in `previous` whose pair in `current` differs, or
// that `current` leaves untracked: the reassignments the paper counts
// between time steps (4.2: 2,206 against greedy's 61,241). Both are
// packings; candidates of different steps compare by sensors and target.
int CountReassignments(std::span<const CandidateTrack> previous,
                       std::span<const CandidateTrack> current);

class Assigner {
 public:
  virtual ~Assigner() = default;

  virtual AssignerTraits traits() const = 0;

  // Checks the problem against the traits and the warm start, runs Assign(),
  // checks the answer is a packing (FOA_CHECK), and fills the figures.
  AssignmentResult Solve(const AssignmentProblem& problem) const;

 protected:
  // The algorithm: returns the chosen candidate ids (a packing), and may set
  // result->status, message and stats. Called only with a supported
  // objective, a valid warm start, and a scene when traits().needs_scene.
  virtual std::vector<int> Assign(const AssignmentProblem& problem,
                                  AssignmentResult* result) const = 0;

 private:
  // Assign() on the whole problem, checked, then the --bound certificate.
  std::vector<int> SolveWhole(const AssignmentProblem& problem, AssignmentResult* result) const;
  // SolveWhole() per connected component, on problem.num_threads threads.
  std::vector<int> SolveByComponents(const AssignmentProblem& problem,
                                     AssignmentResult* result) const;
  // One of the two, by the traits.
  std::vector<int> SolveChecked(const AssignmentProblem& problem, AssignmentResult* result) const;
};

}  // namespace foa
