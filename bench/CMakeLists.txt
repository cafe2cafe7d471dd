# Benchmarks: each runs as `scripts/bench <name>` and ends with one line of JSON (DESIGN section 5).
function(scorpius_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE
    SCORPIUS_FIXTURE_DIR="${SCORPIUS_FIXTURE_DIR}" SCORPIUS_ASSET_DIR="${SCORPIUS_ASSET_DIR}")
endfunction()

foreach(name render parse sim agent decide overlays)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/CMakeLists.txt)
    add_subdirectory(${name})
  endif()
endforeach()
add_subdirectory(match)
