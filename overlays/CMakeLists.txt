# overlays/: Frame + DecisionTraces + RoboViz drawings -> DrawList. May use: soccer, render_draw_list.
scorpius_library(overlays
  SOURCES layer.cpp theme.cpp ball_path_history.cpp build_overlays.cpp team_layers.cpp
          decision_layers.cpp scene_layers.cpp
  PUBLIC_DEPS soccer render_draw_list)
