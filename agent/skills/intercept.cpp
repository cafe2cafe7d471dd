#include "agent/skills/intercept.h"

#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {

Interception interceptBall(const WorldModel& wm, const AgentParams& p,
                           const Eigen::Vector2d& fallback_m, double horizon_s, double step_s) {
  const BallState& now = wm.ball.state;
  if (now.vel_mps.head<2>().norm() <= p.ballModel.stoppedSpeed_mps) {
    return {wm.ballPos(), 0.0, true};
  }
  // predict(now, t) at every step, with a flying ball's contacts solved once, not per step.
  const ball::Trajectory path(now, p.ballModel);
  for (double t = 0.0; t <= horizon_s; t += step_s) {
    const BallState b = path.at(t);
    if (b.pos_m.z() > p.players.maxInterceptHeight_m) continue;  // it flies over us there
    const Eigen::Vector2d at = b.pos_m.head<2>();
    const double mine = playerTimeTo(wm.me.pos_m, wm.me.vel_mps, at, p.body.kickReach_m, p.body);
    if (mine <= t) return {at, t, true};
  }
  return {fallback_m, horizon_s, false};
}

}  // namespace scorpius::agent
