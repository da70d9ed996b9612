#include "foa/assigner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <sstream>
#include <type_traits>

#include "foa/candidate_components.h"
#include "foa/check.h"
#include "foa/parallel.h"

namespace foa {

const char* ObjectiveName(Objective objective) {
  return objective == Objective::kMaxTracks ? "max-tracks" : "min-error";
}

std::optional<Objective> ParseObjective(std::string_view name) {
  if (name == "max-tracks") return Objective::kMaxTracks;
  if (name == "min-error") return Objective::kMinError;
  return std::nullopt;
}

const char* SolveStatusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kTimeLimitReached:
      return "time-limit-reached";
    case SolveStatus::kPreconditionFailed:
      return "precondition-failed";
    case SolveStatus::kUnsupportedObjective:
      return "unsupported-objective";
  }
  return "unknown";
}

namespace {

// The names a figure may not take: AssignerStats' typed members, and the
// members the assignment JSON's "stats" always has.
constexpr std::array<std::string_view, 11> kTakenFigureNames = {
    "status", "message",    "num_candidates",    "proven_optimal", "upper_bound",    "lower_bound",
    "gap",    "components", "largest_component", "reassignments",  "penalized_error"};

bool IsSnakeCase(std::string_view name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// The value of figure `name` when it is a T.
template <typename T>
std::optional<T> FindFigure(const std::vector<AssignerFigures::Figure>& figures,
                            std::string_view name) {
  for (const AssignerFigures::Figure& figure : figures) {
    if (figure.name == name) {
      const T* value = std::get_if<T>(&figure.value);
      return value != nullptr ? std::optional<T>(*value) : std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

void AssignerFigures::Put(std::string_view name, Value value, bool add) {
  FOA_CHECK(IsSnakeCase(name)) << "figure name '" << name << "' is not snake_case";
  FOA_CHECK(std::find(kTakenFigureNames.begin(), kTakenFigureNames.end(), name) ==
            kTakenFigureNames.end())
      << "figure name '" << name << "' is taken by a member of the stats";
  auto figure = std::find_if(figures_.begin(), figures_.end(),
                             [name](const Figure& entry) { return entry.name == name; });
  if (figure == figures_.end()) {
    figures_.push_back({std::string(name), value});
  } else if (!add) {
    figure->value = value;
  } else {
    FOA_CHECK(figure->value.index() == value.index())
        << "figure '" << name << "' adds a count and a real quantity";
    std::visit([&value](auto& sum) { sum += std::get<std::decay_t<decltype(sum)>>(value); },
               figure->value);
  }
}

void AssignerFigures::Add(const AssignerFigures& other) {
  for (const Figure& figure : other.figures_) Put(figure.name, figure.value, /*add=*/true);
}

std::optional<long long> AssignerFigures::Integer(std::string_view name) const {
  return FindFigure<long long>(figures_, name);
}

std::optional<double> AssignerFigures::Real(std::string_view name) const {
  return FindFigure<double>(figures_, name);
}

std::string AssignmentResult::BriefReport() const {
  std::ostringstream out;
  out << SolveStatusName(status) << ": " << num_tracks << " tracks, total error " << total_error
      << ", max error " << max_error << ", " << untracked_targets.size() << " untracked, "
      << seconds << " s";
  if (stats.proven_optimal) out << (*stats.proven_optimal ? ", proven optimal" : ", not proven");
  if (stats.gap) out << ", gap " << *stats.gap;
  for (const AssignerFigures::Figure& figure : stats.figures.figures()) {
    out << ", " << figure.name << " ";
    std::visit([&out](auto value) { out << value; }, figure.value);
  }
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

bool IsPacking(const CandidateSet& candidates, std::span<const int> ids, std::string* why) {
  std::vector<int> sensor_owner(candidates.num_sensors(), -1);
  std::vector<int> target_owner(candidates.num_targets(), -1);
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const int id = ids[i];
    if (id < 0 || id >= candidates.size()) {
      return fail("entry " + std::to_string(i) + " is not a candidate");
    }
    const CandidateTrack& track = candidates[id];
    for (int* owner : {&sensor_owner[track.sensor_a], &sensor_owner[track.sensor_b],
                       &target_owner[track.target]}) {
      if (*owner != -1) {
        return fail("entry " + std::to_string(i) + " conflicts with entry " +
                    std::to_string(*owner));
      }
      *owner = static_cast<int>(i);
    }
  }
  return true;
}

std::optional<double> RelativeGap(Objective objective, int num_tracks, double total_error,
                                  const CertifiedBounds& bounds) {
  if (!bounds.upper_bound) return std::nullopt;
  const long long most = *bounds.upper_bound;
  const double count_gap =
      most > 0 ? static_cast<double>(std::max<long long>(0, most - num_tracks)) / most : 0.0;
  if (objective == Objective::kMaxTracks) return count_gap;
  if (!bounds.lower_bound) return std::nullopt;
  const double error_gap =
      total_error > 0 ? std::max(0.0, total_error - *bounds.lower_bound) / total_error : 0.0;
  return std::max(count_gap, error_gap);
}

Certificate Certify(const CandidateSet& candidates, Objective objective,
                    std::span<const int> packing, double gap, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  auto go_on = [&](const PriceAscent& ascent) {
    return ascent.iterations() < kMaxCertifySteps &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
               seconds;
  };
  const int num_tracks = static_cast<int>(packing.size());
  double total_error = 0.0;
  for (int id : packing) total_error += candidates[id].error;
  Certificate certificate;
  PriceAscent count(candidates, PriceAscent::Bound::kTrackCount, num_tracks);
  // The count bound is an integer: done once its floor is the answer's count.
  auto count_gap = [&] {
    const double most = std::floor(count.best_value() + 1e-9);
    return most > 0 ? (most - num_tracks) / most : 0.0;
  };
  while (count_gap() > gap && go_on(count) && count.Step(num_tracks)) {
  }
  certificate.count_prices = count.best_prices();
  if (objective == Objective::kMinError) {
    PriceAscent error(candidates, PriceAscent::Bound::kTotalError, num_tracks);
    auto error_gap = [&] {
      return total_error > 0 ? (total_error - error.best_value()) / total_error : 0.0;
    };
    while (error_gap() > gap && go_on(error) && error.Step(total_error)) {
    }
    certificate.error_prices = error.best_prices();
  }
  return certificate;
}

int CountReassignments(std::span<const CandidateTrack> previous,
                       std::span<const CandidateTrack> current) {
  int num_targets = 0;
  for (const CandidateTrack& track : previous)
    num_targets = std::max(num_targets, track.target + 1);
  std::vector<const CandidateTrack*> now(num_targets, nullptr);
  for (const CandidateTrack& track : current) {
    if (track.target < num_targets) now[track.target] = &track;
  }
  auto pair_of = [](const CandidateTrack& track) {
    return std::minmax(track.sensor_a, track.sensor_b);
  };
  int reassignments = 0;
  for (const CandidateTrack& track : previous) {
    const CandidateTrack* next = now[track.target];
    if (next == nullptr || pair_of(*next) != pair_of(track)) ++reassignments;
  }
  return reassignments;
}

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A --bound certificate stops at this gap: far below what any answer here
// reaches, so in practice the steps stop by stalling or the time limit.
constexpr double kBoundGap = 1e-6;

// The candidates with `switch_cost` added to the error of every one outside
// `initial` (assigner.h, "Stable reassignment"); the ids are the same.
CandidateSet WithSwitchCost(const CandidateSet& candidates, std::span<const int> initial,
                            double switch_cost) {
  std::vector<CandidateTrack> tracks(candidates.tracks().begin(), candidates.tracks().end());
  std::vector<bool> kept(tracks.size(), false);
  for (int id : initial) kept[id] = true;
  for (std::size_t id = 0; id < tracks.size(); ++id) {
    if (!kept[id]) tracks[id].error = std::min(tracks[id].error + switch_cost, kMaxTrackError);
  }
  return CandidateSet(candidates.num_sensors(), candidates.num_targets(), std::move(tracks));
}

}  // namespace

std::vector<int> Assigner::SolveWhole(const AssignmentProblem& problem,
                                      AssignmentResult* result) const {
  const auto start = Clock::now();
  std::vector<int> ids = Assign(problem, result);
  std::string why;
  FOA_CHECK(IsPacking(problem.candidates, ids, &why))
      << "the assigner returned a non-packing: " << why;
  Certificate& certificate = result->certificate;
  const bool needs_error_prices = problem.objective == Objective::kMinError;
  if (problem.bound && (certificate.count_prices.empty() ||
                        (needs_error_prices && certificate.error_prices.empty()))) {
    Certificate proof = Certify(problem.candidates, problem.objective, ids, kBoundGap,
                                problem.time_limit_seconds - SecondsSince(start));
    if (certificate.count_prices.empty()) certificate.count_prices = std::move(proof.count_prices);
    if (certificate.error_prices.empty()) certificate.error_prices = std::move(proof.error_prices);
  }
  return ids;
}

std::vector<int> Assigner::SolveByComponents(const AssignmentProblem& problem,
                                             AssignmentResult* result) const {
  const auto start = Clock::now();
  const CandidateSet& candidates = problem.candidates;
  // The labels first: one component needs no copy of the candidates (on
  // millions of them the copy and its release cost a second), and gets the
  // time the labelling left.
  std::vector<int> target_label;
  const int count = LabelComponents(candidates, nullptr, &target_label);
  std::vector<int> targets_in(count, 0);
  for (int label : target_label) {
    if (label >= 0) ++targets_in[label];
  }
  result->stats.components = count;
  result->stats.largest_component =
      count > 0 ? *std::max_element(targets_in.begin(), targets_in.end()) : 0;
  if (count <= 1) {
    AssignmentProblem whole = problem;
    whole.time_limit_seconds -= SecondsSince(start);
    return SolveWhole(whole, result);
  }
  std::vector<CandidateComponent> parts = SplitIntoComponents(candidates);

  // The warm start, split: local ids of each part.
  std::vector<int> part_of(candidates.size()), local_id(candidates.size());
  for (int p = 0; p < static_cast<int>(parts.size()); ++p) {
    for (int local = 0; local < static_cast<int>(parts[p].candidate_ids.size()); ++local) {
      part_of[parts[p].candidate_ids[local]] = p;
      local_id[parts[p].candidate_ids[local]] = local;
    }
  }
  std::vector<std::vector<int>> initial(parts.size());
  for (int id : problem.initial) initial[part_of[id]].push_back(local_id[id]);

  // Largest parts first, so that threads end together; each part's time
  // share is its fraction of the candidates not yet started.
  std::vector<int> order(parts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&parts](int x, int y) {
    return parts[x].candidates.size() > parts[y].candidates.size();
  });
  std::vector<AssignmentResult> part_results(parts.size());
  std::vector<std::vector<int>> part_ids(parts.size());
  std::vector<std::exception_ptr> failures(parts.size());
  std::mutex claim;
  long long unstarted = candidates.size();
  ParallelFor(static_cast<int>(order.size()), problem.num_threads, [&](int i) {
    const int p = order[i];
    double share;
    {
      std::lock_guard<std::mutex> lock(claim);
      const double remaining = problem.time_limit_seconds - SecondsSince(start);
      share = remaining * parts[p].candidates.size() / static_cast<double>(unstarted);
      unstarted -= parts[p].candidates.size();
    }
    try {
      AssignmentProblem part{.candidates = parts[p].candidates,
                             .objective = problem.objective,
                             .initial = std::move(initial[p]),
                             .time_limit_seconds = std::isnan(share) ? 0.0 : share,
                             .bound = problem.bound};
      part_ids[p] = SolveWhole(part, &part_results[p]);
    } catch (...) {
      failures[p] = std::current_exception();
    }
  });
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }

  // Join in part order, so the answer is the same for any thread count.
  std::vector<int> ids;
  AssignerStats& stats = result->stats;
  bool count_priced = true, error_priced = true;
  std::vector<double> count_prices(candidates.num_sensors(), 0.0);
  std::vector<double> error_prices(candidates.num_sensors(), 0.0);
  for (int p = 0; p < static_cast<int>(parts.size()); ++p) {
    const CandidateComponent& part = parts[p];
    const AssignmentResult& part_result = part_results[p];
    for (int local : part_ids[p]) ids.push_back(part.candidate_ids[local]);
    if (part_result.status != SolveStatus::kSolved && result->status == SolveStatus::kSolved) {
      result->status = part_result.status;
      result->message = part_result.message;
    }
    const AssignerStats& part_stats = part_result.stats;
    stats.figures.Add(part_stats.figures);
    if (part_stats.proven_optimal) {
      stats.proven_optimal = stats.proven_optimal.value_or(true) && *part_stats.proven_optimal;
    }
    const Certificate& proof = part_result.certificate;
    count_priced = count_priced && !proof.count_prices.empty();
    error_priced = error_priced && !proof.error_prices.empty();
    for (int local = 0; local < static_cast<int>(part.sensors.size()); ++local) {
      if (count_priced) count_prices[part.sensors[local]] = proof.count_prices[local];
      if (error_priced) error_prices[part.sensors[local]] = proof.error_prices[local];
    }
  }
  if (count_priced) result->certificate.count_prices = std::move(count_prices);
  if (error_priced) result->certificate.error_prices = std::move(error_prices);
  return ids;
}

std::vector<int> Assigner::SolveChecked(const AssignmentProblem& problem,
                                        AssignmentResult* result) const {
  return traits().decomposable ? SolveByComponents(problem, result) : SolveWhole(problem, result);
}

AssignmentResult Assigner::Solve(const AssignmentProblem& problem) const {
  const auto start = Clock::now();
  AssignmentResult result;
  const AssignerTraits capabilities = traits();
  std::string why;
  FOA_CHECK(problem.num_threads >= 1) << "num_threads " << problem.num_threads;
  FOA_CHECK(problem.switch_cost >= 0 && problem.switch_cost <= kMaxTrackError)
      << "switch_cost " << problem.switch_cost;
  const CandidateSet& candidates = problem.candidates;
  // The errors the assigner minimizes: the candidates', or with a switch
  // cost the penalized ones.
  std::optional<CandidateSet> penalized;
  bool assigned = false;
  if (!capabilities.Supports(problem.objective)) {
    result.status = SolveStatus::kUnsupportedObjective;
    result.message =
        std::string("objective ") + ObjectiveName(problem.objective) + " is not supported";
  } else if (capabilities.needs_scene && problem.scene == nullptr) {
    result.status = SolveStatus::kPreconditionFailed;
    result.message = "needs the scene: give the instance in scene form";
  } else if (!IsPacking(problem.candidates, problem.initial, &why)) {
    result.status = SolveStatus::kPreconditionFailed;
    result.message = "the initial assignment is not a packing: " + why;
  } else if (problem.switch_cost > 0 && capabilities.needs_scene) {
    result.status = SolveStatus::kPreconditionFailed;
    result.message = "a switch cost needs an assigner that reads the candidates' errors";
  } else if (problem.switch_cost > 0 && !problem.initial.empty()) {
    penalized = WithSwitchCost(candidates, problem.initial, problem.switch_cost);
    const AssignmentProblem stable{.candidates = *penalized,
                                   .objective = problem.objective,
                                   .scene = problem.scene,
                                   .beliefs = problem.beliefs,
                                   .initial = problem.initial,
                                   .time_limit_seconds = problem.time_limit_seconds,
                                   .bound = problem.bound,
                                   .num_threads = problem.num_threads};
    result.track_ids = SolveChecked(stable, &result);
    assigned = true;
  } else {
    result.track_ids = SolveChecked(problem, &result);
    assigned = true;
  }
  const CandidateSet& scored = penalized ? *penalized : candidates;

  std::sort(result.track_ids.begin(), result.track_ids.end(),
            [&candidates](int x, int y) { return candidates[x].target < candidates[y].target; });
  std::vector<bool> tracked(candidates.num_targets(), false);
  for (int id : result.track_ids) {
    const CandidateTrack& track = candidates[id];
    tracked[track.target] = true;
    result.total_error += track.error;
    result.max_error = std::max(result.max_error, track.error);
  }
  result.num_tracks = static_cast<int>(result.track_ids.size());
  for (int target = 0; target < candidates.num_targets(); ++target) {
    if (!tracked[target]) result.untracked_targets.push_back(target);
  }
  if (assigned && !problem.initial.empty()) {
    std::vector<CandidateTrack> before, after;
    for (int id : problem.initial) before.push_back(candidates[id]);
    for (int id : result.track_ids) after.push_back(candidates[id]);
    result.stats.reassignments = CountReassignments(before, after);
  }
  double minimized_error = result.total_error;
  if (penalized) {
    minimized_error = 0.0;
    for (int id : result.track_ids) minimized_error += scored[id].error;
    result.stats.penalized_error = minimized_error;
  }
  if (!result.certificate.count_prices.empty() || !result.certificate.error_prices.empty()) {
    const CertifiedBounds bounds =
        EvaluateCertificate(scored, result.certificate, result.num_tracks);
    result.stats.upper_bound = bounds.upper_bound;
    result.stats.lower_bound = bounds.lower_bound;
    result.stats.gap = RelativeGap(problem.objective, result.num_tracks, minimized_error, bounds);
  }
  result.seconds = SecondsSince(start);
  return result;
}

}  // namespace foa
