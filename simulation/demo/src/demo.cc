#include "foa/simulation/demo.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "foa/assigner.h"
#include "foa/attention_planner.h"
#include "foa/check.h"
#include "foa/error_metric.h"
#include "foa/filters/filter_bank.h"
#include "foa/filters/measurement.h"
#include "foa/input_error.h"
#include "foa/plugins/builtins.h"
#include "foa/simulation/common_random_numbers.h"
#include "foa/simulation/trajectory.h"
#include "demo_checks.h"

namespace foa::simulation {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The filters' seeds are derived from the run's seed under this salt, apart
// from the truth's and the noise's streams (which are keyed by the seed).
constexpr std::uint64_t kFilterSalt = 0x66696c7465727321ULL;  // "filters!"

constexpr std::string_view kGreedy = "greedy";
constexpr std::string_view kTwoLocal = "2-local";

// The particle filters of the scenario, seeded from the run's `seed`.
filters::FilterOptions ParticleFilters(const DemoScenario& scenario, std::uint64_t seed) {
  filters::FilterOptions filter;
  filter.type = filters::FilterType::kParticle;
  filter.particle.num_particles = scenario.particles_per_target;
  filter.particle.resampling = scenario.resampling;
  // Every world's bank gets the same seed, so target k's filter draws the
  // same stream in every world: common random numbers.
  filter.particle.seed = seed ^ kFilterSalt;
  filter.initial_speed_sigma = scenario.initial_sigma;
  if (scenario.motion.motion == TruthMotion::kRandomWalk) {
    // The truth steps step_sigma per axis: a diffusion of step_sigma^2 / dt.
    filter.motion = filters::MotionType::kRandomWalk;
    filter.process_noise =
        scenario.motion.step_sigma * scenario.motion.step_sigma / scenario.motion.dt;
  } else {
    filter.motion = filters::MotionType::kConstantVelocity;
    filter.process_noise = scenario.motion.acceleration_noise;
  }
  return filter;
}

// Where a world records its steps for the replay: the recorder and the
// world's index in it.
struct ReplaySlot {
  ReplayRecorder* recorder = nullptr;  // null: no replay
  int strategy = 0;
};

// One strategy's world: a particle filter per target, and the step of the
// paper's 3.5.1 loop. It reads the truth and the noise, shared by every
// world, and owns everything else. The planner's builder threads also step
// its filters.
class World {
 public:
  World(const DemoScenario& scenario, const Trajectories& truth, const CommonRandomNumbers& noise,
        std::uint64_t seed, const AttentionPlanner::Options& planning,
        const MetricRegistry& metrics, const AssignerRegistry& assigners,
        std::string strategy_source, std::string strategy_location, ReplaySlot replay)
      : scenario_(scenario),
        truth_(truth),
        noise_(noise),
        planner_(planning, metrics, assigners),
        strategy_source_(std::move(strategy_source)),
        strategy_location_(std::move(strategy_location)),
        bank_(ParticleFilters(scenario, seed), planning.builder.num_threads),
        measurements_(scenario.targets.size()),
        replay_(replay) {
    for (const TargetStart& target : scenario.targets) {
      TargetBelief prior;
      prior.mean = target.position;
      prior.covariance = scenario.initial_sigma * scenario.initial_sigma * Mat2::Identity();
      bank_.Add(prior);
    }
  }

  int num_targets() const { return static_cast<int>(scenario_.targets.size()); }
  double squared_error() const { return squared_error_; }
  DemoSnapshot TakeSnapshot() { return std::move(snapshot_); }

