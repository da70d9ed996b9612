#include "foa/filters/gaussian_filter.h"

#include <cmath>
#include <string>

#include "foa/check.h"
#include "internal/linear_algebra.h"

namespace foa::filters {

template <MotionModel Motion>
GaussianFilter<Motion>::GaussianFilter(Motion motion, const State& mean,
                                       const StateMatrix& covariance)
    : motion_(motion), mean_(mean), covariance_(covariance) {
  std::string why;
  FOA_CHECK(motion_.IsValid(&why)) << why;
  FOA_CHECK(mean_.allFinite()) << "the initial mean is not finite";
  FOA_CHECK(internal::IsSymmetricPsd(covariance_))
      << "the initial covariance is not finite symmetric PSD:\n"
      << covariance_;
}

template <MotionModel Motion>
void GaussianFilter<Motion>::Predict(double dt, const ControlInput& control) {
  FOA_CHECK(std::isfinite(dt) && dt >= 0) << "dt = " << dt << "; must be finite and >= 0";
  std::string why;
  FOA_CHECK(control.IsValid(&why)) << why;
  const StateMatrix F = motion_.Transition(dt);
  const typename Motion::InputMatrix G = motion_.InputGain(dt);
  mean_ = F * mean_ + G * control.value;
  covariance_ =
      internal::Symmetrized(StateMatrix(F * covariance_ * F.transpose() + motion_.ProcessNoise(dt) +
                                        G * control.covariance * G.transpose()));
}

template <MotionModel Motion>
TargetBelief GaussianFilter<Motion>::belief() const {
  TargetBelief belief;
  belief.mean = mean_.template head<2>();
  belief.covariance = covariance_.template topLeftCorner<2, 2>();
  return belief;
}

template class GaussianFilter<RandomWalk>;
template class GaussianFilter<ConstantVelocity>;

}  // namespace foa::filters
