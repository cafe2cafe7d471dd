# soccer/: the shared vocabulary (plain data). Depends on Eigen only.
add_library(soccer INTERFACE)
target_include_directories(soccer INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(soccer INTERFACE Eigen3::Eigen)
