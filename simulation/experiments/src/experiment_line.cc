// The cameras-on-a-line experiment (line_experiment.h): its scenario reader
// and its run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/filters/triangulation.h"
#include "foa/io/text_file.h"
#include "foa/simulation/common_random_numbers.h"
#include "foa/simulation/line_experiment.h"
#include "internal/experiment_rules.h"
#include "internal/experiment_scenario.h"
#include "internal/yaml_reader.h"

namespace foa::simulation {
namespace {

using internal::kMaxLength;
using internal::YamlReader;

// The exact optimum of step 0 (branch and bound) grows fast with the size:
// 32 cameras and 16 targets take about a second.
constexpr long long kMaxCameras = 32;

// The triangulations of one step, shared by the strategies: a target
// measured by the same pair gives the same two bearings in every strategy
// (common random numbers: the noise is keyed by step, camera and target),
// so it is triangulated once. A handful of entries a step: a linear search.
class StepFixes {
 public:
  StepFixes(const Scene& scene, const CommonRandomNumbers& noise, double sigma)
      : scene_(scene), noise_(noise), sigma_(sigma) {}

  void Start(int step) {
    step_ = step;
    entries_.clear();
  }

  // The triangulated position of `target` (truly at `truth`) by `pair`, or
  // nullopt when the triangulation is degenerate (status not ok).
  std::optional<Vec2> Fix(int target, const SensorPair& pair, const Vec2& truth) {
    for (const Entry& entry : entries_) {
      if (entry.target == target && entry.pair == pair) return entry.position;
    }
    const Sensor& a = scene_.sensors[pair.sensor_a];
    const Sensor& b = scene_.sensors[pair.sensor_b];
    const filters::TriangulationResult fix = filters::Triangulate(
        a, Bearing(pair.sensor_a, target, truth), b, Bearing(pair.sensor_b, target, truth));
    entries_.push_back({target, pair, fix.ok() ? std::optional<Vec2>(fix.position) : std::nullopt});
    return entries_.back().position;
  }

 private:
  struct Entry {
    int target;
    SensorPair pair;
    std::optional<Vec2> position;
  };

  // The true bearing from the camera to the target plus its noise, rad.
  double Bearing(int camera, int target, const Vec2& truth) const {
    const Vec2 d = truth - scene_.sensors[camera].position;
    return std::atan2(d.y(), d.x()) + sigma_ * noise_.Normal(step_, camera, target);
  }

