# Overlay tests: DrawList content, golden images through the real renderer (tests/golden/overlays/,
# regenerate with SCORPIUS_REGEN_GOLDENS=1), RoboViz and trace formats, the UDP receivers.
# The receivers' two sources are compiled in directly so the test does not link all of monitor.
add_library(overlay_test_scene STATIC overlay_scene.cpp roboviz_samples.cpp)
target_link_libraries(overlay_test_scene PUBLIC overlays protocol soccer)

scorpius_test(overlays_tests
  SOURCES overlay_golden.cpp build_overlays_test.cpp roboviz_test.cpp trace_codec_test.cpp
          overlays_golden_test.cpp
          ${PROJECT_SOURCE_DIR}/monitor/roboviz_receiver.cpp
          ${PROJECT_SOURCE_DIR}/monitor/trace_receiver.cpp
          ${PROJECT_SOURCE_DIR}/tests/render/lsan_suppressions.cpp  # OSMesa's one-off state
  DEPS overlay_test_scene overlays protocol render render_io soccer)
