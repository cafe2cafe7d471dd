# Render benchmark: render only, encode only, whole pipeline; ends with one line of JSON.
scorpius_bench(render SOURCES render_bench.cpp ${PROJECT_SOURCE_DIR}/tests/render/test_scenes.cpp
  DEPS render render_io soccer Threads::Threads)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
