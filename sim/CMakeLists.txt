# sim/: the embedded sphere-agent server. May use: soccer, protocol (and ODE).
scorpius_library(sim
  SOURCES
    sim_params.cpp
    server_profile.cpp
    physics_world.cpp
    effectors.cpp
    referee.cpp
    perceptors.cpp
    step.cpp
    agent_connection.cpp
    match_server.cpp
    monitor_view.cpp
    trainer_commands.cpp
    tcp_listener.cpp
    monitor_gateway.cpp
    match_log.cpp
  PUBLIC_DEPS soccer protocol
  PRIVATE_DEPS PkgConfig::ODE nlohmann_json::nlohmann_json Threads::Threads)
