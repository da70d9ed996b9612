#include "foa/simulation/campaign_statistics.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

#include "foa/check.h"

namespace foa::simulation {

double StudentTQuantile(double p, double degrees_of_freedom) {
  FOA_CHECK(p > 0.0 && p < 1.0 && degrees_of_freedom > 0.0)
      << "Student t quantile at p " << p << " with " << degrees_of_freedom << " degrees of freedom";
  return boost::math::quantile(boost::math::students_t_distribution<double>(degrees_of_freedom), p);
}

MeanInterval IntervalOfMean(std::span<const double> samples, double confidence) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  MeanInterval interval;
  interval.n = static_cast<long long>(samples.size());
  double sum = 0.0;
  for (double sample : samples) {
    FOA_CHECK(std::isfinite(sample)) << "a campaign figure is not finite: " << sample;
    sum += sample;
  }
  interval.mean = interval.n > 0 ? sum / static_cast<double>(interval.n) : kNaN;
  if (interval.n < 2) {
    interval.standard_deviation = interval.low = interval.high = kNaN;
    return interval;
  }
  // Two passes, so that the squares do not cancel.
  double squares = 0.0;
  for (double sample : samples) squares += (sample - interval.mean) * (sample - interval.mean);
  const double n = static_cast<double>(interval.n);
  interval.standard_deviation = std::sqrt(squares / (n - 1.0));
  const double half_width = StudentTQuantile(0.5 + confidence / 2.0, n - 1.0) *
                            interval.standard_deviation / std::sqrt(n);
  interval.low = interval.mean - half_width;
  interval.high = interval.mean + half_width;
  return interval;
}

}  // namespace foa::simulation
