foa_add_plugin(NAME metrics
  SOURCES bearing_gdop_metric.cc expected_posterior_metric.cc particle_expected_metric.cc
          posterior_metrics.cc range_gdop_metric.cc stereo_metric.cc
  TESTS metrics_test.cc covariance_metrics_test.cc)
