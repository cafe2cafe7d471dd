scorpius_bench(decide SOURCES decide_bench.cpp DEPS agent)
