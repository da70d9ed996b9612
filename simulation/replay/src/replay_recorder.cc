// The replay recorder (replay_recorder.h): the columns of docs/replay.md,
// filled step by step, and their container.
#include "foa/simulation/replay_recorder.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <utility>
#include <variant>

#include "foa/check.h"
#include "foa/simulation/chart_style.h"
#include "foa/simulation/scene_snapshot.h"
#include "foa/simulation/scene_view.h"

namespace foa::simulation {
namespace {

constexpr char kMagic[4] = {'F', 'O', 'A', 'R'};
constexpr std::uint64_t kAbsentPosition = 65535;  // a non-finite position
constexpr double kPositionSteps = 65534.0;        // 0 .. 65534 span the box
constexpr int kAbsentParticle = -128;             // an unused or non-finite particle slot
constexpr double kParticleSteps = 127.0;          // offsets in -127 .. 127

// A little-endian column of one element type of docs/replay.md.
class Column {
 public:
  Column() = default;
  Column(const char* type, int width) : type_(type), width_(width) {}

  const char* type() const { return type_; }
  std::size_t size() const { return bytes_.size() / width_; }
  // Room for `count` values: what a run records grows without copies, and
  // the room it leaves untouched takes no memory (its pages are never
  // written).
  void Reserve(long long count) { bytes_.reserve(static_cast<std::size_t>(count) * width_); }
  const std::string& bytes() const { return bytes_; }

  // The low width bytes of `bits`, least significant first.
  void Append(std::uint64_t bits) {
    for (int i = 0; i < width_; ++i) bytes_.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
  }
  void AppendFloat(double value) {
    Append(std::bit_cast<std::uint32_t>(static_cast<float>(value)));
  }

 private:
  const char* type_ = "u8";
  int width_ = 1;
  std::string bytes_;
};

Column U8() { return Column("u8", 1); }
Column I8() { return Column("i8", 1); }
Column U16() { return Column("u16", 2); }
Column U32() { return Column("u32", 4); }
Column F32() { return Column("f32", 4); }

// Sensor indices take the narrowest type whose largest value, kept for "no
// sensor", exceeds every index.
Column IndexColumn(int num_sensors) {
  if (num_sensors < 0xff) return U8();
  if (num_sensors < 0xffff) return U16();
  return U32();
}
int IndexWidth(int num_sensors) { return num_sensors < 0xff ? 1 : num_sensors < 0xffff ? 2 : 4; }
std::uint64_t NoSensor(int num_sensors) {
  return (std::uint64_t{1} << (8 * IndexWidth(num_sensors))) - 1;
}

std::string Hex(const Rgb& colour) {
  const auto channel = [](double value) {
    return static_cast<int>(std::lround(std::clamp(value, 0.0, 1.0) * 255));
  };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", channel(colour.r), channel(colour.g),
                channel(colour.b));
  return text;
}

nlohmann::ordered_json Point(const Vec2& p) { return {p.x(), p.y()}; }

nlohmann::ordered_json OccluderJson(const Occluder& occluder) {
  if (const auto* segment = std::get_if<Segment>(&occluder)) {
    return {{"segment", {Point(segment->from), Point(segment->to)}}};
  }
  if (const auto* disc = std::get_if<Disc>(&occluder)) {
    return {{"disc", {{"center", Point(disc->center)}, {"radius", disc->radius}}}};
  }
  nlohmann::ordered_json vertices = nlohmann::ordered_json::array();
  for (const Vec2& vertex : std::get<Polygon>(occluder).vertices) vertices.push_back(Point(vertex));
  return {{"polygon", vertices}};
}

nlohmann::ordered_json RegionJson(const Region& region) {
  if (region.shape == Region::Shape::kBox) {
    return {{"box", {{"min", Point(region.min)}, {"max", Point(region.max)}}}};
  }
  return {{"disc", {{"center", Point(region.center)}, {"radius", region.radius}}}};
}

// A finite number, or null (JSON has no infinity).
nlohmann::ordered_json FiniteOrNull(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

}  // namespace

struct ReplayRecorder::Columns {
  // One strategy's columns, appended step by step.
  struct Strategy {
    int steps = 0;  // AddStep() calls so far, dropped steps included
    Column estimate = U16(), pair_a, pair_b, pair_error = F32(), status = U8(), rmse = F32(),
           particle_scale = F32(), particles = I8(), candidate_count = U32(), candidate_kept = U8(),
           candidate_a, candidate_b, candidate_error = F32();
    std::vector<CandidateTrack> first_tracks;  // of the first step, for the initial view
  };

