# sim/: the embedded sphere-agent server. May use: soccer, protocol (and ODE).
add_library(sim INTERFACE)
target_link_libraries(sim INTERFACE soccer protocol)
