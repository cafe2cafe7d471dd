# agent/: the team. May use: soccer, protocol (and fuzzylite).
add_library(agent INTERFACE)
target_link_libraries(agent INTERFACE soccer protocol)
