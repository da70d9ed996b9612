#include "foa/plugins/exact/exact_assigner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <mutex>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "CbcModel.hpp"
#include "CbcSolver.hpp"
#include "ClpEventHandler.hpp"
#include "ClpSolve.hpp"
#include "CoinPackedMatrix.hpp"
#include "CoinPackedVector.hpp"
#include "OsiClpSolverInterface.hpp"
#include "foa/assignment_bound.h"
#include "foa/check.h"
#include "foa/plugins/greedy/greedy_assigner.h"
#include "foa/plugins/lagrangian/lagrangian_assigner.h"
#include "lagrangian/stop_at_deadline.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

constexpr char kCountNotProven[] = "time limit reached before the track count was proven optimal";
constexpr char kTotalErrorNotProven[] =
    "time limit reached: the track count is proven optimal, the total error is not";

// A maximal packing that takes the candidates by descending preference, then
// ascending error, skipping any that conflicts with one already taken; a
// packing whatever the preference. Given CBC's solution, whose entries are
// within its integrality tolerance of 0 or 1, it returns exactly that packing
// (plus any candidate still free, which only adds tracks); given the 0/1
// vector of a warm start, it completes the warm start greedily.
std::vector<int> MaximalPackingByPreference(const CandidateSet& candidates,
                                            std::span<const double> preference) {
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    if (preference[x] != preference[y]) return preference[x] > preference[y];
    const double error_x = candidates[x].error;
    const double error_y = candidates[y].error;
    return error_x != error_y ? error_x < error_y : x < y;
  });
  PackingOwners owners(candidates);
  std::vector<int> packing;
  ExtendGreedily(order, owners, &packing);
  return packing;
}

// The 0/1 vector of a packing, one entry per candidate.
std::vector<double> Indicator(int num_candidates, std::span<const int> ids) {
  std::vector<double> x(num_candidates, 0.0);
  for (int id : ids) x[id] = 1.0;
  return x;
}

double TotalError(const CandidateSet& candidates, std::span<const int> ids) {
  double total = 0.0;
  for (int id : ids) total += candidates[id].error;
  return total;
}

// The ranking both objectives share: more tracks, then less total error.
bool IsBetter(const CandidateSet& candidates, std::span<const int> x, std::span<const int> y) {
  if (x.size() != y.size()) return x.size() > y.size();
  return TotalError(candidates, x) < TotalError(candidates, y);
}

// No packing has more tracks than the targets that have a candidate, nor
// more than half the sensors that have one. A seed that reaches this bound
// needs no search for its count.
int TrivialTrackBound(const CandidateSet& candidates) {
  int targets = 0;
  for (int target = 0; target < candidates.num_targets(); ++target) {
    targets += !candidates.of_target(target).empty();
  }
  int sensors = 0;
  for (int sensor = 0; sensor < candidates.num_sensors(); ++sensor) {
    sensors += !candidates.of_sensor(sensor).empty();
  }
  return std::min(targets, sensors / 2);
}

// Loads the packing program into `solver`: one binary column per candidate
// with objective `objective`, one "<= 1" row per sensor and per target. A
// sensor or target with a single candidate needs no row: x_t <= 1 is a bound.
void LoadPackingProgram(const CandidateSet& candidates, std::span<const double> objective,
                        OsiClpSolverInterface* solver) {
  const int num_columns = candidates.size();
  // The rows one after another, built in one go (appended one at a time,
  // CoinPackedMatrix may copy all of them at each).
  std::vector<int> indices;
  std::vector<CoinBigIndex> starts = {0};
  std::vector<int> lengths;
  auto add_row = [&](std::span<const std::int32_t> ids) {
    if (ids.size() < 2) return;
    indices.insert(indices.end(), ids.begin(), ids.end());
    starts.push_back(static_cast<CoinBigIndex>(indices.size()));
    lengths.push_back(static_cast<int>(ids.size()));
  };
  for (int sensor = 0; sensor < candidates.num_sensors(); ++sensor) {
    add_row(candidates.of_sensor(sensor));
  }
  for (int target = 0; target < candidates.num_targets(); ++target) {
    add_row(candidates.of_target(target));
  }
  const std::vector<double> ones(indices.size(), 1.0);
  const CoinPackedMatrix rows(/*colordered=*/false, num_columns, static_cast<int>(lengths.size()),
                              static_cast<CoinBigIndex>(indices.size()), ones.data(),
                              indices.data(), starts.data(), lengths.data());
  const std::vector<double> column_lower(num_columns, 0.0);
  const std::vector<double> column_upper(num_columns, 1.0);
  const std::vector<double> row_lower(rows.getNumRows(), -solver->getInfinity());
  const std::vector<double> row_upper(rows.getNumRows(), 1.0);
  solver->loadProblem(rows, column_lower.data(), column_upper.data(), objective.data(),
                      row_lower.data(), row_upper.data());
  for (int column = 0; column < num_columns; ++column) solver->setInteger(column);
  // CBC's driver reads its "print nothing" from the LP solver's log level.
  solver->messageHandler()->setLogLevel(0);
  solver->getModelPtr()->setLogLevel(0);
}

