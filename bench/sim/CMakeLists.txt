# Simulation benchmark: cycles/s of the embedded server with 22 in-process agents that only send
# (syn), against step() alone; one line of JSON. Run: scripts/bench sim
scorpius_bench(sim SOURCES sim_bench.cpp DEPS sim protocol soccer)
