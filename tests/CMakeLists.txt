# Tests: one GoogleTest executable per folder under test, registered with CTest.
include(GoogleTest)
# scorpius_test(name SOURCES ... DEPS ...)
function(scorpius_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    SCORPIUS_FIXTURE_DIR="${SCORPIUS_FIXTURE_DIR}"
    SCORPIUS_ASSET_DIR="${SCORPIUS_ASSET_DIR}"
    SCORPIUS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SCORPIUS_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SCORPIUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    $<$<BOOL:${SCORPIUS_SANITIZE}>:SCORPIUS_SANITIZED=1>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(folder soccer protocol render overlays sim agent agent_world agent_team monitor architecture)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
