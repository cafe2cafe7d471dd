# protocol/: SimSpark wire formats. May use: soccer (and zlib for sparkmonitor.log.gz).
scorpius_library(protocol
  SOURCES
    sexpr_number.cpp
    sexpr_reader.cpp
    sexpr.cpp
    sexpr_writer.cpp
    framing.cpp
    scene_graph.cpp
    scene_frame.cpp
    monitor_predicates.cpp
    monitor_decoder.cpp
    capture_reader.cpp
    sparkmonitor_log.cpp
    monitor_scene_spec.cpp
    monitor_encoder.cpp
  PUBLIC_DEPS soccer
  PRIVATE_DEPS ZLIB::ZLIB)

# Further sources of this library (one line each), e.g. the agent messages:
# target_sources(protocol PRIVATE agent_x.cpp)
target_sources(protocol PRIVATE agent_effectors.cpp)
target_sources(protocol PRIVATE agent_percept_reader.cpp)
target_sources(protocol PRIVATE agent_percept_writer.cpp)
target_sources(protocol PRIVATE roboviz_wire.cpp roboviz_encoder.cpp roboviz_scene.cpp)
target_sources(protocol PRIVATE trace_codec.cpp)
target_sources(protocol PRIVATE fixed_number.cpp wire_image.cpp agent_port.cpp)
