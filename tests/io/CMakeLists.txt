# nlohmann-json is private to foa::io; the tests link it only to inspect
# the JSON that foa::io writes.
# heap_meter.cc replaces operator new in the tests that bound memory.
foa_add_test(NAME instance_json_test SOURCES instance_json_test.cc heap_meter.cc LIBS foa::io)
foa_add_test(NAME assignment_json_test SOURCES assignment_json_test.cc heap_meter.cc
             LIBS foa::io nlohmann_json::nlohmann_json)
foa_add_test(NAME text_file_test SOURCES text_file_test.cc LIBS foa::io)
foa_add_test(NAME commands_test SOURCES commands_test.cc heap_meter.cc
             LIBS foa::io nlohmann_json::nlohmann_json)
