foa_add_plugin(metrics
  bearing_gdop_metric.cc
  expected_posterior_metric.cc
  particle_expected_metric.cc
  posterior_metrics.cc
  range_gdop_metric.cc
  stereo_metric.cc
)
