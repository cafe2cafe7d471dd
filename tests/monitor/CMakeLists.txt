scorpius_test(monitor_tests
  SOURCES fixture_server.cpp test_helpers.cpp file_source_test.cpp render_loop_test.cpp
          live_source_test.cpp frame_json_test.cpp cli_test.cpp match_test.cpp
          team_spec_test.cpp
  DEPS monitor)
target_compile_definitions(monitor_tests PRIVATE SCORPIUS_EXE="$<TARGET_FILE:scorpius>")
add_dependencies(monitor_tests scorpius)
