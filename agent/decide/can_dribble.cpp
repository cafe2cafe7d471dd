#include "agent/decide/can_dribble.h"

#include <cmath>
#include <limits>

#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"

namespace scorpius::agent {

DribbleTrace canDribble(const WorldModel& wm, double direction_rad, const AgentParams& p) {
  DribbleTrace out;
  out.evaluated = true;
  out.direction_rad = direction_rad;
  out.halfAngle_rad = p.dribble.secureDribbleAngle_rad;
  out.secureDistance_m = p.dribble.secureDribbleDistance_m;
  if (!wm.ball.known()) {
    out.refusal = Refusal::NoBall;
    return out;
  }
  out.apex_m = wm.ballPos();
  for (const auto& o : wm.opponents) {
    const Eigen::Vector2d r = o.pos_m - out.apex_m;
    const double off = std::abs(wrapAngle(std::atan2(r.y(), r.x()) - direction_rad));
    if (r.norm() <= out.secureDistance_m && off <= out.halfAngle_rad) {
      out.opponentsInCone.push_back(o.id);
    }
  }
  const BallState kicked =
      launchedBall(out.apex_m, direction_rad, 0.0, p.dribble.dribbleKickPower, p);
  const double roll =
      ball::timeUntilSpeedBelow(kicked, p.dribble.maxBallControllableSpeed_mps, p.ballModel);
  out.t1_s = p.body.kickDelay_s + roll;
  out.predictedBall_m = ball::predict(kicked, roll, p.ballModel).pos_m.head<2>();
  // Who is nearest the ball after t1, everyone running at MaxSpeed towards it?
  const double run = travelDistance(out.t1_s, p.body);
  auto leftAfter = [&](const Eigen::Vector2d& from) {
    return std::max(0.0, (out.predictedBall_m - from).norm() - run);
  };
  double best = leftAfter(wm.me.pos_m);
  out.nearestAfterT1 = wm.self;
  for (const auto& o : wm.opponents) {
    const double left = leftAfter(o.pos_m + o.vel_mps * p.players.reaction_s);
    if (left < best) {
      best = left;
      out.nearestAfterT1 = o.id;
    }
  }
  out.refusal = !out.opponentsInCone.empty()    ? Refusal::OpponentInCone
                : out.nearestAfterT1 == wm.self ? Refusal::Accepted
                                                : Refusal::NotNearestAfterT1;
  out.ok = out.refusal == Refusal::Accepted;
  return out;
}

}  // namespace scorpius::agent