// CBC's standalone driver (CbcMain1) keeps its command reader and printing
// switch in globals, so only one search may run at a time in a process. The
// wait for it counts against the caller's time limit.
std::timed_mutex& DriverMutex() {
  static std::timed_mutex mutex;
  return mutex;
}

// The solver of a model built on an OsiClpSolverInterface.
OsiClpSolverInterface* ClpSolverOf(const CbcModel& model) {
  auto* solver = dynamic_cast<OsiClpSolverInterface*>(model.solver());
  FOA_CHECK(solver != nullptr) << "CBC's model lost its Clp solver";
  return solver;
}

// The time left, in setups (the seed and the program, MinimiseWithCbcDriver),
// that a search needs to be started at all: its LP relaxation alone takes 3
// to 10 (measured on 11,000 to 293,000 candidates), and the driver finds
// nothing before it.
constexpr int kSearchRoom = 2;
// The time left, in setups, for the LP relaxation to start with Clp's idiot
// crash, which takes 5 to 14 of them: at most half the time left.
constexpr int kCrashRoom = 30;
// Building a program (Program) costs about this many times, per candidate,
// the seed's greedy pass over all of them: 3 to 6, measured on 20,000 to
// 293,000 candidates.
constexpr double kBuildPerPass = 6.0;

// The search the driver is running on this thread, for DriverStage(),
// which the driver calls with no context of ours.
//
// Every LP solve of the search stops at the deadline (StopAtDeadline,
// which the driver copies into every solver it makes): the relaxation, the
// driver's second solve of it, preprocessing's, those after each round of
// root cuts (seconds each on a few hundred thousand columns) and the
// nodes'. An LP cut short may make the driver prune a node it should not,
// so a search with one proves nothing, whatever the driver reports.
struct DriverSearch {
  Clock::time_point start{};  // of the driver
  Clock::time_point deadline;
  Clock::duration setup_time{};       // MinimiseWithCbcDriver's
  Clock::duration relaxation_time{};  // from the start to stage 1
  bool lp_stopped = false;            // an LP solve was cut short at the deadline
  // The preprocessing found no solution better than the cutoff, in time.
  bool settled_by_preprocessing = false;
};
thread_local DriverSearch driver_search;

// The driver calls this at its stages: 1 after the LP relaxation, 2 after
// preprocessing, 3 before branch and bound, 4 after it, 5 after
// postprocessing; a nonzero return makes it give up at once.
//  * At stage 1 the LP solver's defaults return, for the solves after the
//    relaxation (MinimiseWithCbcDriver).
//  * At stage 2 a model marked finished means the preprocessing found no
//    solution better than the cutoff: a proof that the search need not go
//    on (a phase 1 program with no larger packing, a phase 2 program whose
//    start is optimal; reduced-cost fixing leaves many such programs), or
//    the preprocessing ran out of time, which CBC 2.10 reports the same
//    way. Either way give up; the search counts as finished only when time
//    was left, with a margin for the driver's clock (not a proof
//    otherwise).
//  * At stage 2 give up when less time is left than the relaxation took
//    and kSearchRoom setups: branch and bound begins by setting up the cut
//    generators, which no deadline stops (half a second on a few hundred
//    thousand candidates, about two setups), then solves the preprocessed
//    relaxation from scratch, which costs about as much as the first, and
//    only then finds anything. At stage 3, past the deadline, give up too.
//    The driver then ends branch and bound early by about its
//    preprocessing's time (it takes that off its limit, though its clock
//    counts it too): left so, as room for the steps at the root that no
//    deadline stops (a cut pass, a heuristic; up to 2 s on the dense
//    instance of docs/PERFORMANCE.md).
int DriverStage(CbcModel* model, int stage) {
  constexpr int kGiveUp = 1;
  const Clock::time_point now = Clock::now();
  if (stage == 1) {
    driver_search.relaxation_time = now - driver_search.start;
    ClpSolverOf(*model)->setSolveOptions(ClpSolve());
  }
  if (stage == 2 && model->status() == 0) {
    driver_search.settled_by_preprocessing =
        driver_search.deadline == Clock::time_point::max() ||
        now + std::max<Clock::duration>(std::chrono::milliseconds(10), driver_search.setup_time) <
            driver_search.deadline;
    return kGiveUp;
  }
  const Clock::duration branch_and_bound_start =
      driver_search.relaxation_time + kSearchRoom * driver_search.setup_time;
  if (stage == 2 && now + branch_and_bound_start >= driver_search.deadline) return kGiveUp;
  if (stage == 3 && now >= driver_search.deadline) return kGiveUp;
  return 0;
}

