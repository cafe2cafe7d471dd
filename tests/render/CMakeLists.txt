# Render tests: one executable; golden tests render many frames per process (start-up costs
# 130-150 ms, rendering-stack.md 2.6). Goldens live in tests/golden/render/.
add_library(render_test_scenes STATIC test_scenes.cpp)
target_link_libraries(render_test_scenes PUBLIC render render_draw_list soccer)
target_compile_definitions(render_test_scenes PRIVATE SCORPIUS_ASSET_DIR="${SCORPIUS_ASSET_DIR}")

add_executable(render_preview render_preview.cpp)
target_link_libraries(render_preview PRIVATE render_test_scenes)

scorpius_test(render_tests
  SOURCES golden_support.cpp golden_test.cpp renderer_test.cpp png_test.cpp frame_sink_test.cpp
          image_compare_test.cpp camera_test.cpp nao_golden_test.cpp draw_list_test.cpp
          overlay_tessellator_test.cpp png_stream_test.cpp screen_compositor_test.cpp
          ground_overlays_test.cpp screen_tiles_test.cpp cpu_ground_test.cpp span_blend_test.cpp
          convex_fan_test.cpp gl_framebuffer_test.cpp deferred_finish_test.cpp
          lsan_suppressions.cpp
  DEPS render render_io render_test_scenes soccer protocol nlohmann_json::nlohmann_json PNG::PNG
       ZLIB::ZLIB)
