# The geometric preconditions (line or circle placement) and sensor triples
# shared by the line and circle assigners.
foa_add_plugin(NAME geometric
  SOURCES precondition.cc sensor_triple.cc
  TESTS geometric_test.cc)
