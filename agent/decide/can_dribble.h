#pragma once
// DM "dribble" (paper §III, Fig. 7b): no opponent within SecureDribbleDistance inside the cone
// of half-angle SecureDribbleAngle around the dribble direction; then a short kick, the time
// t1 until the ball is slower than MaxBallControllableSpeed, and every opponent plus ourselves
// running at MaxSpeed for t1 towards the ball's position then: we must be the nearest.

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

[[nodiscard]] DribbleTrace canDribble(const WorldModel& wm, double direction_rad,
                                      const AgentParams& p);

}  // namespace scorpius::agent