  // Step `step` >= 1 of the loop; the snapshot is kept when `keep_snapshot`.
  DemoStepRecord Step(int step, bool keep_snapshot) {
    const Scene& scene = scenario_.scene;
    DemoStepRecord record;
    record.step = step;

    // 1. The bank predicts every filter to this step; the beliefs are what
    //    the metric reads.
    Clock::time_point start = Clock::now();
    bank_.Predict(scenario_.motion.dt);
    bank_.WriteBeliefs(beliefs_);
    const std::vector<TargetBelief>& beliefs = beliefs_;
    record.seconds.filter = SecondsSince(start);

    // 2-3. The plan: the valid tracks (pairs that see the estimate, error
    //      <= delta_0), greedy on them, then the strategy from greedy's
    //      tracks (Table 4 starts from Table 3).
    Plan(step, scene, beliefs);
    const AttentionPlanner::Summary& plan = plan_;
    const AssignmentResult& assignment = plan.assignment;
    if (assignment.status == SolveStatus::kPreconditionFailed) {
      throw InputError(strategy_source_, strategy_location_, assignment.message);
    }
    FOA_CHECK(assignment.status == SolveStatus::kSolved)
        << SolveStatusName(assignment.status) << ": " << assignment.message;
    record.seconds.metric = plan.metric_seconds;
    // With several builder threads the metric's seconds are summed over them.
    record.seconds.build = std::max(
        0.0, plan.build_seconds - plan.metric_seconds / planner_.options().builder.num_threads);
    record.seconds.assign = plan.assign_seconds;
    record.candidates = plan.num_candidates;
    record.greedy_tracks = plan.warm_start_tracks;
    record.valid_tracks = assignment.num_tracks;
    record.total_error = assignment.total_error;
    record.reassignments = CountReassignments(previous_tracks_, plan.tracks);
    previous_tracks_ = plan.tracks;

    // 4. Each assigned sensor that truly sees its target measures it: its
    //    model h of the truth (a camera's bearing atan2, a range sensor's
    //    distance; filters/measurement.h) + sigma * noise.
    start = Clock::now();
    for (std::vector<filters::Measurement>& measurements : measurements_) measurements.clear();
    for (const CandidateTrack& track : plan.tracks) {
      const Vec2& truth = truth_.position(step, track.target);
      for (int sensor : {track.sensor_a, track.sensor_b}) {
        if (!scene.Sees(sensor, truth)) continue;  // occluded or out of view in truth
        const Sensor& observer = scene.sensors[sensor];
        filters::Measurement measurement = filters::Measurement::FromSensor(observer, 0.0);
        measurement.value = filters::PredictScalar(measurement, truth) +
                            observer.sigma * noise_.Normal(step, sensor, track.target);
        measurements_[track.target].push_back(measurement);
      }
    }

    // 5. The bank updates every filter with its measurements (none: it
    //    keeps predicting). The error needs the mean only; the whole belief
    //    is kept for the snapshot alone: the posteriors are written over
    //    this step's beliefs, whose storage the bank refills in place (on a
    //    city's worth of particles fresh memory costs more than the
    //    writing), and moved out.
    const std::vector<filters::UpdateReport> reports = bank_.Update(measurements_);
    double squared_error = 0.0;
    if (keep_snapshot) {
      snapshot_ = {};
      bank_.WriteBeliefs(beliefs_);
    }
    for (int k = 0; k < num_targets(); ++k) {
      if (reports[k].num_fused > 0) ++record.tracked_targets;
      if (reports[k].weight_collapse) ++record.weight_collapses;
      const Vec2& truth = truth_.position(step, k);
      const Vec2 estimate = keep_snapshot ? beliefs_[k].mean : bank_.filter(k).PositionMean();
      squared_error += (estimate - truth).squaredNorm();
      if (keep_snapshot) snapshot_.true_positions.push_back(truth);
    }
    if (keep_snapshot) snapshot_.beliefs = std::move(beliefs_);
    record.seconds.filter += SecondsSince(start);
    FOA_CHECK(std::isfinite(squared_error))
        << "step " << step << ": an estimate is not finite (squared error " << squared_error << ")";
    squared_error_ += squared_error;
    record.rmse = num_targets() > 0 ? std::sqrt(squared_error / num_targets()) : 0.0;
    if (replay_.recorder != nullptr) Record(plan, reports, record.rmse);
    if (keep_snapshot) {
      snapshot_.step = step;
      for (const CandidateTrack& track : plan.tracks) {
        snapshot_.tracks.push_back({track.sensor_a, track.sensor_b, track.target});
      }
    }
    return record;
  }

 private:
  // The planner's step, into plan_. A scene past the builder's limits (a
  // target seen by so many sensors that its pairs would not fit) is the
  // scenario file's error: it is reported against that file.
  void Plan(int step, const Scene& scene, const std::vector<TargetBelief>& beliefs) {
    try {
      planner_.Plan(scene, beliefs, &plan_);
    } catch (const InputError& error) {
      if (error.source() != "scene") throw;
      throw InputError(scenario_.source, error.location(),
                       "step " + std::to_string(step) + ": " + error.message());
    }
  }

  // The step for the replay: the planner's candidates, the posteriors (the
  // estimates, and each filter's particles, copied one at a time) and which
  // targets fused a measurement.
  void Record(const AttentionPlanner::Summary& plan, std::span<const filters::UpdateReport> reports,
              double rmse) {
    std::vector<Vec2> estimates;
    std::vector<std::uint8_t> measured;
    for (int k = 0; k < num_targets(); ++k) {
      estimates.push_back(bank_.filter(k).PositionMean());
      measured.push_back(reports[k].num_fused > 0 ? 1 : 0);
    }
    replay_.recorder->AddStep(
        replay_.strategy,
        {.estimates = estimates,
         .particles = [this](int k) { return bank_.filter(k).belief().particles; },
         .tracks = plan.tracks,
         .candidates = &plan.candidates,
         .measured = measured,
         .rmse = rmse});
  }

