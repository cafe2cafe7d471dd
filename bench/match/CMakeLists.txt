# Match benchmark: a full seeded embedded match (scorpius v baseline, no rendering) through the
# monitor library's EmbeddedMatch, against the server alone in the same run. Run: scripts/bench match
scorpius_bench(match SOURCES match_bench.cpp DEPS monitor)
