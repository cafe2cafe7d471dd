#include "agent/decide/shoot_to_goal.h"

#include <algorithm>
#include <cmath>

#include "agent/decide/can_shoot_to_position.h"
#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"

namespace scorpius::agent {
namespace {

constexpr double kPathStep_m = 0.5;
constexpr double kEnoughDt_s = 0.5;       // a target this safe is as good as any safer one
constexpr double kCentreWeight_s = 0.05;  // dt worth giving up for the middle of the goal
constexpr double kGoalieSearch_m = 4.0;   // an unnumbered keeper: the opponent this near the goal

const PlayerBelief* findGoalie(const WorldModel& wm) {
  if (const PlayerBelief* g = wm.opponentGoalie()) return g;
  const PlayerBelief* best = nullptr;
  for (const auto& o : wm.opponents) {
    const double d = (o.pos_m - wm.theirGoal()).norm();
    if (d < kGoalieSearch_m && (!best || d < (best->pos_m - wm.theirGoal()).norm())) best = &o;
  }
  return best;
}

// Fills Tg, Tb and dt from the path point where the goalie is soonest relative to the ball.
void timeAgainstGoalie(const PlayerBelief* goalie, const BallState& shot, double distance_m,
                       ShootTargetTrace& t, const AgentParams& p) {
  const auto tb = ball::timeToCover(shot, distance_m, p.ballModel);
  const double travel = tb ? *tb + p.body.kickDelay_s : kNoGoalieTime_s;
  t.Tb_s = travel;
  t.Tg_s = kNoGoalieTime_s;
  t.dt_s = t.Tg_s - (t.Tb_s + t.Tr_s);
  if (!goalie || !tb) {
    if (!tb) t.dt_s = -kNoGoalieTime_s;
    return;
  }
  t.goalie = goalie->id;
  const Eigen::Vector2d from = shot.pos_m.head<2>();
  const Eigen::Vector2d u = (t.shot.target_m - from).normalized();
  const int steps = std::max(1, static_cast<int>(std::ceil(distance_m / kPathStep_m)));
  for (int i = 1; i <= steps; ++i) {
    const double s = distance_m * i / steps;
    const auto tbi = ball::timeToCover(shot, s, p.ballModel);
    if (!tbi) break;
    const double tb_i = *tbi + p.body.kickDelay_s;
    const double gap =
        std::max(0.0, (from + s * u - goalie->pos_m).norm() - p.players.goalieReach_m);
    if (p.players.reaction_s + gap / p.body.maxSpeed_mps - (tb_i + t.Tr_s) >= t.dt_s) continue;
    const double tg_i =
        p.players.reaction_s +
        playerTimeTo(goalie->pos_m, goalie->vel_mps, from + s * u, p.players.goalieReach_m, p.body);
    const double dt_i = tg_i - (tb_i + t.Tr_s);
    if (dt_i < t.dt_s) {
      t.dt_s = dt_i;
      t.Tg_s = tg_i;
      t.Tb_s = tb_i;
    }
  }
}

}  // namespace

ShootTrace shootToGoal(const WorldModel& wm, const AgentParams& p) {
  ShootTrace out;
  out.evaluated = true;
  const int n = std::max(1, p.shoot.goalTargets);
  const double half = std::max(0.0, wm.field.goalWidth_m / 2 - p.shoot.postMargin_m);
  const PlayerBelief* goalie = findGoalie(wm);
  out.targets.reserve(static_cast<std::size_t>(n));
  double best = -1e9;
  for (int i = 0; i < n; ++i) {
    ShootTargetTrace t;
    const double y = n == 1 ? 0.0 : -half + 2.0 * half * i / (n - 1);
    ShotRequest req{{wm.field.halfLength(), y}, p.shoot.shotArrivalSpeed_mps, true};
    t.shot = canShootToPosition(wm, req, p);
    if (t.shot.refusal != Refusal::NoBall) {
      const Eigen::Vector2d d = req.target_m - wm.ballPos();
      t.Tr_s = timeBehindBall(wm, std::atan2(d.y(), d.x()), p);
      const BallState shot = launchedBall(wm.ballPos(), std::atan2(d.y(), d.x()),
                                          t.shot.elevation_rad, p.body.maxKickForce, p);
      timeAgainstGoalie(goalie, shot, t.shot.distance_m, t, p);
    }
    t.ok = t.shot.ok && t.dt_s > p.shoot.minDt_s;
    t.refusal = t.ok ? Refusal::Accepted : (t.shot.ok ? Refusal::GoalieFaster : t.shot.refusal);
    // More dt than kEnoughDt_s buys nothing; then the target nearer the middle is safer
    // against the kick's direction noise.
    const double score = std::min(t.dt_s, kEnoughDt_s) - kCentreWeight_s * std::abs(y) / half;
    if (t.ok && score > best) {
      best = score;
      out.chosen = i;
    }
    out.targets.push_back(t);
  }
  out.ok = out.chosen >= 0;
  return out;
}

}  // namespace scorpius::agent
