#pragma once
// Mark (paper §II.B.2): go to the marking point the DM chose, MarkSecureDistance from the
// opponent, between him and the ball (mark player) or our goal (mark ball); states Approach
// and Hold (within kHold_m of the point).

#include <vector>

#include "agent/decide/agent_params.h"
#include "agent/skills/action.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

// Recomputes the point from the opponent's current belief each cycle; false when the opponent
// is no longer known (the caller picks another).
bool markOpponent(const WorldModel& wm, const MarkTrace& mark, const AgentParams& p, Action& a,
                  std::vector<SkillTrace>& path);

}  // namespace scorpius::agent
