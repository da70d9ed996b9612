// The statistics of a campaign's summary (docs/campaigns.md): the mean of a
// figure over a grid point's seeds with its 95% confidence interval, and
// the same of the paired difference of two strategies.
//
//   std::vector<double> tracks = {7.1, 7.4, 6.9};
//   foa::simulation::MeanInterval interval = foa::simulation::IntervalOfMean(tracks);
//   // interval.mean 7.133, interval.low 6.51, interval.high 7.76
//
// The interval is Student's t: mean +- t(0.975, n - 1) s / sqrt(n), s the
// sample standard deviation (divided by n - 1). It covers the true mean
// with probability 0.95 when the samples are independent and normal, and
// approximately so for other distributions as n grows (the central limit
// theorem); the seeds of a campaign make them independent. Paired: the
// strategies of one cell track the same world (its seed), so their
// difference per seed is one sample, and its interval is far narrower than
// the two intervals' overlap suggests (docs/campaigns.md).
//
// Warnings:
//  1. With n = 1 the standard deviation and the interval are undefined:
//     NaN (null in JSON). With n = 0 the mean is NaN too.
//  2. The samples must be finite (a FOA_CHECK).
#pragma once

#include <span>

namespace foa::simulation {

struct MeanInterval {
  long long n = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;  // of the samples, divided by n - 1
  double low = 0.0;                 // the interval [low, high] about the mean
  double high = 0.0;
};

// The quantile of Student's t distribution of `degrees_of_freedom` (> 0) at
// probability p in (0, 1).
double StudentTQuantile(double p, double degrees_of_freedom);

// The mean of `samples` and its two-sided `confidence` interval.
MeanInterval IntervalOfMean(std::span<const double> samples, double confidence = 0.95);

}  // namespace foa::simulation
