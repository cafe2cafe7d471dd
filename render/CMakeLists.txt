# render/: DrawList (header-only target render_draw_list), OSMesa context, GL scene renderer,
# text, models, PNG sink. May use: soccer.
add_library(render_draw_list INTERFACE)
target_include_directories(render_draw_list INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(render_draw_list INTERFACE Eigen3::Eigen)

# GL-free pieces: PNG, atomic files, the frame sink, image comparison, cameras. Tools such as
# `scorpius compare` link this without pulling in OSMesa. libdeflate (libdeflate-dev) compresses
# the None/Up frames whole, about twice as fast as zlib's stream (png_rows.h).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# ISA-L (libisal-dev) compresses the frames of the fast levels 1-3, four to six times faster
# than libdeflate's fastest level (png_rows.h).
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
scorpius_library(render_io
  SOURCES png_writer.cpp png_rows.cpp atomic_write.cpp frame_sink.cpp image_compare.cpp camera.cpp
  PUBLIC_DEPS soccer render_draw_list Threads::Threads
  PRIVATE_DEPS PNG::PNG ZLIB::ZLIB PkgConfig::LIBDEFLATE PkgConfig::ISAL)

# The GL renderer. Only OSMesa provides gl*: never link libGL (glvnd dispatches to GLX).
scorpius_library(render
  SOURCES osmesa_context.cpp gl_program.cpp gl_framebuffer.cpp mesh_library.cpp
          vertex_batch.cpp font_atlas.cpp overlay_tessellator.cpp field_mesh.cpp
          scene_instances.cpp scene_labels.cpp screen_compositor.cpp convex_fan.cpp screen_tiles.cpp
          ground_overlays.cpp cpu_passes.cpp
          renderer.cpp
  PUBLIC_DEPS soccer render_draw_list render_io Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::OSMESA Freetype::Freetype assimp::assimp Threads::Threads)
target_compile_definitions(render PRIVATE GL_GLEXT_PROTOTYPES=1)