// Programs of up to this many candidates have their LP relaxation solved
// by Clp alone before the driver is started: milliseconds (a few at 10,000
// candidates), against the driver's tenth of a second or more of
// preprocessing, probing and cut setup even on a few hundred candidates.
// Above it the relaxation costs seconds, which the driver would spend again
// on its own first solve.
constexpr int kRelaxationFirstCandidates = 20'000;

// The LP relaxation of a program: its optimum bounds every packing's value
// from below (the programs minimise), and when the solution is integral it
// is an optimum of the integer program itself.
struct Relaxation {
  double value = 0.0;
  std::vector<double> solution;  // x, one entry per candidate
  bool integral = false;         // every x within Clp's tolerance of 0 or 1
};

// Solves the LP relaxation of `program` by Clp's simplex, stopping at
// `deadline`; nullopt when it stopped or did not reach an optimum.
std::optional<Relaxation> SolveRelaxation(const OsiClpSolverInterface& program,
                                          Clock::time_point deadline) {
  OsiClpSolverInterface lp(program);
  bool stopped = false;
  if (deadline != Clock::time_point::max()) {
    const StopAtDeadline stop_at_deadline(deadline, &stopped);
    lp.getModelPtr()->passInEventHandler(&stop_at_deadline);  // cloned
  }
  lp.initialSolve();
  if (stopped || !lp.isProvenOptimal()) return std::nullopt;
  // Clp's primal tolerance is 1e-7.
  constexpr double kIntegral = 1e-6;
  Relaxation relaxation;
  relaxation.value = lp.getObjValue();
  relaxation.solution.assign(lp.getColSolution(), lp.getColSolution() + lp.getNumCols());
  relaxation.integral = std::all_of(relaxation.solution.begin(), relaxation.solution.end(),
                                    [](double x) { return x < kIntegral || x > 1 - kIntegral; });
  return relaxation;
}

