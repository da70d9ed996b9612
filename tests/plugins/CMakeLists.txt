foa_add_test(NAME metrics_test SOURCES metrics_test.cc LIBS foa_plugin_metrics)
foa_add_test(NAME greedy_assigner_test SOURCES greedy_assigner_test.cc LIBS foa_plugin_greedy)
foa_add_test(NAME two_local_assigner_test SOURCES two_local_assigner_test.cc
             LIBS foa_plugin_two_local)
foa_add_test(NAME exact_assigner_test SOURCES exact_assigner_test.cc LIBS foa_plugin_exact)
foa_add_test(NAME assigner_conformance_test SOURCES assigner_conformance_test.cc
             LIBS foa::plugins)
