# Part 1 of the team: ball model, world model, phase-1 decision makers, skills, connection.
add_library(agent_world_fixtures STATIC fixture_ball_track.cpp)
target_link_libraries(agent_world_fixtures PUBLIC soccer protocol)
target_compile_definitions(agent_world_fixtures PRIVATE
  SCORPIUS_FIXTURE_DIR="${SCORPIUS_FIXTURE_DIR}")

scorpius_test(agent_world_tests
  SOURCES
    ball_model_test.cpp
    decide_scenarios_test.cpp
    params_and_say_test.cpp
    localisation_test.cpp
    skills_test.cpp
    shoot_heights_test.cpp
    elevation_search_test.cpp
    server_profile_body_test.cpp
  DEPS agent agent_world_fixtures)

# Skills in the embedded simulation (links sim/, which agent/ itself never does).
scorpius_test(agent_world_sim_tests
  SOURCES
    sim_harness.cpp
    sim_skills_test.cpp
    shooting_lab_test.cpp
    team_profile_sim_test.cpp
  DEPS agent sim)

# Reproduces the paper's Fig. 1 from the real monitor fixture: docs/figures/ball_prediction.png.
add_executable(ball_prediction_figure ball_prediction_figure.cpp)
target_link_libraries(ball_prediction_figure PRIVATE agent_world_fixtures PNG::PNG)

# The ball trajectory table (soccer/ball_trajectory.h) against the closed-form model and the
# real fixtures.
scorpius_test(agent_world_trajectory_tests
  SOURCES ball_trajectory_test.cpp
  DEPS agent agent_world_fixtures)

# canShootToPosition's power search against the former bisection, bit for bit.
scorpius_test(agent_world_power_search_tests
  SOURCES power_search_test.cpp
  DEPS agent)

# The closed-form flight bounds behind canShootToPosition's exact skips, against the model.
scorpius_test(agent_world_flight_bounds_tests
  SOURCES flight_bounds_test.cpp
  DEPS agent)
