#pragma once
// A realistic 22-robot monitor stream built from the real 6-robot capture: the full state of
// message 275 and the deltas 276-299, with every robot container replicated to 11 per side
// (unums rewritten in the materials, bodies shifted so they stand apart). It keeps the real
// server's bytes, spacing and number forms, and sparkmonitor.log's cadence: a full state
// followed by 15 deltas.

#include <string>
#include <vector>

#include "soccer/result.h"

namespace scorpius::bench {

struct SynthStream {
  std::vector<std::string> messages;
  std::size_t bytes = 0;
  std::size_t fullBytes = 0;   // size of one full state
  std::size_t deltaBytes = 0;  // mean size of a delta
};

// `cycles` repetitions of one full state + 15 deltas.
Result<SynthStream> makeTwentyTwoRobotStream(const std::string& fixtureDir, int cycles);

}  // namespace scorpius::bench
