# LEMON 1.3.1's headers do not compile as C++20 (its ArrayMap calls
# std::allocator::construct and destroy, removed in C++20), but they do as
# C++17. So the one LEMON call lives in lemon_matching.cc, behind a header
# of plain std::vector (no foa header: those use C++20's std::span), built
# as C++17 into an object library whose objects go into the plugin. An
# object library, rather than a static one, leaves nothing extra to install
# or export. LEMON is used header-only.
add_library(foa_lemon_matching OBJECT lemon_matching.cc)
set_target_properties(foa_lemon_matching PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(foa_lemon_matching PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
foa_set_warnings(foa_lemon_matching)

foa_add_plugin(NAME match_assign
  SOURCES match_assign_assigner.cc $<TARGET_OBJECTS:foa_lemon_matching>
  DEPENDS foa_plugin_line
  TESTS match_assign_assigner_test.cc
  TEST_LIBS foa_plugin_exact foa_plugin_metrics)
