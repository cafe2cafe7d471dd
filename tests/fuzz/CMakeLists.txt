# tests/fuzz/: libFuzzer targets, one per parser of untrusted bytes (docs/reliability.md).
# Built only with -DSCORPIUS_FUZZ=ON and clang, in a build folder of their own (scripts/fuzz):
# soccer and protocol get coverage instrumentation plus ASan and UBSan; nothing else is built.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SCORPIUS_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

set(SCORPIUS_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
foreach(lib soccer protocol)
  target_compile_options(${lib} PRIVATE ${SCORPIUS_FUZZ_FLAGS})
endforeach()

add_custom_target(fuzz_all)
# scorpius_fuzz_target(name): fuzz_<name> from <name>_fuzz.cpp, linked with libFuzzer's main.
function(scorpius_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined
                                              -fno-sanitize-recover=undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE protocol ZLIB::ZLIB)
  add_dependencies(fuzz_all fuzz_${name})
endfunction()

scorpius_fuzz_target(sexpr)
scorpius_fuzz_target(monitor)
scorpius_fuzz_target(percept)
scorpius_fuzz_target(effectors)
scorpius_fuzz_target(roboviz)
scorpius_fuzz_target(trace)
scorpius_fuzz_target(sparkmonitor_log)

# The seed corpora, made from shared/fixtures at run time (nothing binary is kept in git).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_compile_options(fuzz_make_seeds PRIVATE ${SCORPIUS_FUZZ_FLAGS})
target_link_options(fuzz_make_seeds PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(fuzz_make_seeds PRIVATE protocol ZLIB::ZLIB)
add_dependencies(fuzz_all fuzz_make_seeds)