  const DemoScenario& scenario_;
  const Trajectories& truth_;
  const CommonRandomNumbers& noise_;
  AttentionPlanner planner_;
  std::string strategy_source_;    // "<file>:<line>" of the strategy, for errors
  std::string strategy_location_;  // "/strategies/<i>", for errors
  filters::FilterBank bank_;
  std::vector<std::vector<filters::Measurement>> measurements_;
  std::vector<TargetBelief> beliefs_;            // the step's, kept so their storage is reused
  AttentionPlanner::Summary plan_;               // the step's plan, likewise
  std::vector<CandidateTrack> previous_tracks_;  // the last step's assignment
  double squared_error_ = 0.0;
  DemoSnapshot snapshot_;
  ReplaySlot replay_;
};

}  // namespace

bool DemoOptions::IsValid(std::string* why) const {
  const auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (steps && *steps < 1) return fail("steps: must be >= 1, got " + std::to_string(*steps));
  if (num_threads < 1 || num_threads > kMaxThreads) {
    return fail("num_threads: must be in [1, " + std::to_string(kMaxThreads) + "], got " +
                std::to_string(num_threads));
  }
  return true;
}

DemoTiming& DemoTiming::operator+=(const DemoTiming& other) {
  filter += other.filter;
  metric += other.metric;
  build += other.build;
  assign += other.assign;
  return *this;
}

double DemoStrategySummary::assign_seconds_per_step() const {
  return steps > 0 ? seconds.assign / steps : 0.0;
}

const DemoStrategySummary* DemoResult::Find(const std::string& name) const {
  for (const DemoStrategySummary& summary : strategies) {
    if (summary.name == name) return &summary;
  }
  return nullptr;
}

namespace {

std::optional<double> PercentAbove(double value, double reference) {
  if (!(reference > 0)) return std::nullopt;
  return 100.0 * (value - reference) / reference;
}

}  // namespace

std::optional<double> DemoResult::ImprovementPercent() const {
  const DemoStrategySummary* greedy = Find(std::string(kGreedy));
  const DemoStrategySummary* two_local = Find(std::string(kTwoLocal));
  if (greedy == nullptr || two_local == nullptr) return std::nullopt;
  return PercentAbove(two_local->mean_valid_tracks, greedy->mean_valid_tracks);
}

std::optional<double> DemoResult::PairedImprovementPercent() const {
  const DemoStrategySummary* two_local = Find(std::string(kTwoLocal));
  if (two_local == nullptr || Find(std::string(kGreedy)) == nullptr) return std::nullopt;
  return PercentAbove(two_local->mean_valid_tracks, two_local->mean_greedy_tracks);
}

namespace {

DemoStrategySummary Summarise(std::string name, std::span<const DemoStepRecord> records,
                              int num_targets, double squared_error) {
  DemoStrategySummary summary;
  summary.name = std::move(name);
  summary.steps = static_cast<int>(records.size());
  for (const DemoStepRecord& record : records) {
    summary.mean_valid_tracks += record.valid_tracks;
    summary.mean_greedy_tracks += record.greedy_tracks;
    summary.mean_candidates += record.candidates;
    summary.untracked_target_steps += num_targets - record.tracked_targets;
    summary.weight_collapses += record.weight_collapses;
    summary.reassignments += record.reassignments;
    summary.seconds += record.seconds;
  }
  const double steps = std::max<double>(1.0, static_cast<double>(records.size()));
  summary.mean_valid_tracks /= steps;
  summary.mean_greedy_tracks /= steps;
  summary.mean_candidates /= steps;
  const double target_steps = steps * num_targets;
  summary.rmse = target_steps > 0 ? std::sqrt(squared_error / target_steps) : 0.0;
  FOA_CHECK(std::isfinite(summary.rmse)) << summary.name << ": rmse " << summary.rmse;
  return summary;
}

// What the replay of a run shares over its steps (its result's fields set
// so far).
ReplaySetup DemoReplaySetup(const DemoResult& result, const std::vector<std::string>& strategies,
                            const std::string& metric) {
  std::ostringstream title;
  title << "foa demo '" << result.scenario_name << "': " << result.scene.num_sensors()
        << " cameras, " << result.num_targets << " targets, " << result.steps << " steps, seed "
        << result.seed;
  return {.kind = "demo",
          .title = title.str(),
          .scene = result.scene,
          .region = result.region,
          .strategies = strategies,
          .steps = result.steps,
          .first_step = 1,
          .num_targets = result.num_targets,
          .candidates = true,
          .metric = metric,
          .threshold = result.threshold,
          .seed = result.seed};
}

}  // namespace

