cmake_minimum_required(VERSION 3.25)
project(scorpius3d VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SCORPIUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SCORPIUS_BUILD_TESTS "Build the test suite" ON)
option(SCORPIUS_BUILD_BENCH "Build the benchmarks" ON)

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)

# Where the monitor finds assets/ and the fixtures at run time when nothing else is said.
set(SCORPIUS_ASSET_DIR "${CMAKE_SOURCE_DIR}/assets")
set(SCORPIUS_FIXTURE_DIR "${CMAKE_SOURCE_DIR}/../shared/fixtures" CACHE PATH
    "Real rcssserver3d captures used by the tests")

# One library target per folder; the edges are exactly those of DESIGN.md section 2.
add_subdirectory(soccer)
add_subdirectory(protocol)
add_subdirectory(render)
add_subdirectory(overlays)
add_subdirectory(sim)
add_subdirectory(agent)
add_subdirectory(monitor)

if(SCORPIUS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCORPIUS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# libFuzzer targets of the parsers (tests/fuzz/, docs/reliability.md): clang only, in a build
# folder of their own; scripts/fuzz configures it and builds just soccer, protocol and fuzz_*.
option(SCORPIUS_FUZZ "Build the libFuzzer targets fuzz_* (needs clang)" OFF)
if(SCORPIUS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
