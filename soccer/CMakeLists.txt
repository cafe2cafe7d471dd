# soccer/: the shared vocabulary (plain data) and the ball motion model. Depends on Eigen only.
add_library(soccer STATIC ball_model.cpp)
target_include_directories(soccer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(soccer PUBLIC Eigen3::Eigen)
