# The geometric preconditions (line or circle placement), sensor triples and
# the huge-page allocator shared by the line and circle assigners.
foa_add_plugin(NAME geometric
  SOURCES huge_page_allocator.cc precondition.cc sensor_triple.cc
  TESTS geometric_test.cc)
