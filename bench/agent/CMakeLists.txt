# bench_agent: fuzzylite inference vs the sampled lookup surface, per call (scripts/bench agent).
scorpius_bench(agent SOURCES fuzzy_inference_bench.cpp DEPS agent)
