#pragma once
// DM "find opponent to mark" (paper §III): the not-marked opponents inside our strategic area
// (an input: the formation code of part 2 computes it), each with our time to its marking point
// at MarkSecureDistance and its threat; the best is the most threatening one we reach soonest.
// An opponent counts as marked when a teammate stands within markedRadius of it or a teammate
// said it marks it.

#include "agent/decide/agent_params.h"
#include "agent/strategy/field_rect.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

// The marking point: between the opponent and the ball (mark player: keep the ball from him)
// or between the opponent and our goal (mark ball: keep him from shooting), at the distance.
[[nodiscard]] Eigen::Vector2d markPoint(const WorldModel& wm, const Eigen::Vector2d& opponent,
                                        MarkMode mode, double distance_m);

[[nodiscard]] MarkTrace findOpponentToMark(const WorldModel& wm, const FieldRect& area,
                                           MarkMode mode, const AgentParams& p);

}  // namespace scorpius::agent
