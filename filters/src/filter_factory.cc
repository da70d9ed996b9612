#include "foa/filters/filter_factory.h"

#include <cmath>

#include "foa/check.h"
#include "foa/filters/extended_kalman_filter.h"
#include "foa/filters/kalman_filter.h"
#include "foa/filters/unscented_kalman_filter.h"

namespace foa::filters {
namespace {

// The filter of options.type over `motion`, from the full initial state.
template <MotionModel Motion>
std::unique_ptr<Filter> MakeFilterFor(const FilterOptions& options, const Motion& motion,
                                      const typename Motion::State& mean,
                                      const typename Motion::StateMatrix& covariance) {
  switch (options.type) {
    case FilterType::kKalman:
      return std::make_unique<KalmanFilter<Motion>>(motion, mean, covariance);
    case FilterType::kExtendedKalman:
      return std::make_unique<ExtendedKalmanFilter<Motion>>(motion, mean, covariance);
    case FilterType::kUnscentedKalman:
      return std::make_unique<UnscentedKalmanFilter<Motion>>(motion, mean, covariance);
    case FilterType::kParticle:
      return std::make_unique<ParticleFilter<Motion>>(motion, mean, covariance, options.particle);
  }
  FOA_CHECK(false) << "unknown filter type " << static_cast<int>(options.type);
  return nullptr;
}

}  // namespace

const char* FilterTypeName(FilterType type) {
  switch (type) {
    case FilterType::kKalman:
      return "kalman";
    case FilterType::kExtendedKalman:
      return "ekf";
    case FilterType::kUnscentedKalman:
      return "ukf";
    case FilterType::kParticle:
      return "particle";
  }
  return "unknown";
}

const char* MotionTypeName(MotionType motion) {
  switch (motion) {
    case MotionType::kRandomWalk:
      return "random-walk";
    case MotionType::kConstantVelocity:
      return "constant-velocity";
  }
  return "unknown";
}

bool FilterOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (!std::isfinite(process_noise) || !(process_noise >= 0)) {
    return fail("process_noise: must be finite and >= 0");
  }
  if (!std::isfinite(initial_speed_sigma) || !(initial_speed_sigma > 0)) {
    return fail("initial_speed_sigma: must be finite and > 0");
  }
  if (type == FilterType::kParticle) {
    std::string particle_why;
    if (!particle.IsValid(&particle_why)) {
      if (why != nullptr) *why = "particle." + particle_why;
      return false;
    }
  }
  return true;
}

std::unique_ptr<Filter> MakeFilter(const FilterOptions& options, const TargetBelief& initial) {
  std::string why;
  FOA_CHECK(options.IsValid(&why)) << why;
  FOA_CHECK(initial.IsValid(&why)) << why;
  FOA_CHECK(initial.covariance.has_value()) << "the initial belief needs a covariance";
  const Mat2& position_covariance = *initial.covariance;
  if (options.motion == MotionType::kRandomWalk) {
    return MakeFilterFor(options, RandomWalk{options.process_noise}, initial.mean,
                         position_covariance);
  }
  ConstantVelocity::State mean = ConstantVelocity::State::Zero();
  mean.head<2>() = initial.mean;
  ConstantVelocity::StateMatrix covariance = ConstantVelocity::StateMatrix::Zero();
  covariance.topLeftCorner<2, 2>() = position_covariance;
  covariance.bottomRightCorner<2, 2>() =
      options.initial_speed_sigma * options.initial_speed_sigma * Mat2::Identity();
  return MakeFilterFor(options, ConstantVelocity{options.process_noise}, mean, covariance);
}

}  // namespace foa::filters
