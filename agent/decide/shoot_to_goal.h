#pragma once
// DM "shoot to goal" (paper §III, Fig. 4): the goal mouth quantised into n targets; for each,
// "shoot to position" at full power and dt = Tg - (Tb + Tr), where Tb is the ball's time to the
// point of its path the goalie reaches soonest relative to the ball, Tg the goalie's time to
// that point and Tr our time to get behind the ball. A positive dt beats the goalie.

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

// Tg when no goalie is known: the goal is empty, any reachable target scores.
inline constexpr double kNoGoalieTime_s = 99.0;

[[nodiscard]] ShootTrace shootToGoal(const WorldModel& wm, const AgentParams& p);

}  // namespace scorpius::agent
