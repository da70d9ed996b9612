// The conformance kit (foa/testing/assigner_conformance.h) over every
// built-in assigner, one case per registered name: AssignerConformance.*/greedy,
// AssignerConformance.*/2_local, ... The geometric assigners, which need a
// scene, take the same checks on scenes whose geometry they are made for.
#include "foa/testing/assigner_conformance.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/geometry.h"
#include "foa/plugins/builtins.h"
#include "foa/registry.h"
#include "foa/testing/random_instances.h"
#include "geometric_instances.h"

namespace foa {
namespace {

const AssignerRegistry& Builtins() { return plugins::Builtins().assigners; }

// GoogleTest names allow letters, digits and '_': "2-local" -> "2_local".
std::string CaseName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class AssignerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Assigner> assigner_ = Builtins().Create(GetParam());
};

constexpr Objective kObjectives[] = {Objective::kMaxTracks, Objective::kMinError};

TEST_P(AssignerConformance, SmallRandomInstances) {
  // Both objectives, supported or not: the kit checks the refusal too.
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const int num_sensors = 5 + static_cast<int>(seed % 4);  // 5..8
    const int num_targets = 2 + static_cast<int>(seed % 3);  // 2..4
    const double density = 0.15 + 0.1 * static_cast<double>(seed % 3);
    const CandidateSet candidates =
        testing::RandomCandidates(num_sensors, num_targets, density, seed);
    for (Objective objective : kObjectives) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      testing::ExpectAssignerConformance(*assigner_,
                                         {.candidates = candidates, .objective = objective});
    }
  }
}

TEST_P(AssignerConformance, DenseInstancesWhereEveryTargetCanBeTracked) {
  // 8 sensors, 3 targets, most pairs valid: the optimum tracks all three.
  for (std::uint64_t seed = 100; seed < 110; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(8, 3, 0.6, seed);
    for (Objective objective : kObjectives) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      testing::ExpectAssignerConformance(*assigner_,
                                         {.candidates = candidates, .objective = objective});
    }
  }
}

TEST_P(AssignerConformance, BoundsOnRequestHoldAgainstTheOptimum) {
  // problem.bound: any assigner's answer gets proven bounds, which the kit
  // holds to the brute-force optimum.
  for (std::uint64_t seed = 200; seed < 220; ++seed) {
    const CandidateSet candidates =
        testing::RandomCandidates(6 + static_cast<int>(seed % 3), 3, 0.4, seed);
    for (Objective objective : kObjectives) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      const AssignmentProblem problem{
          .candidates = candidates, .objective = objective, .bound = true};
      testing::ExpectAssignerConformance(*assigner_, problem);
      const AssignmentResult result = assigner_->Solve(problem);
      if (result.status == SolveStatus::kSolved) {
        EXPECT_TRUE(result.stats.upper_bound.has_value());
        EXPECT_EQ(result.stats.lower_bound.has_value(), objective == Objective::kMinError);
        EXPECT_TRUE(result.stats.gap.has_value());
      }
    }
  }
}

TEST_P(AssignerConformance, EmptyInstances) {
  const CandidateSet none(4, 2, {});
  const CandidateSet nothing;
  for (Objective objective : kObjectives) {
    testing::ExpectAssignerConformance(*assigner_, {.candidates = none, .objective = objective});
    testing::ExpectAssignerConformance(*assigner_, {.candidates = nothing, .objective = objective});
  }
}

TEST_P(AssignerConformance, RejectsAWarmStartThatIsNotAPacking) {
  // Candidates 0 and 1 share sensor 1.
  const CandidateSet candidates(3, 2, {{0, 1, 0, 0.5}, {1, 2, 1, 0.5}});
  const AssignmentResult result = assigner_->Solve({.candidates = candidates, .initial = {0, 1}});
  EXPECT_NE(result.status, SolveStatus::kSolved);
  EXPECT_FALSE(result.message.empty());
  EXPECT_TRUE(result.track_ids.empty());
}

