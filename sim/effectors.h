#pragma once
// The effector stage of step(): scene, init, beam, drive, kick, pantilt, say, catch and syn with
// the server's clamps, noise and mirroring (simspark-protocols.md sections 5.2 and 5.5), scaled by
// params.profile. Differences from 0.7.3 are listed in docs/simulation.md.

#include <span>
#include <vector>

#include "sim/sim_state.h"

namespace scorpius::sim {

// Applies every command of this cycle in ascending slot order, each agent's in message order.
void applyEffectors(const SimParams& params, SimState& state,
                    std::span<const AgentCommand> commands, std::vector<SimEvent>& events);

// Kick reach test (3-D centre distance and body height), exposed for tests and agents' models.
bool canKick(const SimParams& params, const AgentBody& agent, const BallBody& ball);
bool canCatch(const SimParams& params, const AgentBody& agent, const BallBody& ball);

}  // namespace scorpius::sim