  Vec2 scene_low = Vec2::Zero();  // B, the whole scene's box
  Vec2 scene_high = Vec2::Zero();
  Vec2 box_low = Vec2::Zero();  // the quantisation box
  Vec2 box_high = Vec2::Zero();
  int truth_steps = 0;
  Column truth = U16();
  std::vector<Vec2> first_truth;
  std::vector<Strategy> strategies;

  // q in 0 .. 65534 along `axis` of B, clamped; 65535 for a non-finite p.
  std::uint64_t Quantise(const Vec2& p, int axis) const {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return kAbsentPosition;
    const double span = box_high[axis] - box_low[axis];
    const double t = span > 0 ? (p[axis] - box_low[axis]) / span : 0.0;
    return static_cast<std::uint64_t>(std::lround(std::clamp(t, 0.0, 1.0) * kPositionSteps));
  }
  void AppendPosition(Column* column, const Vec2& p) const {
    column->Append(Quantise(p, 0));
    column->Append(Quantise(p, 1));
  }
};

bool ReplayOptions::IsValid(std::string* why) const {
  const auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (particles_per_target < 0 || particles_per_target > 100'000) {
    return fail("particles_per_target: must be in [0, 100000], got " +
                std::to_string(particles_per_target));
  }
  if (candidates_per_target < 0 || candidates_per_target > 255) {
    return fail("candidates_per_target: must be in [0, 255], got " +
                std::to_string(candidates_per_target));
  }
  if (max_bytes < 1) return fail("max_bytes: must be >= 1, got " + std::to_string(max_bytes));
  return true;
}

long long ReplayRecorder::BytesPerStep(int num_sensors, int num_targets, int num_strategies,
                                       const ReplayOptions& options) {
  const long long index = IndexWidth(num_sensors);
  // estimate, pair_a and pair_b, pair_error, status; particle_scale and the
  // particles; candidate_count, candidate_kept and the candidates kept.
  const long long per_target =
      4 + 2 * index + 4 + 1 +
      (options.particles_per_target > 0 ? 4 + 2LL * options.particles_per_target : 0) + 4 + 1 +
      options.candidates_per_target * (2 * index + 4);
  return 4LL * num_targets + num_strategies * (4 + per_target * num_targets);
}

ReplayRecorder::ReplayRecorder(ReplaySetup setup, ReplayOptions options)
    : setup_(std::move(setup)), options_(options), columns_(std::make_unique<Columns>()) {
  std::string why;
  FOA_CHECK(options_.IsValid(&why)) << why;
  FOA_CHECK(setup_.steps >= 1 && setup_.num_targets >= 0 && !setup_.strategies.empty())
      << "a replay needs steps, targets and strategies";
  const long long step_bytes = BytesPerStep(setup_.scene.num_sensors(), setup_.num_targets,
                                            static_cast<int>(setup_.strategies.size()), options_);
  FOA_CHECK(step_bytes <= options_.max_bytes)
      << "a step takes " << step_bytes << " bytes, more than max_bytes " << options_.max_bytes;
  recorded_steps_ =
      static_cast<int>(std::min<long long>(setup_.steps, options_.max_bytes / step_bytes));

  Columns& columns = *columns_;
  // B, the whole scene's box of the scene picture (scene_view.h), and the
  // quantisation box: B widened by its larger side on every side, so that
  // estimates that stray from the scene keep their place.
  const SceneView whole = ChooseSceneView(setup_.scene, setup_.region, {}, {});
  columns.scene_low = whole.scene_low;
  columns.scene_high = whole.scene_high;
  const double side = (whole.scene_high - whole.scene_low).maxCoeff();
  columns.box_low = whole.scene_low - Vec2::Constant(side);
  columns.box_high = whole.scene_high + Vec2::Constant(side);
  const int num_sensors = setup_.scene.num_sensors();
  const long long target_steps = static_cast<long long>(recorded_steps_) * setup_.num_targets;
  columns.truth.Reserve(2 * target_steps);
  columns.strategies.resize(setup_.strategies.size());
  for (Columns::Strategy& strategy : columns.strategies) {
    strategy.pair_a = strategy.pair_b = strategy.candidate_a = strategy.candidate_b =
        IndexColumn(num_sensors);
    strategy.estimate.Reserve(2 * target_steps);
    for (Column* column :
         {&strategy.pair_a, &strategy.pair_b, &strategy.pair_error, &strategy.status,
          &strategy.particle_scale, &strategy.candidate_count, &strategy.candidate_kept}) {
      column->Reserve(target_steps);
    }
    strategy.rmse.Reserve(recorded_steps_);
    if (options_.particles_per_target > 0) {
      strategy.particles.Reserve(2 * options_.particles_per_target * target_steps);
    }
    if (setup_.candidates) {
      for (Column* column :
           {&strategy.candidate_a, &strategy.candidate_b, &strategy.candidate_error}) {
        column->Reserve(options_.candidates_per_target * target_steps);
      }
    }
  }
}

ReplayRecorder::ReplayRecorder(ReplayRecorder&&) noexcept = default;
ReplayRecorder& ReplayRecorder::operator=(ReplayRecorder&&) noexcept = default;
ReplayRecorder::~ReplayRecorder() = default;

void ReplayRecorder::AddTruth(std::span<const Vec2> positions) {
  Columns& columns = *columns_;
  FOA_CHECK(static_cast<int>(positions.size()) == setup_.num_targets)
      << positions.size() << " true positions for " << setup_.num_targets << " targets";
  if (columns.truth_steps++ >= recorded_steps_) return;
  if (columns.truth_steps == 1) columns.first_truth.assign(positions.begin(), positions.end());
  for (const Vec2& p : positions) columns.AppendPosition(&columns.truth, p);
}

void ReplayRecorder::AddStep(int strategy_index, const ReplayStep& step) {
  FOA_CHECK(strategy_index >= 0 && strategy_index < static_cast<int>(setup_.strategies.size()))
      << "no strategy " << strategy_index;
  Columns::Strategy& strategy = columns_->strategies[strategy_index];
  const int targets = setup_.num_targets;
  const int num_sensors = setup_.scene.num_sensors();
  const int particles = options_.particles_per_target;
  FOA_CHECK(static_cast<int>(step.estimates.size()) == targets) << "an estimate per target";
  FOA_CHECK(particles == 0 || step.particles) << "the particles of the targets";
  FOA_CHECK(step.measured.empty() || static_cast<int>(step.measured.size()) == targets)
      << "a measured flag per target";
  FOA_CHECK((step.candidates != nullptr) == setup_.candidates)
      << (setup_.candidates ? "the steps need their candidates" : "the setup keeps no candidates");
  if (strategy.steps++ >= recorded_steps_) return;
  if (strategy.steps == 1) strategy.first_tracks.assign(step.tracks.begin(), step.tracks.end());

  // Each target's pair, and each sensor's target, from the assignment.
  std::vector<const CandidateTrack*> track_of(targets, nullptr);
  std::vector<int> owner(num_sensors, -1);
  for (const CandidateTrack& track : step.tracks) {
    FOA_CHECK(track.target >= 0 && track.target < targets && track.sensor_a >= 0 &&
              track.sensor_b >= 0 && track.sensor_a < num_sensors && track.sensor_b < num_sensors)
        << "a track outside the scene";
    FOA_CHECK(track_of[track.target] == nullptr) << "target " << track.target << " assigned twice";
    track_of[track.target] = &track;
    owner[track.sensor_a] = owner[track.sensor_b] = track.target;
  }

  const Columns& columns = *columns_;
  const std::uint64_t none = NoSensor(num_sensors);
  std::vector<int> kept;
  for (int target = 0; target < targets; ++target) {
    const Vec2& estimate = step.estimates[target];
    columns.AppendPosition(&strategy.estimate, estimate);
    const CandidateTrack* track = track_of[target];
    strategy.pair_a.Append(track != nullptr ? track->sensor_a : none);
    strategy.pair_b.Append(track != nullptr ? track->sensor_b : none);
    strategy.pair_error.AppendFloat(track != nullptr ? track->error
                                                     : std::numeric_limits<double>::quiet_NaN());

    std::span<const std::int32_t> ids;
    if (step.candidates != nullptr) ids = step.candidates->of_target(target);
    ReplayStatus status = ReplayStatus::kUnassigned;
    if (track != nullptr) {
      const bool measured = step.measured.empty() || step.measured[target] != 0;
      status = measured ? ReplayStatus::kTracked : ReplayStatus::kNotMeasured;
    } else if (step.candidates != nullptr) {
      status = ids.empty() ? ReplayStatus::kNoCandidate : ReplayStatus::kSensorsTaken;
      for (int id : ids) {
        const CandidateTrack& candidate = (*step.candidates)[id];
        if (owner[candidate.sensor_a] < 0 && owner[candidate.sensor_b] < 0) {
          status = ReplayStatus::kNotChosen;
        }
      }
    }
    strategy.status.Append(static_cast<std::uint64_t>(status));

    if (particles > 0) {
      // Offsets from the estimate in units of `scale` metres, the largest
      // offset 127 units.
      const Eigen::Matrix2Xd cloud = step.particles(target);
      const long long stride = ParticleStride(cloud.cols(), particles);
      double largest = 0.0;
      for (Eigen::Index p = 0; p < cloud.cols(); p += stride) {
        const Vec2 offset = cloud.col(p) - estimate;
        if (offset.allFinite()) largest = std::max(largest, offset.cwiseAbs().maxCoeff());
      }
      const double scale = largest / kParticleSteps;
      strategy.particle_scale.AppendFloat(scale);
      int slots = 0;
      for (Eigen::Index p = 0; p < cloud.cols() && slots < particles; p += stride, ++slots) {
        const Vec2 offset = cloud.col(p) - estimate;
        for (int axis = 0; axis < 2; ++axis) {
          const long q = !offset.allFinite() ? kAbsentParticle
                         : scale > 0         ? std::lround(offset[axis] / scale)
                                             : 0;
          strategy.particles.Append(static_cast<std::uint64_t>(std::clamp(q, -128L, 127L)));
        }
      }
      for (; slots < particles; ++slots) {
        strategy.particles.Append(static_cast<std::uint64_t>(kAbsentParticle));
        strategy.particles.Append(static_cast<std::uint64_t>(kAbsentParticle));
      }
    }

    if (step.candidates != nullptr) {
      // The lowest errors first, ties by id (the builder's (a, b) order).
      kept.assign(ids.begin(), ids.end());
      const std::size_t count = std::min<std::size_t>(kept.size(), options_.candidates_per_target);
      const auto lower = [&](int x, int y) {
        const double ex = (*step.candidates)[x].error, ey = (*step.candidates)[y].error;
        return ex != ey ? ex < ey : x < y;
      };
      std::partial_sort(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(count), kept.end(),
                        lower);
      strategy.candidate_count.Append(ids.size());
      strategy.candidate_kept.Append(count);
      for (std::size_t i = 0; i < count; ++i) {
        const CandidateTrack& candidate = (*step.candidates)[kept[i]];
        strategy.candidate_a.Append(candidate.sensor_a);
        strategy.candidate_b.Append(candidate.sensor_b);
        strategy.candidate_error.AppendFloat(candidate.error);
      }
    }
  }
  strategy.rmse.AppendFloat(step.rmse);
}

std::string ReplayRecorder::Encode() const {
  const Columns& columns = *columns_;
  FOA_CHECK(columns.truth_steps >= recorded_steps_) << "the truth of every step is not recorded";
  for (const Columns::Strategy& strategy : columns.strategies) {
    FOA_CHECK(strategy.steps >= recorded_steps_) << "a strategy's steps are not all recorded";
  }
  const long long steps = recorded_steps_;
  const long long targets = setup_.num_targets;
  const long long num_strategies = static_cast<long long>(columns.strategies.size());
  const int num_sensors = setup_.scene.num_sensors();

  // The sensors' columns.
  Column sensor_x = U16(), sensor_y = U16(), sensor_kind = U8(), sensor_heading = F32(),
         sensor_fov = F32(), sensor_range = F32();
  for (const Sensor& sensor : setup_.scene.sensors) {
    sensor_x.Append(columns.Quantise(sensor.position, 0));
    sensor_y.Append(columns.Quantise(sensor.position, 1));
    sensor_kind.Append(sensor.kind == SensorKind::kBearing ? 0 : 1);
    sensor_heading.AppendFloat(sensor.heading);
    sensor_fov.AppendFloat(sensor.field_of_view);
    sensor_range.AppendFloat(sensor.max_range);
  }

  // The sections in order: name, shape, and the column of each strategy
  // (or the one column) that make it.
  struct Section {
    std::string name;
    std::vector<long long> shape;
    std::vector<const Column*> parts;
  };
  std::vector<Section> sections = {
      {"sensor_x", {num_sensors}, {&sensor_x}},
      {"sensor_y", {num_sensors}, {&sensor_y}},
      {"sensor_kind", {num_sensors}, {&sensor_kind}},
      {"sensor_heading", {num_sensors}, {&sensor_heading}},
      {"sensor_fov", {num_sensors}, {&sensor_fov}},
      {"sensor_range", {num_sensors}, {&sensor_range}},
      {"truth", {steps, targets, 2}, {&columns.truth}},
  };
  const auto per_strategy = [&](const char* name, std::vector<long long> shape,
                                Column Columns::Strategy::*column) {
    Section section{name, std::move(shape), {}};
    for (const Columns::Strategy& strategy : columns.strategies) {
      section.parts.push_back(&(strategy.*column));
    }
    sections.push_back(std::move(section));
  };
  const std::vector<long long> target_steps = {num_strategies, steps, targets};
  per_strategy("estimate", {num_strategies, steps, targets, 2}, &Columns::Strategy::estimate);
  per_strategy("pair_a", target_steps, &Columns::Strategy::pair_a);
  per_strategy("pair_b", target_steps, &Columns::Strategy::pair_b);
  per_strategy("pair_error", target_steps, &Columns::Strategy::pair_error);
  per_strategy("status", target_steps, &Columns::Strategy::status);
  per_strategy("rmse", {num_strategies, steps}, &Columns::Strategy::rmse);
  const int particles = options_.particles_per_target;
  if (particles > 0) {
    per_strategy("particle_scale", target_steps, &Columns::Strategy::particle_scale);
    per_strategy("particles", {num_strategies, steps, targets, particles, 2},
                 &Columns::Strategy::particles);
  }
  if (setup_.candidates) {
    per_strategy("candidate_count", target_steps, &Columns::Strategy::candidate_count);
    per_strategy("candidate_kept", target_steps, &Columns::Strategy::candidate_kept);
    long long kept = 0;
    for (const Columns::Strategy& strategy : columns.strategies)
      kept += strategy.candidate_a.size();
    per_strategy("candidate_a", {kept}, &Columns::Strategy::candidate_a);
    per_strategy("candidate_b", {kept}, &Columns::Strategy::candidate_b);
    per_strategy("candidate_error", {kept}, &Columns::Strategy::candidate_error);
  }

  // The header: what the page shows beside the sections, and where each
  // section lies in the data area (8-byte aligned, so a reader can view it
  // in place as a typed array).
  nlohmann::ordered_json section_list = nlohmann::ordered_json::array();
  long long offset = 0;
  for (const Section& section : sections) {
    long long length = 0;
    for (const Column* part : section.parts) length += static_cast<long long>(part->size());
    long long expected = 1;
    for (long long extent : section.shape) expected *= extent;
    FOA_CHECK(length == expected) << section.name << ": " << length << " values for its shape";
    section_list.push_back({{"name", section.name},
                            {"type", section.parts.front()->type()},
                            {"offset", offset},
                            {"length", length},
                            {"shape", section.shape}});
    long long bytes = 0;
    for (const Column* part : section.parts) bytes += static_cast<long long>(part->bytes().size());
    offset += (bytes + 7) / 8 * 8;
  }
  const SceneView view = ChooseSceneView(setup_.scene, setup_.region, columns.first_truth, [&] {
    std::vector<SnapshotTrack> tracks;
    for (const CandidateTrack& track : columns.strategies.front().first_tracks) {
      tracks.push_back({track.sensor_a, track.sensor_b, track.target});
    }
    return tracks;
  }());
  nlohmann::ordered_json palette = nlohmann::ordered_json::array();
  for (int i = 0; i < 10; ++i) palette.push_back(Hex(PaletteColour(i)));
  nlohmann::ordered_json occluders = nlohmann::ordered_json::array();
  for (const Occluder& occluder : setup_.scene.occluders)
    occluders.push_back(OccluderJson(occluder));
  const nlohmann::ordered_json header = {
      {"format", "foa-replay"},
      {"schema_version", kReplaySchemaVersion},
      {"kind", setup_.kind},
      {"title", setup_.title},
      {"metric", setup_.metric},
      {"threshold", FiniteOrNull(setup_.threshold)},
      {"seed", setup_.seed},
      {"steps", setup_.steps},
      {"recorded_steps", recorded_steps_},
      {"first_step", setup_.first_step},
      {"targets", setup_.num_targets},
      {"sensors", num_sensors},
      {"strategies", setup_.strategies},
      {"particles_per_target", particles},
      {"candidates", setup_.candidates},
      {"candidates_per_target", setup_.candidates ? options_.candidates_per_target : 0},
      {"box", {{"low", Point(columns.box_low)}, {"high", Point(columns.box_high)}}},
      {"scene_box", {{"low", Point(columns.scene_low)}, {"high", Point(columns.scene_high)}}},
      {"view", {{"low", Point(view.low)}, {"high", Point(view.high)}, {"windowed", view.windowed}}},
      {"region", RegionJson(setup_.region)},
      {"occluders", occluders},
      {"colours",
       {{"palette", palette},
        {"sensor", Hex(kSensorColour)},
        {"occluder", Hex(kOccluderColour)},
        {"window", Hex(kWindowColour)},
        {"ink", Hex(kInkColour)},
        {"grid", Hex(kGridColour)},
        {"background", Hex(kBackgroundColour)}}},
      {"sections", section_list}};

  const std::string header_text = header.dump();
  std::string bytes(kMagic, sizeof kMagic);
  const std::uint32_t header_length = static_cast<std::uint32_t>(header_text.size());
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((header_length >> (8 * i)) & 0xff));
  bytes += header_text;
  const auto pad = [&bytes] { bytes.resize((bytes.size() + 7) / 8 * 8, '\0'); };
  pad();
  bytes.reserve(bytes.size() + static_cast<std::size_t>(offset));
  for (const Section& section : sections) {
    for (const Column* part : section.parts) bytes += part->bytes();
    pad();
  }
  return bytes;
}

}  // namespace foa::simulation
