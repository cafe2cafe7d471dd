# Parse benchmark: 22-robot monitor stream into Frames vs a raw byte scan; one line of JSON.
scorpius_bench(parse SOURCES parse_bench.cpp stream_synth.cpp percept_bench.cpp DEPS protocol soccer sim)
