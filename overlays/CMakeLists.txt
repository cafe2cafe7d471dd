# overlays/: Frame + DecisionTraces + RoboViz drawings -> DrawList. May use: soccer, render_draw_list.
add_library(overlays INTERFACE)
target_link_libraries(overlays INTERFACE soccer render_draw_list)