DemoResult RunDemo(const DemoScenario& scenario, const DemoOptions& options) {
  const Clock::time_point start = Clock::now();
  std::string why;
  if (!options.IsValid(&why)) throw InputError("demo options", "", why);
  ValidateScenario(scenario);
  const MetricRegistry& metrics = options.metrics ? *options.metrics : plugins::Builtins().metrics;
  const AssignerRegistry& assigners =
      options.assigners ? *options.assigners : plugins::Builtins().assigners;
  const std::string metric = CheckNames(scenario, options, metrics, assigners);
  if (options.replay) CheckReplay(scenario, *options.replay);
  CheckMemory(scenario, options, options.steps.value_or(scenario.steps));

  DemoResult result;
  result.scenario_name = scenario.name;
  result.steps = options.steps.value_or(scenario.steps);
  result.seed = options.seed.value_or(scenario.seed);
  result.metric = metric;
  result.threshold = scenario.threshold;
  result.particles_per_target = scenario.particles_per_target;
  result.num_targets = static_cast<int>(scenario.targets.size());
  result.scene = scenario.scene;
  result.region = scenario.motion.region;

  // Chance shared by every world: the truth and the measurement noise.
  const Trajectories truth =
      GenerateTrajectories(scenario.motion, scenario.targets, result.steps, result.seed);
  const CommonRandomNumbers noise(result.seed);

  const int num_worlds = static_cast<int>(scenario.strategies.size());
  std::optional<ReplayRecorder> replay;
  if (options.replay) {
    replay.emplace(DemoReplaySetup(result, scenario.strategies, metric), *options.replay);
    std::vector<Vec2> positions(result.num_targets);
    for (int step = 1; step <= replay->recorded_steps(); ++step) {
      for (int k = 0; k < result.num_targets; ++k) positions[k] = truth.position(step, k);
      replay->AddTruth(positions);
    }
  }
  const int lanes = std::min(options.num_threads, num_worlds);
  const int builder_threads = std::max(1, options.num_threads / lanes);
  const auto make_world = [&](int s) {
    AttentionPlanner::Options planning;
    planning.metric = metric;
    planning.assigner = scenario.strategies[s];
    planning.builder.threshold = scenario.threshold;
    planning.builder.num_threads = builder_threads;
    return std::make_unique<World>(scenario, truth, noise, result.seed, planning, metrics,
                                   assigners, StrategySource(scenario, s),
                                   "/strategies/" + std::to_string(s),
                                   ReplaySlot{replay ? &*replay : nullptr, s});
  };

  // Lane l builds and runs worlds l, l + lanes, ...; lane 0 on this thread.
  // A world is built by its lane, so the lanes fill their filters' memory
  // side by side. Every lane counts its steps, so the progress moves as
  // long as any world runs. A failure stops every lane at its next step.
  std::vector<std::unique_ptr<World>> worlds(num_worlds);
  std::vector<std::vector<DemoStepRecord>> records(num_worlds);
  for (std::vector<DemoStepRecord>& list : records) list.reserve(result.steps);
  ProgressMeter progress(options.progress, static_cast<long long>(result.steps) * num_worlds);
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::vector<double> building_seconds(lanes, 0.0);  // each lane's, on its worlds
  const auto run_lane = [&](int lane) {
    try {
      for (int s = lane; s < num_worlds && !stop; s += lanes) {
        const Clock::time_point building = Clock::now();
        worlds[s] = make_world(s);
        building_seconds[lane] += SecondsSince(building);
        const bool last_world = s == num_worlds - 1;
        for (int step = 1; step <= result.steps && !stop; ++step) {
          records[s].push_back(worlds[s]->Step(step, last_world && step == result.steps));
          progress.Advance();
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  const Clock::time_point lanes_start = Clock::now();
  {
    std::vector<std::jthread> others;
    for (int lane = 1; lane < lanes; ++lane) others.emplace_back(run_lane, lane);
    run_lane(0);
  }
  if (failure) std::rethrow_exception(failure);
  result.loop_seconds = SecondsSince(lanes_start) -
                        *std::max_element(building_seconds.begin(), building_seconds.end());
  progress.Finish();

  for (int s = 0; s < num_worlds; ++s) {
    result.strategies.push_back(Summarise(scenario.strategies[s], records[s], result.num_targets,
                                          worlds[s]->squared_error()));
  }
  result.records.reserve(static_cast<std::size_t>(result.steps) * num_worlds);
  for (int step = 0; step < result.steps; ++step) {
    for (int s = 0; s < num_worlds; ++s) {
      DemoStepRecord record = records[s][step];
      record.strategy = s;
      result.records.push_back(record);
    }
  }
  result.snapshot = worlds.back()->TakeSnapshot();
  result.snapshot.strategy = scenario.strategies.back();
  worlds.clear();  // the particles go before the replay is encoded
  if (replay) result.replay = replay->Encode();
  result.wall_seconds = SecondsSince(start);
  return result;
}

}  // namespace foa::simulation
