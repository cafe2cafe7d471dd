#pragma once
// The referee stage of step(): play modes, goals (the whole ball over the line), kick-ins,
// corner kicks, goal kicks, kick-off, goal pause, half time and GameOver, with opponents kept at
// FreeKickDistance during restarts (simspark-protocols.md section 6; differences in
// docs/simulation.md).

#include <span>
#include <vector>

#include "sim/sim_state.h"

namespace scorpius::sim {

// Called after physics with the slots that touched the ball in this step (ascending).
void updateReferee(const SimParams& params, SimState& state, std::span<const AgentSlot> touched,
                   std::vector<SimEvent>& events);

// Trainer-level changes (monitor commands), also used by the referee itself.
void setPlayMode(const SimParams& params, SimState& state, PlayMode mode,
                 std::vector<SimEvent>& events);
void placeBall(const SimParams& params, SimState& state, const Eigen::Vector3d& pos_m,
               const Eigen::Vector3d& vel_mps = Eigen::Vector3d::Zero());
// The restart that follows the ball leaving the field at `ball` after a touch by `lastTouch`.
PlayMode restartAfterOut(const SimParams& params, const Eigen::Vector3d& ball, Side lastTouch);
// Where the ball is placed for that restart.
Eigen::Vector3d restartSpot(const SimParams& params, PlayMode restart, const Eigen::Vector3d& ball);

}  // namespace scorpius::sim
