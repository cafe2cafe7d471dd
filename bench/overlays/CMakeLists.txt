# Overlay benchmark (scripts/bench overlays): buildOverlays per frame, and the render pipeline
# with and without overlays. Shares the tests' hand-built scene. Ends with one line of JSON.
scorpius_bench(overlays SOURCES overlays_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/overlays/overlay_scene.cpp
  DEPS overlays render render_io soccer)
target_include_directories(bench_overlays PRIVATE ${PROJECT_SOURCE_DIR}/tests/overlays)
