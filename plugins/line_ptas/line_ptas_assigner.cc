#include "foa/plugins/line_ptas/line_ptas_assigner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "foa/check.h"
#include "foa/plugins/geometric/precondition.h"
#include "foa/plugins/line/camera_line.h"
#include "line/ascending_order.h"
#include "line_ptas/edge_type_matrices.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

// How often, in matrices, the deadline is read.
constexpr long long kDeadlineStride = 16;

// Sum of Z / b for Lemma 4 on `pairs`: the baselines sorted descending meet
// the depths, which SortedLine holds descending. `baselines` is scratch.
double Lemma4Error(const SortedLine& line, std::span<const CameraPair> pairs,
                   std::vector<double>& baselines) {
  baselines.clear();
  for (const CameraPair& pair : pairs) {
    baselines.push_back(line.positions[pair.right] - line.positions[pair.left]);
  }
  std::sort(baselines.begin(), baselines.end(), std::greater<>());
  double total = 0.0;
  for (std::size_t j = 0; j < baselines.size(); ++j) {
    if (!(baselines[j] > 0)) return std::numeric_limits<double>::infinity();
    total += line.depths[j] / baselines[j];
  }
  return total;
}

// nullopt when the cameras are equidistant within tolerance * extent.
std::optional<std::string> CheckEquidistant(const CameraLine& line, double tolerance) {
  const int n = static_cast<int>(line.positions.size());
  if (n < 3) return std::nullopt;
  const std::vector<int> order = AscendingOrder(line.positions);
  const double extent = line.positions[order.back()] - line.positions[order.front()];
  const double mean_gap = extent / (n - 1);
  int worst = 0;
  double worst_deviation = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double gap = line.positions[order[i + 1]] - line.positions[order[i]];
    if (std::abs(gap - mean_gap) > worst_deviation) {
      worst_deviation = std::abs(gap - mean_gap);
      worst = i;
    }
  }
  if (worst_deviation <= tolerance * extent) return std::nullopt;
  const int a = std::min(order[worst], order[worst + 1]);
  const int b = std::max(order[worst], order[worst + 1]);
  const double gap = std::abs(line.positions[b] - line.positions[a]);
  return "line-ptas needs equidistant cameras: sensors " + std::to_string(a) + " and " +
         std::to_string(b) + " are " + ShortNumber(gap) + " m apart, the mean gap is " +
         ShortNumber(mean_gap) + " m (tolerance " + ShortNumber(tolerance) + " of the extent, " +
         ShortNumber(tolerance * extent) + " m)";
}

}  // namespace

bool LinePtasAssigner::Options::IsValid(std::string* why) const {
  if (epsilon > 0 && epsilon <= 1) return true;
  if (why != nullptr) *why = "epsilon must be in (0, 1], got " + ShortNumber(epsilon);
  return false;
}

LinePtasAssigner::LinePtasAssigner(Options options) : options_(options) {
  std::string why;
  FOA_CHECK(options_.IsValid(&why)) << why;
}

int PtasBlocks(int num_pairs, double epsilon) {
  // The small slack keeps 1 / epsilon^2 = 9.000000000000002 (epsilon = 1/3) at 9.
  const double q = std::ceil(1.0 / (epsilon * epsilon) - 1e-9);
  return std::max(1, static_cast<int>(std::min<double>(q, num_pairs)));
}

LinePtasSearch RunLinePtas(const SortedLine& line, double epsilon, Clock::time_point deadline) {
  LinePtasSearch search;
  const int k = line.num_pairs();
  if (k == 0) return search;
  const std::vector<int> sizes = BlockSizes(k, PtasBlocks(k, epsilon));
  std::vector<double> scratch;
  // The diagonal matrix first: Table 1's pairing, the factor-2 floor.
  std::vector<CameraPair> best = Table1Pairs(k);
  search.total_error = Lemma4Error(line, best, scratch);
  search.matrices = 1;
  search.complete = ForEachEdgeTypeMatrix(sizes, sizes, [&](std::span<const int> matrix) {
    if (search.matrices % kDeadlineStride == 0 && Clock::now() > deadline) return false;
    ++search.matrices;
    std::vector<CameraPair> pairs = ComputeCameraPairs(matrix, sizes);
    const double error = Lemma4Error(line, pairs, scratch);
    if (error < search.total_error) {
      search.total_error = error;
      best = std::move(pairs);
    }
    return true;
  });
  search.tracks = AssignByDepth(line, best);
  return search;
}

AssignerTraits LinePtasAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_min_error = true;
  traits.min_error_ratio = 2.0;
  traits.needs_scene = true;
  traits.summary = "Table 2, Theorem 13: equidistant cameras on a line, Z / b, epsilon = " +
                   ShortNumber(options_.epsilon) +
                   "; 1 + O(epsilon) measured, 2 proven; time ~ k^((q-1)^2), q = ceil(1/eps^2)";
  return traits;
}

std::vector<int> LinePtasAssigner::Assign(const AssignmentProblem& problem,
                                          AssignmentResult* result) const {
  // Limits beyond kLongestLimit (about 30 years) are no limit: converting
  // them to the clock's nanoseconds would overflow.
  constexpr double kLongestLimit = 1e9;
  const Clock::time_point deadline =
      problem.time_limit_seconds < kLongestLimit
          ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(problem.time_limit_seconds))
          : Clock::time_point::max();
  return AssignOnCameraLine(
      "line-ptas", problem, result,
      [this, deadline](const CameraLine& camera_line,
                       AssignmentResult* outcome) -> std::vector<SensorTriple> {
        if (std::optional<std::string> why = CheckEquidistant(camera_line, kGeometryTolerance)) {
          FailPrecondition(std::move(*why), outcome);
          return {};
        }
        LinePtasSearch search = RunLinePtas(SortLine(camera_line.positions, camera_line.depths),
                                            options_.epsilon, deadline);
        outcome->stats.figures.Set("nodes", search.matrices);
        if (!search.complete) {
          outcome->status = SolveStatus::kTimeLimitReached;
          outcome->message = "time limit reached after " + std::to_string(search.matrices) +
                             " edge-type matrices: the best pairing so far, within 2 (Table 1's "
                             "is among them)";
        }
        return std::move(search.tracks);
      });
}

}  // namespace foa::plugins
