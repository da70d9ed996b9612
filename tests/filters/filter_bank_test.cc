// FilterBank (foa/filters/filter_bank.h): the bank steps each filter as a
// filter made alone would step, control inputs included, for any thread
// count and any kind; targets come and go with stable ids; a failing
// filter's error reaches the caller.
#include "foa/filters/filter_bank.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "foa/check.h"
#include "foa/sensor.h"

namespace foa::filters {
namespace {

TargetBelief Prior(double x, double y) {
  TargetBelief prior;
  prior.mean = {x, y};
  prior.covariance = 4.0 * Mat2::Identity();
  return prior;
}

// Bearings of two cameras at (0, 0) and (50, 0) to `truth`.
std::vector<Measurement> Bearings(const Vec2& truth) {
  std::vector<Measurement> measurements;
  for (const Vec2& at : {Vec2(0, 0), Vec2(50, 0)}) {
    const Vec2 d = truth - at;
    measurements.push_back(Measurement::FromSensor(Sensor::Bearing(at), std::atan2(d.y(), d.x())));
  }
  return measurements;
}

FilterOptions Particles() {
  FilterOptions options;
  options.type = FilterType::kParticle;
  options.particle.num_particles = 300;
  options.particle.seed = 11;
  return options;
}

// Target k's odometry: a displacement of (k, -1) m with noise 0.5^2 I.
std::vector<ControlInput> Odometry(int num_targets) {
  std::vector<ControlInput> controls(num_targets);
  for (int k = 0; k < num_targets; ++k) {
    controls[k] = {.value = Vec2(k, -1.0), .covariance = 0.25 * Mat2::Identity()};
  }
  return controls;
}

// Five targets, three steps: each target measured at odd steps; step 2
// predicts with Odometry().
std::vector<std::vector<TargetBelief>> RunBank(const FilterOptions& options, int num_threads) {
  FilterBank bank(options, num_threads);
  for (int k = 0; k < 5; ++k) bank.Add(Prior(10.0 * k, 30.0));
  std::vector<std::vector<TargetBelief>> beliefs;
  for (int step = 1; step <= 3; ++step) {
    if (step == 2) {
      bank.Predict(1.0, Odometry(bank.size()));
    } else {
      bank.Predict(1.0);
    }
    std::vector<std::vector<Measurement>> measurements(bank.size());
    for (int k = 0; k < bank.size(); ++k) {
      if ((step + k) % 2 == 1) measurements[k] = Bearings(Vec2(10.0 * k + 1, 31));
    }
    bank.Update(measurements);
    beliefs.push_back(bank.Beliefs());
  }
  return beliefs;
}

TEST(FilterBankTest, EveryKindStepsLikeItsFilterAloneForAnyThreadCount) {
  for (FilterType type : {FilterType::kKalman, FilterType::kExtendedKalman,
                          FilterType::kUnscentedKalman, FilterType::kParticle}) {
    FilterOptions options = Particles();
    options.type = type;
    SCOPED_TRACE(static_cast<int>(type));
    const auto one = RunBank(options, 1);
    const auto three = RunBank(options, 3);
    ASSERT_EQ(one.size(), three.size());
    for (std::size_t step = 0; step < one.size(); ++step) {
      for (std::size_t k = 0; k < one[step].size(); ++k) {
        EXPECT_EQ(one[step][k].mean, three[step][k].mean) << "step " << step << ", target " << k;
        EXPECT_EQ(one[step][k].covariance, three[step][k].covariance);
      }
    }
    // Target 0 alone, as the bank seeds it (its id's stream): the same; and
    // target 4 with its own odometry at step 2 (measured at step 1 only).
    if (type != FilterType::kParticle) {
      std::unique_ptr<Filter> alone = MakeFilter(options, Prior(0, 30));
      alone->Predict(1.0);
      alone->Update(Bearings(Vec2(1, 31)));
      EXPECT_EQ(alone->belief().mean, one[0][0].mean);
      std::unique_ptr<Filter> last = MakeFilter(options, Prior(40, 30));
      last->Predict(1.0);
      last->Update(Bearings(Vec2(41, 31)));
      last->Predict(1.0, Odometry(5)[4]);
      EXPECT_EQ(last->belief().mean, one[1][4].mean);
      EXPECT_EQ(last->belief().covariance, one[1][4].covariance);
    }
  }
}

TEST(FilterBankTest, WrittenBeliefsAreTheBeliefsInTheSameStorage) {
  for (const FilterOptions& options : {Particles(), FilterOptions{}}) {
    FilterBank bank(options, 2);
    for (int k = 0; k < 3; ++k) bank.Add(Prior(10.0 * k, 30.0));
    std::vector<TargetBelief> kept;
    bank.WriteBeliefs(kept);
    ASSERT_EQ(kept.size(), 3u);
    const double* storage = kept[1].particles.data();
    for (int step = 0; step < 3; ++step) {
      bank.Predict(1.0);
      bank.Update(std::vector<std::vector<Measurement>>{Bearings(Vec2(1, 31)), {}, {}});
      bank.WriteBeliefs(kept);
      const std::vector<TargetBelief> fresh = bank.Beliefs();
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(kept[k].mean, fresh[k].mean);
        EXPECT_EQ(kept[k].covariance, fresh[k].covariance);
        EXPECT_EQ(kept[k].particles, fresh[k].particles);
        EXPECT_EQ(kept[k].weights, fresh[k].weights);
      }
      // The particle filter's cloud is refilled where it was, not allocated
      // again (the Kalman filters have none: null throughout).
      EXPECT_EQ(kept[1].particles.data(), storage);
    }
  }
}

TEST(FilterBankTest, ARandomWalkMovesByItsTargetsOdometry) {
  // The random walk's prediction, by hand: mean + u, covariance + 0.1 I + U.
  FilterOptions walk;  // extended Kalman over a random walk
  walk.process_noise = 0.1;
  FilterBank bank(walk, 2);
  bank.Add(Prior(0, 10));
  bank.Add(Prior(20, 10));
  bank.Predict(1.0, Odometry(2));
  const std::vector<TargetBelief> beliefs = bank.Beliefs();
  EXPECT_EQ(beliefs[1].mean, Vec2(21, 9));
  EXPECT_TRUE(beliefs[1].covariance->isApprox((4.0 + 0.1 + 0.25) * Mat2::Identity(), 1e-15));
  EXPECT_THROW(bank.Predict(1.0, Odometry(3)), InvariantError);
}

TEST(FilterBankTest, MeasuredTargetsConvergeAndUnmeasuredOnesGrowUncertain) {
  FilterOptions options;  // extended Kalman
  FilterBank bank(options);
  bank.Add(Prior(20, 40));
  bank.Add(Prior(30, 20));
  for (int step = 0; step < 10; ++step) {
    bank.Predict(1.0);
    const std::vector<std::vector<Measurement>> measurements = {Bearings(Vec2(22, 41)), {}};
    const std::vector<UpdateReport> reports = bank.Update(measurements);
    EXPECT_EQ(reports[0].num_fused, 2);
    EXPECT_EQ(reports[1].num_fused, 0);
  }
  const std::vector<TargetBelief> beliefs = bank.Beliefs();
  EXPECT_LT((beliefs[0].mean - Vec2(22, 41)).norm(), 0.1);
  EXPECT_GT(beliefs[1].covariance->trace(), Prior(30, 20).covariance->trace());
}

TEST(FilterBankTest, TargetsComeAndGoWithStableIds) {
  FilterBank bank(FilterOptions{}, 2);  // extended Kalman: a prediction widens the covariance
  const FilterBank::TargetId a = bank.Add(Prior(0, 10));
  const FilterBank::TargetId b = bank.Add(Prior(10, 10));
  const FilterBank::TargetId c = bank.Add(Prior(20, 10));
  bank.Predict(1.0);
  bank.Remove(b);
  ASSERT_EQ(bank.size(), 2);
  EXPECT_EQ(bank.PositionOf(a), 0);
  EXPECT_EQ(bank.PositionOf(b), -1);
  EXPECT_EQ(bank.PositionOf(c), 1);
  const FilterBank::TargetId d = bank.Add(Prior(30, 10));
  EXPECT_GT(d, c) << "ids are never reused";
  EXPECT_EQ(std::vector<FilterBank::TargetId>(bank.ids().begin(), bank.ids().end()),
            (std::vector<FilterBank::TargetId>{a, c, d}));
  // Target c kept its filter, predicted once; d is its prior.
  const std::vector<TargetBelief> beliefs = bank.Beliefs();
  EXPECT_EQ(beliefs[1].mean, Vec2(20, 10));
  EXPECT_GT(beliefs[1].covariance->trace(), Prior(20, 10).covariance->trace());
  EXPECT_EQ(*beliefs[2].covariance, *Prior(30, 10).covariance);
  EXPECT_THROW(bank.Remove(b), InvariantError);
}

TEST(FilterBankTest, OneTargetUpdatesAloneByItsId) {
  // The same bearing fused by id, by the bank's Update with only that
  // target's list filled, and by a bank's filter directly: the same belief;
  // the other targets are untouched.
  const Measurement bearing =
      Measurement::FromSensor(Sensor::Bearing({0, 0}), std::atan2(10.0, 12.0));
  FilterBank by_id(FilterOptions{}, 2), by_list(FilterOptions{}, 2);
  for (FilterBank* bank : {&by_id, &by_list}) {
    for (int k = 0; k < 3; ++k) bank->Add(Prior(10.0 * k, 10));
  }
  const FilterBank::TargetId middle = by_id.ids()[1];
  by_id.Remove(by_id.ids()[0]);  // the middle target is now at position 0
  by_list.Remove(by_list.ids()[0]);
  const UpdateReport report = by_id.Update(middle, std::vector<Measurement>{bearing});
  EXPECT_EQ(report.num_fused, 1);
  std::vector<std::vector<Measurement>> lists(2);
  lists[0] = {bearing};
  by_list.Update(lists);
  const std::vector<TargetBelief> a = by_id.Beliefs(), b = by_list.Beliefs();
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(a[k].mean, b[k].mean) << k;
    EXPECT_EQ(*a[k].covariance, *b[k].covariance) << k;
  }
  EXPECT_EQ(*a[1].covariance, *Prior(20, 10).covariance);  // not measured
  EXPECT_THROW(by_id.Update(by_id.ids()[1] + 100, std::vector<Measurement>{bearing}),
               InvariantError);
}

TEST(FilterBankTest, AFilterThatFailsReportsToTheCaller) {
  FilterBank bank(FilterOptions{}, 2);
  for (int k = 0; k < 4; ++k) bank.Add(Prior(10.0 * k, 20));
  // Each filter refuses an infinite step, on whichever thread it runs.
  EXPECT_THROW(bank.Predict(std::numeric_limits<double>::infinity()), InvariantError);
  EXPECT_THROW(bank.Predict(-1.0), InvariantError);
  EXPECT_THROW(bank.Update(std::vector<std::vector<Measurement>>(3)), InvariantError);
}

}  // namespace
}  // namespace foa::filters
