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
# Reports: snapshot, contact sheet, video (docs/reports.md).
target_sources(monitor PRIVATE report_source.cpp report_render.cpp event_finder.cpp
  text_raster.cpp contact_sheet.cpp video_writer.cpp cmd_snapshot.cpp cmd_contact_sheet.cpp
  cmd_video.cpp)
target_link_libraries(monitor PRIVATE Freetype::Freetype)
# Our team over the network: TCP agent ports, `scorpius team`, `match --connect`, RoboViz out.
target_sources(monitor PRIVATE tcp_agent_port.cpp handshake_port.cpp trace_sender.cpp
  roboviz_emitter.cpp team_outputs.cpp connected_match.cpp cmd_team.cpp)
# Tournaments: seeded matches in parallel, statistics, merge and the results report.
target_sources(monitor PRIVATE statistics.cpp tournament_record.cpp tournament_play.cpp
  tournament_summary.cpp tournament_report.cpp tournament_processes.cpp cmd_tournament.cpp)
# The RoboViz sender's datagram rate limit (whole frames).
target_sources(monitor PRIVATE send_budget.cpp)
# Every file that registers command-line options parses CLI11, a header-only library that costs
# about 6 s of compile time per file; two unity groups parse it twice instead of 18 times (CI
# time). Their file-local helpers must therefore have names distinct within the group.
set(cli_group_a cmd_compare.cpp cmd_replay.cpp cmd_monitor.cpp cmd_dump.cpp cmd_serve.cpp
  cmd_match.cpp cmd_team.cpp cmd_tournament.cpp)
set(cli_group_b render_cli_options.cpp overlay_setup.cpp report_source.cpp report_render.cpp
  video_writer.cpp cmd_snapshot.cpp cmd_contact_sheet.cpp cmd_video.cpp)
set_source_files_properties(${cli_group_a} PROPERTIES UNITY_GROUP cli_a)
set_source_files_properties(${cli_group_b} PROPERTIES UNITY_GROUP cli_b)
set_target_properties(monitor PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
