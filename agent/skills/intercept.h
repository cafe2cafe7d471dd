#pragma once
// Intercepting the predicted ball: the first point of the ball's predicted path (ball model,
// soccer/ball_model.h) that we can reach no later than the ball does, instead of the point
// where it has slowed down (which a fast ball passes long after an opponent took it).

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"

namespace scorpius::agent {

struct Interception {
  Eigen::Vector2d point_m = Eigen::Vector2d::Zero();  // own-side frame
  double time_s = 0.0;                                // when the ball gets there
  bool reachable = false;  // false: the fallback (the ball does not pass in reach in time)
};

// Scans the next horizon_s of the ball's path in steps of step_s.
[[nodiscard]] Interception interceptBall(const WorldModel& wm, const AgentParams& p,
                                         const Eigen::Vector2d& fallback_m, double horizon_s = 3.0,
                                         double step_s = 0.08);

}  // namespace scorpius::agent