TEST_P(AssignerConformance, WarmStartsFromGreedysAnswer) {
  // A packing as warm start: the kit's checks hold, and the answer's
  // reassignments count what it does not keep of it.
  const std::unique_ptr<Assigner> greedy = Builtins().Create("greedy");
  for (std::uint64_t seed = 300; seed < 315; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(7, 3, 0.4, seed);
    for (Objective objective : kObjectives) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      const AssignmentResult start = greedy->Solve({.candidates = candidates});
      testing::ExpectAssignerConformance(
          *assigner_,
          {.candidates = candidates, .objective = objective, .initial = start.track_ids});
    }
  }
}

TEST_P(AssignerConformance, AnswersAreRepeatable) {
  for (std::uint64_t seed = 400; seed < 405; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(12, 6, 0.3, seed);
    for (Objective objective : kObjectives) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      testing::ExpectRepeatable(*assigner_, {.candidates = candidates, .objective = objective});
    }
  }
}

// Scenes of the two geometries the paper solves, small enough for the
// kit's brute force: equidistant cameras on a line (which every line
// assigner takes) rated by Z / b, and 4 or 8 range sensors equally spaced
// on a circle, targets inside, rated by 1 / sin.
std::vector<plugins::testing::GeometricInstance> SceneInstances() {
  std::vector<plugins::testing::GeometricInstance> instances;
  for (std::uint64_t seed = 500; seed < 506; ++seed) {
    const int cameras = 4 + static_cast<int>(seed % 4);  // 4..7
    const int targets = 2 + static_cast<int>(seed % 3);  // 2..4
    instances.push_back(plugins::testing::RandomEquidistantInstance(cameras, targets, seed));
    std::mt19937_64 rng(seed);
    const Vec2 centre(3 * testing::Uniform01(rng), 3 * testing::Uniform01(rng));
    instances.push_back(plugins::testing::SensorsOnCircle(
        seed % 2 == 0 ? 4 : 8, plugins::testing::RandomPointsInDisc(targets, 1.8, centre, rng),
        /*radius=*/2.0, centre, /*start=*/testing::Uniform01(rng)));
  }
  return instances;
}

TEST_P(AssignerConformance, SceneInstances) {
  // Every assigner takes the kit's checks on every scene, except that an
  // assigner made for one geometry refuses the other's scenes (its own
  // tests check those refusals); it must accept some.
  const bool geometric = assigner_->traits().needs_scene;
  int accepted = 0;
  for (const plugins::testing::GeometricInstance& instance : SceneInstances()) {
    SCOPED_TRACE(::testing::Message() << instance.scene.sensors.size() << " sensors, "
                                      << instance.beliefs.size() << " targets");
    AssignmentProblem problem = instance.Problem();
    if (geometric && assigner_->Solve(problem).status == SolveStatus::kPreconditionFailed) {
      continue;
    }
    ++accepted;
    // And from greedy's answer on the same scene, as the planner starts
    // every assigner: the kit's checks, reassignments counted against it.
    const std::vector<int> greedy = Builtins().Create("greedy")->Solve(problem).track_ids;
    for (Objective objective : kObjectives) {
      problem.objective = objective;
      problem.initial.clear();
      testing::ExpectAssignerConformance(*assigner_, problem);
      testing::ExpectRepeatable(*assigner_, problem);
      problem.initial = greedy;
      testing::ExpectAssignerConformance(*assigner_, problem);
      testing::ExpectRepeatable(*assigner_, problem);
    }
    problem.initial.clear();
  }
  EXPECT_GT(accepted, 0) << "the assigner refused every scene";
}

TEST_P(AssignerConformance, TraitsAreCoherent) {
  const AssignerTraits traits = assigner_->traits();
  EXPECT_TRUE(traits.supports_max_tracks || traits.supports_min_error);
  EXPECT_FALSE(traits.summary.empty());
  if (traits.max_tracks_ratio) {
    EXPECT_TRUE(traits.supports_max_tracks);
    EXPECT_GE(*traits.max_tracks_ratio, 1.0);
  }
  if (traits.min_error_ratio) {
    EXPECT_TRUE(traits.supports_min_error);
    EXPECT_GE(*traits.min_error_ratio, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(, AssignerConformance, ::testing::ValuesIn(Builtins().names()), CaseName);

}  // namespace
}  // namespace foa