// The candidates a phase searches: all of them without prices, otherwise
// those that `fixing` keeps (reduced-cost fixing, assignment_bound.h).
template <typename Fixing>
std::vector<int> KeptCandidates(const CandidateSet& candidates, std::span<const double> prices,
                                Fixing fixing) {
  if (!prices.empty()) return fixing();
  std::vector<int> all(candidates.size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

// A phase's integer program (LoadPackingProgram) over some of the
// candidates, `ids` ascending: its column i is candidate ids[i], with the
// objective coefficient cost(candidate).
class Program {
 public:
  template <typename Cost>
  Program(const CandidateSet& whole, std::vector<int> ids, Cost cost)
      : whole_(whole), ids_(std::move(ids)) {
    const Clock::time_point start = Clock::now();
    std::vector<CandidateTrack> tracks;
    std::vector<double> objective;
    tracks.reserve(ids_.size());
    objective.reserve(ids_.size());
    for (int id : ids_) {
      tracks.push_back(whole[id]);
      objective.push_back(cost(whole[id]));
    }
    if (!ids_.empty()) {
      LoadPackingProgram(CandidateSet(whole.num_sensors(), whole.num_targets(), std::move(tracks)),
                         objective, &solver_);
    }
    setup_time_ = Clock::now() - start;
  }

  bool empty() const { return ids_.empty(); }
  long long size() const { return static_cast<long long>(ids_.size()); }
  // Small enough for its relaxation to go first (kRelaxationFirstCandidates).
  bool relaxation_first() const {
    return static_cast<int>(ids_.size()) <= kRelaxationFirstCandidates;
  }
  const OsiClpSolverInterface& solver() const { return solver_; }
  // What building it took: a measure of the driver's steps that no deadline
  // stops (MinimiseWithCbcDriver).
  Clock::duration setup_time() const { return setup_time_; }

  // Adds the row sum x_t = count.
  void FixCount(int count) {
    std::vector<int> columns(ids_.size());
    std::iota(columns.begin(), columns.end(), 0);
    solver_.addRow(CoinPackedVector(static_cast<int>(columns.size()), columns.data(), 1.0), count,
                   count);
  }
  // The packing a solution of the program rounds to
  // (MaximalPackingByPreference over the whole set, so any candidate left
  // free is added), in the whole set's ids.
  std::vector<int> Rounded(std::span<const double> solution) const {
    std::vector<double> preference(whole_.size(), 0.0);
    for (std::size_t column = 0; column < ids_.size(); ++column) {
      preference[ids_[column]] = solution[column];
    }
    return MaximalPackingByPreference(whole_, preference);
  }
  // A MIP start: the 0/1 vector of `packing`, whose candidates are columns.
  std::vector<double> StartOf(std::span<const int> packing) const {
    std::vector<double> x(ids_.size(), 0.0);
    for (int id : packing) {
      const auto column = std::lower_bound(ids_.begin(), ids_.end(), id);
      FOA_CHECK(column != ids_.end() && *column == id)
          << "candidate " << id << " not in the program";
      x[column - ids_.begin()] = 1.0;
    }
    return x;
  }

 private:
  const CandidateSet& whole_;
  std::vector<int> ids_;
  OsiClpSolverInterface solver_;
  Clock::duration setup_time_{};
};

struct SearchOutcome {
  // CBC's best solution, empty when it found none (none better than the
  // start when the search finished).
  std::vector<double> solution;
  bool finished = false;  // the search ran to its end: `solution` is optimal
  long long nodes = 0;
};

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Minimises the program loaded in `solver` with CBC's standalone driver, the
// code behind the `cbc` program: integer preprocessing (CglPreProcess: probing,
// clique merging, fixing), the cut generators and their management (clique
// cuts matter most here: three candidates that pairwise share a sensor or a
// target hold at most one track even when no single row contains all three),
// the primal heuristics (feasibility pump, RINS, greedy, diving...) and
// strong branching with pseudo-costs, all at the program's default settings.
//
// The search accepts only solutions better than `cutoff`, and a new
// incumbent must beat the last by `cutoff_increment`. When `start` is not
// empty it is a feasible 0/1 vector the search starts from (a MIP start,
// which the driver maps through its preprocessing). It stops at `deadline`:
// its LP solves stop there themselves, and the driver's own limit, which it
// checks between preprocessing passes, root cut passes, heuristics and
// nodes, is what is left when it starts. `setup_time` is what the caller's
// passes over the candidates took (the seed and the program), a measure of
// the steps of the driver that no deadline stops; with too little time left
// the driver is not started. No output.
SearchOutcome MinimiseWithCbcDriver(const OsiClpSolverInterface& solver,
                                    std::span<const double> start, double cutoff,
                                    double cutoff_increment, Clock::time_point deadline,
                                    Clock::duration setup_time) {
  SearchOutcome outcome;
  std::unique_lock lock(DriverMutex(), std::defer_lock);
  if (deadline == Clock::time_point::max()) {
    lock.lock();
  } else if (!lock.try_lock_until(deadline)) {
    return outcome;
  }
  const bool limited = deadline != Clock::time_point::max();
  if (limited && deadline - Clock::now() < kSearchRoom * setup_time) return outcome;

  CbcModel model(solver);  // works on its own copy of the solver
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  if (!start.empty()) {
    std::vector<std::pair<std::string, double>> mip_start;
    mip_start.reserve(start.size());
    for (std::size_t column = 0; column < start.size(); ++column) {
      mip_start.emplace_back(model.solver()->getColName(static_cast<int>(column)), start[column]);
    }
    model.setMIPStart(mip_start);
  }
  // The driver looks at its time limit only between its steps, and on tens
  // of thousands of degenerate columns an LP solve can take seconds: the LP
  // solver stops at the deadline itself.
  driver_search = {.deadline = deadline, .setup_time = setup_time};
  if (limited) {
    const StopAtDeadline stop_at_deadline(deadline, &driver_search.lp_stopped);
    ClpSolverOf(model)->getModelPtr()->passInEventHandler(&stop_at_deadline);  // cloned
  }
  // Clp starts the LP relaxation of programs of many more columns than rows
  // with its idiot crash, which no deadline stops (1.55 s on 293,000
  // candidates). Unless the time left is ample, the relaxation goes without
  // it: 3 to 6 times faster here, to the same optimum by another path, which
  // makes the search faster on some programs, slower on others.
  if (limited && deadline - Clock::now() < kCrashRoom * setup_time) {
    ClpSolve no_idiot;
    no_idiot.setSpecialOption(1, 5);  // primal start-up: Clp's choice, less the idiot
    ClpSolverOf(model)->setSolveOptions(no_idiot);
  }

  CbcSolverUsefulData settings;
  CbcMain0(model, settings);
  settings.noPrinting_ = true;
  settings.useSignalHandler_ = false;  // leave SIGINT to the application
  // The `cbc` program's command line, minus the file: its defaults for
  // everything not set here.
  std::vector<std::string> arguments = {"foa"};
  auto set = [&arguments](const char* option, std::string value) {
    arguments.insert(arguments.end(), {option, std::move(value)});
  };
  set("-log", "0");             // no driver messages
  set("-slog", "0");            // no LP solver messages
  set("-timeMode", "elapsed");  // wall time, not CPU time
  set("-ratioGap", "0");        // prove the optimum: no relative gap allowed
  set("-allowableGap", "0");    // nor an absolute one
  // The dual simplex's bound on the slacks' infinite bounds: the value the
  // driver picks itself for programs whose activities all lie within 1 of a
  // bound, as ours do. Given, it spares the driver the extra solve of the
  // relaxation it makes to pick it (seconds on the dense instance of
  // docs/PERFORMANCE.md).
  set("-dualBound", "1.0001e8");
  set("-increment", Number(cutoff_increment));
  set("-cutoff", Number(cutoff));
  // The driver's clock starts at "-solve": the time left after the copies
  // above.
  if (limited) {
    const double seconds = std::chrono::duration<double>(deadline - Clock::now()).count();
    set("-seconds", Number(std::max(0.0, seconds)));
  }
  arguments.insert(arguments.end(), {"-solve", "-quit"});
  std::vector<const char*> argv;
  for (const std::string& argument : arguments) argv.push_back(argument.c_str());
  driver_search.start = Clock::now();
  const int given_up =
      CbcMain1(static_cast<int>(argv.size()), argv.data(), model, DriverStage, settings);

  // Status 0: the search finished, with an optimum or with none better than
  // the cutoff (so also when the preprocessing settled it in time); 1
  // (stopped on time) or 2 (abandoned) otherwise.
  outcome.finished =
      ((given_up == 0 && model.status() == 0) || driver_search.settled_by_preprocessing) &&
      !driver_search.lp_stopped;
  outcome.nodes = model.getNodeCount();
  const double* best = model.bestSolution();
  if (best != nullptr && model.getMinimizationObjValue() < cutoff) {
    outcome.solution.assign(best, best + model.getNumCols());
  }
  return outcome;
}

}  // namespace

AssignerTraits ExactAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.supports_min_error = true;
  traits.exact = true;
  traits.decomposable = true;  // one CBC search per connected component
  traits.max_tracks_ratio = 1.0;
  traits.min_error_ratio = 1.0;
  traits.summary =
      "integer program (CBC): most tracks, then least total error, proven optimal; exponential "
      "worst case (3-set packing is NP-hard, paper 3.5)";
  return traits;
}

