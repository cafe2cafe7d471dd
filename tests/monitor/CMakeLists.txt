scorpius_test(monitor_tests
  SOURCES fixture_server.cpp test_helpers.cpp file_source_test.cpp render_loop_test.cpp
          live_source_test.cpp frame_json_test.cpp cli_test.cpp match_test.cpp
          team_spec_test.cpp
  DEPS monitor)
target_compile_definitions(monitor_tests PRIVATE SCORPIUS_EXE="$<TARGET_FILE:scorpius>")
add_dependencies(monitor_tests scorpius)
scorpius_test(report_tests SOURCES test_helpers.cpp report_test.cpp report_cli_test.cpp DEPS monitor)
target_compile_definitions(report_tests PRIVATE SCORPIUS_EXE="$<TARGET_FILE:scorpius>")
add_dependencies(report_tests scorpius)

# Tournaments: statistics on hand-computed values, the pipeline through the real binary.
scorpius_test(tournament_tests
  SOURCES test_helpers.cpp statistics_test.cpp tournament_test.cpp
  DEPS monitor)
target_compile_definitions(tournament_tests PRIVATE SCORPIUS_EXE="$<TARGET_FILE:scorpius>"
  RESULTS_FIGURES_EXE="$<TARGET_FILE:results_figures>")
add_dependencies(tournament_tests scorpius results_figures)
# Our team over the network (TCP agent ports, team, match --connect) and RoboViz output.
scorpius_test(monitor_net_tests
  SOURCES test_helpers.cpp team_tcp_test.cpp roboviz_emitter_test.cpp
  DEPS monitor)
target_compile_definitions(monitor_net_tests PRIVATE SCORPIUS_EXE="$<TARGET_FILE:scorpius>")
add_dependencies(monitor_net_tests scorpius)
# Reliability: faults with the real binary in a child process (disk full, stop signals, a cut
# log) and the RoboViz rate limit.
scorpius_test(monitor_reliability_tests
  SOURCES test_helpers.cpp child_process.cpp fault_test.cpp roboviz_rate_test.cpp
  DEPS monitor)
target_compile_definitions(monitor_reliability_tests PRIVATE SCORPIUS_EXE="$<TARGET_FILE:scorpius>")
add_dependencies(monitor_reliability_tests scorpius)
# results_figures RUN_DIR OUT_DIR [SWEEP_RUN_DIR...]: the charts of docs/results.md (run by
# scripts/results).
add_executable(results_figures results_figures.cpp
  ${PROJECT_SOURCE_DIR}/tests/agent/plot/chart.cpp ${PROJECT_SOURCE_DIR}/tests/agent/plot/png_canvas.cpp)
target_include_directories(results_figures PRIVATE ${PROJECT_SOURCE_DIR}/tests/agent/plot)
target_link_libraries(results_figures PRIVATE monitor PNG::PNG Freetype::Freetype)
