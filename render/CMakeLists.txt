# render/: DrawList (header-only target render_draw_list), OSMesa context, GL scene renderer,
# text, models, PNG sink. May use: soccer.
add_library(render_draw_list INTERFACE)
target_include_directories(render_draw_list INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(render_draw_list INTERFACE Eigen3::Eigen)
add_library(render INTERFACE)
target_link_libraries(render INTERFACE soccer render_draw_list)