std::vector<int> ExactAssigner::Assign(const AssignmentProblem& problem,
                                       AssignmentResult* result) const {
  const CandidateSet& candidates = problem.candidates;
  result->stats.figures.Set("nodes", 0);
  result->stats.figures.Set("count_program_candidates", 0);
  result->stats.figures.Set("error_program_candidates", 0);
  if (candidates.empty()) {
    result->stats.proven_optimal = true;
    return {};
  }
  const auto start_time = Clock::now();
  const double limit = problem.time_limit_seconds;
  const Clock::time_point deadline = std::isfinite(limit)
                                         ? start_time + std::chrono::duration_cast<Clock::duration>(
                                                            std::chrono::duration<double>(limit))
                                         : Clock::time_point::max();
  const int num_candidates = candidates.size();
  auto stop = [&](std::vector<int> packing, const char* message) {
    result->status = SolveStatus::kTimeLimitReached;
    result->message = message;
    result->stats.proven_optimal = false;
    return packing;
  };
  auto proven = [&](std::vector<int> packing) {
    result->stats.proven_optimal = true;
    return packing;
  };

  // The seed: the better of the warm start completed greedily and the
  // Lagrangian assigner's answer grown from it (whose count is at least
  // 2-local's), with the prices of its certificate. Every answer, even after
  // an early stop, is at least as good.
  std::vector<int> seed =
      MaximalPackingByPreference(candidates, Indicator(num_candidates, problem.initial));
  const std::chrono::duration<double> pass_time = Clock::now() - start_time;
  // A program is built only with time to build it and kSearchRoom times
  // that left: the driver would not start on it otherwise (a large part of
  // a second on a few hundred thousand candidates, which no deadline stops).
  auto time_to_search = [&](std::size_t columns) {
    if (deadline == Clock::time_point::max()) return true;
    const auto build = kBuildPerPass * pass_time * (static_cast<double>(columns) / num_candidates);
    return Clock::now() + std::chrono::duration_cast<Clock::duration>((1 + kSearchRoom) * build) <
           deadline;
  };
  Certificate certificate;
  {
    const double seconds_left =
        limit - std::chrono::duration<double>(Clock::now() - start_time).count();
    AssignmentResult lagrangian =
        LagrangianAssigner().Solve({.candidates = candidates,
                                    .objective = Objective::kMinError,
                                    .initial = problem.initial,
                                    .time_limit_seconds = seconds_left / 2});
    if (IsBetter(candidates, lagrangian.track_ids, seed)) seed = std::move(lagrangian.track_ids);
    certificate = std::move(lagrangian.certificate);
  }
  // Its prices prove bounds on every packing, so they are the answer's
  // certificate too (the error's under kMinError only, as the objective's
  // bounds are): a stopped search proves at least what the seed did.
  result->certificate.count_prices = certificate.count_prices;
  if (problem.objective == Objective::kMinError) {
    result->certificate.error_prices = certificate.error_prices;
  }

  // Both objectives share the optimum (most tracks, then least total error),
  // so problem.objective does not change the programs.
  std::vector<int> packing = seed;
  // A seed at the trivial bound or the certificate's count bound needs no
  // phase 1; with every error zero all maximum packings tie, and phase 2 is
  // not needed either.
  long long most = TrivialTrackBound(candidates);
  if (!certificate.count_prices.empty()) {
    most = std::min(most,
                    *EvaluateCertificate(candidates, {.count_prices = certificate.count_prices}, 0)
                         .upper_bound);
  }
  bool count_proven = static_cast<long long>(seed.size()) >= most;
  double max_error = 0.0;
  for (const CandidateTrack& track : candidates.tracks()) {
    max_error = std::max(max_error, track.error);
  }
  if (count_proven && max_error == 0.0) return proven(packing);

  // Phase 1: minimise -sum x_t. Only packings with more tracks than the seed
  // are of interest: the cutoff -|seed| - 1/2 says so, and a search that
  // finds none proves the seed's count optimal. The program holds only the
  // candidates the count prices leave for such packings (reduced-cost
  // fixing, assignment_bound.h); with none left, none exists. The seed is
  // not given as a MIP start: with an incumbent the driver skips its
  // feasibility pump, which is what finds the larger packings here
  // (measured: 3-8 times slower with the start).
  if (!count_proven) {
    const int goal = static_cast<int>(seed.size()) + 1;
    std::vector<int> kept = KeptCandidates(candidates, certificate.count_prices, [&] {
      return CandidatesReachingCount(candidates, certificate.count_prices, goal);
    });
    if (!time_to_search(kept.size())) return stop(packing, kCountNotProven);
    Program program(candidates, std::move(kept), [](const CandidateTrack&) { return -1.0; });
    result->stats.figures.Set("count_program_candidates", program.size());
    // Its relaxation first when small: -sum x bounds the count of its
    // packings, hence of every packing with more tracks than the seed, and
    // the packing its solution rounds to (the candidates by descending x,
    // each that conflicts with none taken) often reaches it.
    count_proven = program.empty();
    if (!count_proven && program.relaxation_first()) {
      if (const std::optional<Relaxation> lp = SolveRelaxation(program.solver(), deadline)) {
        const std::vector<int> rounded = program.Rounded(lp->solution);
        if (IsBetter(candidates, rounded, packing)) packing = rounded;
        count_proven = static_cast<double>(packing.size()) >= std::floor(-lp->value + 1e-6);
      }
    }
    if (!count_proven) {
      const double seed_value = -static_cast<double>(seed.size());
      const SearchOutcome most_tracks =
          MinimiseWithCbcDriver(program.solver(), /*start=*/{}, seed_value - 0.5, 1.0 - 1e-6,
                                deadline, program.setup_time());
      result->stats.figures.Set("nodes", most_tracks.nodes);
      if (!most_tracks.solution.empty()) {
        const std::vector<int> found = program.Rounded(most_tracks.solution);
        if (IsBetter(candidates, found, packing)) packing = found;
      }
      if (!most_tracks.finished) {
        // A packing found at the bound has the most tracks all the same.
        const bool at_bound = static_cast<long long>(packing.size()) >= most;
        return stop(packing, at_bound ? kTotalErrorNotProven : kCountNotProven);
      }
    }
  }

  // Phase 2: fix the count, minimise the total error, over the candidates
  // the error prices leave for packings of that count within the best
  // packing's error (reduced-cost fixing), the best packing's own included.
  // Errors are divided by the largest so the LP sees coefficients in [0, 1].
  if (max_error == 0.0) return proven(packing);
  const int count = static_cast<int>(packing.size());
  std::vector<int> kept = KeptCandidates(candidates, certificate.error_prices, [&] {
    return CandidatesWithinError(candidates, certificate.error_prices, count,
                                 TotalError(candidates, packing));
  });
  {
    std::vector<int> own = packing;
    std::sort(own.begin(), own.end());
    std::vector<int> both;
    std::set_union(kept.begin(), kept.end(), own.begin(), own.end(), std::back_inserter(both));
    kept = std::move(both);
  }
  if (!time_to_search(kept.size())) return stop(packing, kTotalErrorNotProven);
  Program program(candidates, std::move(kept),
                  [max_error](const CandidateTrack& track) { return track.error / max_error; });
  program.FixCount(count);
  result->stats.figures.Set("error_program_candidates", program.size());
  // The start is admitted; a better packing must then lower the total error
  // by at least 1e-9 of the largest error: far below any difference that
  // matters.
  double packing_value = TotalError(candidates, packing) / max_error;
  // The relaxation first again: an integral optimum is the least error, and
  // a packing within 1e-9 of the LP's optimum is proven as CBC would prove
  // it (its cutoff increment below).
  if (program.relaxation_first()) {
    if (const std::optional<Relaxation> lp = SolveRelaxation(program.solver(), deadline)) {
      const std::vector<int> rounded = program.Rounded(lp->solution);
      if (IsBetter(candidates, rounded, packing)) packing = rounded;
      packing_value = TotalError(candidates, packing) / max_error;
      if (lp->integral || packing_value <= lp->value + 1e-9 * std::max(1.0, packing_value)) {
        return proven(packing);
      }
    }
  }
  const SearchOutcome least_error = MinimiseWithCbcDriver(
      program.solver(), program.StartOf(packing),
      packing_value + 1e-9 * std::max(1.0, packing_value), 1e-9, deadline, program.setup_time());
  result->stats.figures.Add("nodes", least_error.nodes);
  if (!least_error.solution.empty()) {
    const std::vector<int> found = program.Rounded(least_error.solution);
    if (IsBetter(candidates, found, packing)) packing = found;
  }
  if (!least_error.finished) return stop(packing, kTotalErrorNotProven);
  return proven(packing);
}

}  // namespace foa::plugins
