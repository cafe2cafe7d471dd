# monitor/: the composition root and the `scorpius` executable. May use: everything.
add_library(monitor STATIC
  tcp_connection.cpp
  frame_selection.cpp
  frame_json.cpp
  stop_signals.cpp
  file_source.cpp
  live_source.cpp
  render_loop.cpp
  render_cli_options.cpp
  run_report.cpp
  cmd_compare.cpp
  cmd_replay.cpp
  cmd_monitor.cpp
  cmd_dump.cpp
  cmd_serve.cpp
  sim_setup.cpp
  match_stats.cpp
  match_report.cpp
  embedded_match.cpp
  progress_bar.cpp
  cmd_match.cpp
  overlay_setup.cpp
  team_spec.cpp
  roboviz_receiver.cpp
  trace_receiver.cpp)
target_include_directories(monitor PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(monitor PRIVATE SCORPIUS_ASSET_DIR="${SCORPIUS_ASSET_DIR}")
target_link_libraries(monitor PUBLIC soccer protocol render overlays sim agent CLI11::CLI11
  nlohmann_json::nlohmann_json Threads::Threads)

add_executable(scorpius main.cpp)
target_link_libraries(scorpius PRIVATE monitor)
