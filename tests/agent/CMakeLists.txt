# agent/ tests: fuzzy engines against the real rule bases in assets/fuzzy/, formations from
# assets/formations/, strategy, positioning and ball ownership.
scorpius_test(agent_fuzzy_test
  SOURCES
    fuzzy_engine_test.cpp
    lookup_surface_test.cpp
    pass_type_engine_test.cpp
    positioning_engine_test.cpp
    strategy_engine_test.cpp
  DEPS agent)

scorpius_test(agent_strategy_test
  SOURCES
    ball_ownership_test.cpp
    formation_test.cpp
    strategic_area_test.cpp
  DEPS agent nlohmann_json::nlohmann_json)

# agent_fuzzy_figures <out-dir>: renders docs/figures/ from the real rule bases and formations
# (regenerate with: build/tests/agent/agent_fuzzy_figures docs/figures). The test runs it into
# the build tree so a broken plotter or rule base shows up in CTest.
add_executable(agent_fuzzy_figures
  plot/chart.cpp plot/figures.cpp plot/fuzzy_figures.cpp plot/png_canvas.cpp)
target_link_libraries(agent_fuzzy_figures PRIVATE agent PNG::PNG Freetype::Freetype)
target_compile_definitions(agent_fuzzy_figures PRIVATE SCORPIUS_ASSET_DIR="${SCORPIUS_ASSET_DIR}")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/tests/agent_figures)
add_test(NAME agent_fuzzy_figures
  COMMAND agent_fuzzy_figures ${PROJECT_BINARY_DIR}/tests/agent_figures)
