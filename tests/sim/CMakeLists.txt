# Tests of sim/ (and of the agent messages in protocol/agent_*, written by the sim helper).
scorpius_test(sim_tests
  SOURCES
    physics_test.cpp
    effectors_test.cpp
    agent_messages_test.cpp
    perceptors_test.cpp
    referee_test.cpp
    determinism_test.cpp
    gateway_test.cpp
    match_log_test.cpp
    scene_file_test.cpp
    flood_test.cpp
    referee_restart_test.cpp
    ball_model_calibration_test.cpp
    percept_stream_test.cpp
    percept_reuse_test.cpp
    wire_image_test.cpp
  DEPS sim protocol)