  const Scene& scene_;
  const CommonRandomNumbers& noise_;
  double sigma_;
  int step_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace

bool LineScenario::IsValid(std::string* why) const {
  const auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  const int cameras = static_cast<int>(camera_x.size());
  if (steps < 1 || steps > kMaxExperimentSteps) return fail("steps out of range");
  if (cameras < 2 || cameras > kMaxCameras) {
    return fail("need 2 to " + std::to_string(kMaxCameras) + " cameras");
  }
  std::vector<double> sorted = camera_x;
  std::sort(sorted.begin(), sorted.end());
  if (!std::all_of(sorted.begin(), sorted.end(), [](double x) { return std::isfinite(x); }) ||
      std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    return fail("camera positions must be finite and distinct");
  }
  if (num_targets < 1 || num_targets > cameras / 2) {
    return fail("num_targets must be in [1, cameras / 2]");
  }
  if (!(bearing_sigma_deg >= 0) || !std::isfinite(bearing_sigma_deg)) {
    return fail("bearing_sigma_deg must be finite and >= 0");
  }
  const Region region = Region::Box(region_min, region_max);
  std::string region_why;
  if (!region.IsValid(&region_why)) return fail("region: " + region_why);
  if (!(region_min.y() > 0)) return fail("the region must lie in front: min y > 0");
  if (!(step_sigma >= 0) || !std::isfinite(step_sigma)) return fail("step_sigma must be >= 0");
  if (!starts.empty() && static_cast<int>(starts.size()) != num_targets) {
    return fail("starts must hold num_targets points");
  }
  for (const Vec2& start : starts) {
    if (!region.Contains(start)) return fail("a start outside the region");
  }
  return true;
}

bool LineScenario::operator==(const LineScenario& other) const {
  return steps == other.steps && seed == other.seed && camera_x == other.camera_x &&
         bearing_sigma_deg == other.bearing_sigma_deg && num_targets == other.num_targets &&
         region_min == other.region_min && region_max == other.region_max &&
         step_sigma == other.step_sigma && starts == other.starts && greedy == other.greedy;
}

LineScenario ParseLineScenario(const std::string& text, const std::string& source) {
  const YamlReader root = YamlReader::Parse(text, source);
  root.RejectUnknownKeys({"steps", "seed", "cameras", "targets", "greedy"});
  LineScenario scenario;
  scenario.source = source;
  if (std::optional<YamlReader> steps = root.Find("steps")) {
    scenario.steps = internal::ReadSteps(*steps);
  }
  if (std::optional<YamlReader> seed = root.Find("seed")) scenario.seed = seed->Seed();

  std::optional<YamlReader> camera_list;
  if (std::optional<YamlReader> cameras = root.Find("cameras")) {
    cameras->RejectUnknownKeys({"x", "sigma_deg"});
    if ((camera_list = cameras->Find("x"))) {
      const std::vector<YamlReader> elements = camera_list->Elements();
      if (elements.size() < 2 || static_cast<long long>(elements.size()) > kMaxCameras) {
        camera_list->Fail("must list 2 to " + std::to_string(kMaxCameras) +
                          " camera positions, got " + std::to_string(elements.size()));
      }
      scenario.camera_x.clear();
      for (const YamlReader& element : elements) {
        const double x = element.Number(-kMaxLength, kMaxLength);
        if (std::find(scenario.camera_x.begin(), scenario.camera_x.end(), x) !=
            scenario.camera_x.end()) {
          element.Fail("a second camera at the same position");
        }
        scenario.camera_x.push_back(x);
      }
    }
    if (std::optional<YamlReader> sigma = cameras->Find("sigma_deg")) {
      scenario.bearing_sigma_deg = sigma->Number(0, 90);
    }
  }
  const int max_targets = static_cast<int>(scenario.camera_x.size()) / 2;

  std::optional<YamlReader> count;
  if (std::optional<YamlReader> targets = root.Find("targets")) {
    targets->RejectUnknownKeys({"count", "region", "step_sigma", "start"});
    if ((count = targets->Find("count"))) {
      scenario.num_targets = static_cast<int>(count->Integer(1, max_targets));
    }
    if (std::optional<YamlReader> region = targets->Find("region")) {
      region->RejectUnknownKeys({"min", "max"});
      const YamlReader min = region->Child("min");
      scenario.region_min = min.Point();
      scenario.region_max = region->Child("max").Point();
      if (!(scenario.region_min.array() < scenario.region_max.array()).all()) {
        region->Fail("min must be below max on both axes");
      }
      if (!(scenario.region_min.y() > 0)) {
        min.Fail("must lie in front of the cameras (y > 0), the paper's clearance");
      }
    }
    if (std::optional<YamlReader> step = targets->Find("step_sigma")) {
      scenario.step_sigma = step->Number(0, kMaxLength);
    }
    if (std::optional<YamlReader> start = targets->Find("start")) {
      // Without `count` the list sets it.
      const int listed = count ? scenario.num_targets : static_cast<int>(start->Elements().size());
      if (!count && (listed < 1 || listed > max_targets)) {
        start->Fail("must list 1 to " + std::to_string(max_targets) +
                    " points (two cameras a target), got " + std::to_string(listed));
      }
      scenario.num_targets = listed;
      scenario.starts = internal::ReadStarts(*start, listed,
                                             Region::Box(scenario.region_min, scenario.region_max));
    }
  }
  if (camera_list && scenario.num_targets > max_targets) {
    // The default count and a short camera list.
    camera_list->Fail("must list at least " + std::to_string(2 * scenario.num_targets) +
                      " cameras, two a target (targets.count " +
                      std::to_string(scenario.num_targets) + ")");
  }
  if (std::optional<YamlReader> greedy = root.Find("greedy")) {
    scenario.greedy = greedy->Choice({"line-greedy", "greedy"}) == "greedy"
                          ? LineScenario::Greedy::kGreedy
                          : LineScenario::Greedy::kLineGreedy;
  }
  return scenario;
}

LineScenario LoadLineScenario(const std::string& path, std::int64_t max_input_bytes) {
  return ParseLineScenario(io::ReadTextFile(path, max_input_bytes), path);
}

Scene LineScene(const LineScenario& scenario) {
  Scene scene;
  for (double x : scenario.camera_x) {
    Sensor camera = Sensor::Bearing({x, 0.0});
    camera.heading = kPi / 2;
    camera.field_of_view = kPi;
    // Exact bearings (0, or degrees too few to be a radian in a double)
    // keep the declared 1 degree (line_experiment.h, warning 2).
    if (Radians(scenario.bearing_sigma_deg) > 0) camera.sigma = Radians(scenario.bearing_sigma_deg);
    scene.sensors.push_back(camera);
  }
  return scene;
}

ExperimentResult RunLineExperiment(const LineScenario& scenario, const ProgressCallback& progress,
                                   const StrategyChoice& choice) {
  std::string why;
  FOA_CHECK(scenario.IsValid(&why)) << why;
  const auto start_time = std::chrono::steady_clock::now();
  const Scene scene = LineScene(scenario);
  const Region region = Region::Box(scenario.region_min, scenario.region_max);
  const int steps = scenario.steps;
  const int targets = scenario.num_targets;

  ExperimentResult result;
  result.experiment = "line";
  result.scenario = scenario.source;
  result.steps = steps;
  result.seed = scenario.seed;
  result.num_targets = targets;
  TrajectoryOptions motion;
  motion.region = region;
  motion.motion = TruthMotion::kRandomWalk;
  motion.step_sigma = scenario.step_sigma;
  result.truth = GenerateTrajectories(
      motion, internal::MakeStarts(scenario.starts, targets, region, 0.0, scenario.seed), steps - 1,
      scenario.seed);

  // Each strategy's estimates; step 0 is assigned on the true starts.
  std::vector<TargetBelief> start(targets);
  for (int target = 0; target < targets; ++target) {
    start[target].mean = result.truth.position(0, target);
  }
  const internal::Registries registries = internal::RegistriesOf(choice);
  const std::unique_ptr<ErrorMetric> metric = registries.metrics.Create("stereo-z-over-b");
  const auto reassign = [&](const char* assigner) {
    return internal::MakeReassignRule(scene, *metric, registries.assigners.Create(assigner));
  };
  const internal::OwnStrategy own[] = {
      {"static",
       [&] {
         return internal::MakeStaticRule(
             internal::AssignPairs(*registries.assigners.Create("exact"), scene, start, *metric));
       }},
      {"greedy",
       [&] {
         return reassign(scenario.greedy == LineScenario::Greedy::kLineGreedy ? "line-greedy"
                                                                              : "greedy");
       }},
      {"line-2approx", [&] { return reassign("line-2approx"); }},
  };
  std::vector<internal::Strategy> strategies = internal::MakeStrategies(
      choice, own, {.scene = scene, .metric = *metric, .start = start, .first = {}}, steps,
      targets);
  std::vector<std::vector<TargetBelief>> estimates(strategies.size(), start);

  const CommonRandomNumbers noise(scenario.seed);
  StepFixes fixes(scene, noise, Radians(scenario.bearing_sigma_deg));
  ProgressMeter meter(progress, steps);
  for (int step = 0; step < steps; ++step) {
    fixes.Start(step);
    for (std::size_t s = 0; s < strategies.size(); ++s) {
      std::vector<TargetBelief>& beliefs = estimates[s];
      const std::vector<SensorPair> pairs = strategies[s].rule->Choose(step, beliefs);
      StrategyOutcome& outcome = strategies[s].outcome;
      for (int target = 0; target < targets; ++target) {
        TargetStep& record = outcome.records[static_cast<std::size_t>(step) * targets + target];
        const Vec2& truth = result.truth.position(step, target);
        record.assigned_on = beliefs[target].mean;
        record.pair = pairs[target];
        const std::optional<Vec2> fix =
            record.pair.tracked() ? fixes.Fix(target, record.pair, truth) : std::nullopt;
        // A degenerate triangulation (or no pair) keeps the previous estimate.
        if (fix) beliefs[target].mean = *fix;
        record.fallback = !fix.has_value();
        record.estimate = beliefs[target].mean;
        record.squared_error = (record.estimate - truth).squaredNorm();
      }
    }
    meter.Advance();
  }
  meter.Finish();
  internal::FinishRun(&strategies, start_time, &result);
  return result;
}

}  // namespace foa::simulation
