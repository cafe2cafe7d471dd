#pragma once
// Say (paper §II.B.2, information broadcasting and alerting): each player speaks in its own
// cycle slot so teammates' messages do not crowd the hear capacity. The goalie alerts the
// defenders about opponents near our goal (Fig. 2); everyone else shares the ball it sees,
// its own position and whom it marks (say_codec.h).

#include <optional>
#include <string>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"

namespace scorpius::agent {

[[nodiscard]] std::optional<std::string> chooseSay(const WorldModel& wm, int markingUnum,
                                                   const AgentParams& p);

}  // namespace scorpius::agent
