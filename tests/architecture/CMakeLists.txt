scorpius_test(architecture_tests SOURCES include_edges_test.cpp DEPS soccer)
