// Link-time plugins: a program that links foa adds its own metric — a
// subclass of ErrorMetric, or a functor of the posterior covariance wrapped in
// PosteriorCovarianceMetric — registers it next to the built-ins, and runs
// the code path of `foa solve` (foa::io::Solve) with it by name.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "foa/error_metric.h"
#include "foa/input_error.h"
#include "foa/io/commands.h"
#include "foa/plugins/builtins.h"
#include "foa/posterior_covariance_metric.h"
#include "foa/registry.h"

namespace {

// The low-level interface: 1 / baseline for every pair, whatever the target.
class InverseBaselineMetric : public foa::ErrorMetric {
 public:
  void EvaluatePairs(const foa::Scene& scene, const foa::TargetBelief& /*belief*/,
                     std::span<const int> sensors, std::span<double> errors) const override {
    std::size_t next = 0;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      for (std::size_t j = i + 1; j < sensors.size(); ++j) {
        const double baseline =
            (scene.sensors[sensors[i]].position - scene.sensors[sensors[j]].position).norm();
        errors[next++] = baseline > 0 ? 1.0 / baseline : foa::kInfiniteError;
      }
    }
  }
};

// The adapter: the largest eigenvalue of the posterior covariance, m^2.
struct LargestEigenvalue {
  double operator()(const foa::Mat2& P) const {
    return Eigen::SelfAdjointEigenSolver<foa::Mat2>(P).eigenvalues().maxCoeff();
  }
};

struct Registries {
  foa::MetricRegistry metrics;
  foa::AssignerRegistry assigners;
};

// The built-ins and the program's own metrics, as a program would set up.
Registries WithUserMetrics() {
  Registries registries;
  foa::plugins::RegisterBuiltins(registries.metrics, registries.assigners);
  registries.metrics.Register("inverse-baseline", "1 / baseline, m^-1",
                              [] { return std::make_unique<InverseBaselineMetric>(); });
  registries.metrics.Register("posterior-max-eigenvalue", "largest eigenvalue of P, m^2", [] {
    return std::make_unique<foa::PosteriorCovarianceMetric<LargestEigenvalue>>();
  });
  return registries;
}

// tests/data/scene_small.json, min-error, exact: the least-error pair per
// target, since the best pairs of the two targets share no sensor.
nlohmann::json SolveScene(const std::string& metric) {
  const Registries registries = WithUserMetrics();
  foa::io::SolveOptions options;
  options.instance_path = std::string(FOA_TEST_DATA_DIR) + "/scene_small.json";
  options.assigner = "exact";
  options.objective = "min-error";
  options.metric = metric;
  return nlohmann::json::parse(
      foa::io::Solve(options, registries.metrics, registries.assigners).json);
}

// Target 0 at (1, 2) is seen by cameras 0 (0, 0), 1 (0, 4) and 4 (1, -3),
// with baselines 4, sqrt(10) and sqrt(50): the least 1 / baseline is pair
// (1, 4) at 1 / sqrt(50). Target 1 at (3, 2) is seen by cameras 2 (4, 0)
// and 3 (4, 4) only: 1 / 4.
TEST(LinkTimePluginTest, ASubclassOfErrorMetricRunsThroughSolve) {
  const nlohmann::json json = SolveScene("inverse-baseline");
  ASSERT_EQ(json["num_tracks"], 2);
  EXPECT_EQ(json["stats"]["num_candidates"], 4);
  EXPECT_EQ(json["tracks"][0]["sensors"], nlohmann::json({1, 4}));
  EXPECT_NEAR(json["tracks"][0]["error"].get<double>(), 1.0 / std::sqrt(50.0), 1e-15);
  EXPECT_EQ(json["tracks"][1]["sensors"], nlohmann::json({2, 3}));
  EXPECT_DOUBLE_EQ(json["tracks"][1]["error"].get<double>(), 0.25);
}

// Cameras of sigma s = 1 degree, c = 1 / (25 s^2). Each contributes
// u_perp u_perp^T / (s^2 r^2) (measurement_information.h):
//  * target 1 (no prior) from cameras 2 and 3, r^2 = 5, u_perp = (-+2, -1) / sqrt(5):
//    J = c [[8, 0], [0, 2]], so P = diag(1 / (8 c), 1 / (2 c)), largest 12.5 s^2;
//  * target 0 (prior 0.25 Id, J0 = 4 Id) from cameras 0 and 1, u_perp = (-+2, 1) / sqrt(5):
//    J = 4 Id + c [[8, 0], [0, 2]], largest eigenvalue of P 1 / (4 + 2 c); from
//    cameras 0 and 4 (or 1 and 4, mirrored), J = 4 Id + c [[5, -+2], [-+2, 1]],
//    whose smaller eigenvalue 4 + (3 - sqrt(8)) c gives the larger 1 / (4 + 0.17 c).
//    So pair (0, 1) wins.
TEST(LinkTimePluginTest, AWrappedFunctorRunsThroughSolve) {
  const nlohmann::json json = SolveScene("posterior-max-eigenvalue");
  const double sigma = foa::Sensor::kDefaultBearingSigma;
  const double c = 1.0 / (25 * sigma * sigma);
  ASSERT_EQ(json["num_tracks"], 2);
  EXPECT_EQ(json["tracks"][0]["sensors"], nlohmann::json({0, 1}));
  EXPECT_NEAR(json["tracks"][0]["error"].get<double>(), 1.0 / (4 + 2 * c), 1e-15);
  EXPECT_EQ(json["tracks"][1]["sensors"], nlohmann::json({2, 3}));
  EXPECT_NEAR(json["tracks"][1]["error"].get<double>(), 12.5 * sigma * sigma, 1e-15);
}

TEST(LinkTimePluginTest, AUserNameMeetsTheSameChecksAsABuiltinOne) {
  Registries registries = WithUserMetrics();
  EXPECT_THROW(registries.metrics.Register("posterior-det", "mine", nullptr), foa::InputError);
  try {
    SolveScene("inverse-baselin");
    ADD_FAILURE() << "a misspelt metric was accepted";
  } catch (const foa::InputError& error) {
    EXPECT_EQ(error.location(), "--metric");
    for (const char* name :
         {"'inverse-baselin'", "inverse-baseline", "posterior-max-eigenvalue", "posterior-det"}) {
      EXPECT_NE(error.message().find(name), std::string::npos) << error.message();
    }
  }
}

}  // namespace
