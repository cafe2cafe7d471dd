#pragma once
// Monitor (trainer) commands of rcssserver3d 0.7.3 (simspark-protocols.md section 3.8), applied
// to the embedded match between cycles: (kickOff Left|Right), (playMode Name), (dropBall),
// (ball (pos x y z)(vel x y z)), (agent (team Left|Right)(unum n)(pos x y z)|(move x y z rot)
// |(battery b)), (reqfullstate). Several may share one message.

#include <string_view>
#include <vector>

#include "sim/sim_state.h"

namespace scorpius::sim {

struct TrainerOutcome {
  bool fullStateRequested = false;  // (reqfullstate): the sender's next message is an RSG
  int applied = 0;
};

// Applies every command of the message, or none when one is bad (the error names the byte).
Result<TrainerOutcome> applyTrainerCommands(const SimParams& params, SimState& state,
                                            std::string_view message, std::vector<SimEvent>& events,
                                            std::string_view source = "monitor command");

}  // namespace scorpius::sim
