# protocol/: SimSpark wire formats. May use: soccer.
add_library(protocol INTERFACE)
target_link_libraries(protocol INTERFACE soccer)
