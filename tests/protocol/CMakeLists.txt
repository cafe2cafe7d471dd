scorpius_test(protocol_tests
  SOURCES
    sexpr_test.cpp
    sexpr_number_test.cpp
    framing_test.cpp
    monitor_sample_test.cpp
    sparkmonitor_log_test.cpp
    sphere_kicks_test.cpp
    monitor_errors_test.cpp
    monitor_encoder_test.cpp
    fuzz_findings_test.cpp
    monitor_limits_test.cpp
    roboviz_limits_test.cpp
  DEPS protocol ZLIB::ZLIB)
