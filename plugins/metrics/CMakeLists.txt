foa_add_plugin(metrics
  bearing_gdop_metric.cc
  posterior_metrics.cc
  range_gdop_metric.cc
  stereo_metric.cc
)
