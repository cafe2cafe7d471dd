#pragma once
// Pan-tilt object finding (paper §II.B.2, Fig. 2): while the ball is seen, keep it in the
// centre of the view; when it is lost, pan by MaxPanAngle towards where it was last seen.
// The caller must pass the command on to WorldEstimator::notePanTilt.

#include <vector>

#include "agent/decide/agent_params.h"
#include "agent/skills/action.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

enum class FindBallState { Track, Search };

FindBallState findBall(const WorldModel& wm, const AgentParams& p, Action& a,
                       std::vector<SkillTrace>& path);

}  // namespace scorpius::agent
