#include "agent/play/attack_play.h"

#include <algorithm>
#include <cstdio>

#include "agent/decide/shoot_to_goal.h"
#include "agent/play/goalie.h"

namespace scorpius::agent {
namespace {

constexpr double kBehindBall_m = 0.3;    // the receiver stands this far behind the ball
constexpr double kOpponentStop_m = 0.5;  // closing opponents stop this short of the ball
constexpr double kKeeperSearch_m = 4.0;  // an unnumbered keeper: the opponent this near goal

// By id: `o` lives in a copy of wm.
bool isKeeper(const WorldModel& wm, const PlayerBelief& o) {
  if (const PlayerBelief* g = wm.opponentGoalie()) return o.id == g->id;
  return (o.pos_m - wm.theirGoal()).norm() < kKeeperSearch_m;
}

// Moves a player from rest towards `to` for t seconds at the average speed of a start.
void advance(PlayerBelief& o, const Eigen::Vector2d& to, double stop_m, double t,
             double speed_mps) {
  const Eigen::Vector2d d = to - o.pos_m;
  const double gap = d.norm() - stop_m;
  if (gap <= 0.0) {
    o.vel_mps.setZero();
    return;
  }
  const Eigen::Vector2d u = d.normalized();
  const double step = std::min(gap, speed_mps * t);
  o.pos_m += step * u;
  o.vel_mps = step < gap ? Eigen::Vector2d(speed_mps * u) : Eigen::Vector2d::Zero();
}

}  // namespace

WorldModel worldAfterPass(const WorldModel& wm, const PassCandidateTrace& c, const AgentParams& p,
                          const AttackParams& a) {
  WorldModel w = wm;
  const Eigen::Vector2d ball = c.target_m;
  const Eigen::Vector2d toGoal = (wm.theirGoal() - ball).normalized();
  w.ball.state.pos_m = {ball.x(), ball.y(), p.ballModel.restHeight_m};
  w.ball.state.vel_mps.setZero();
  w.me.pos_m = ball - kBehindBall_m * toGoal;
  w.me.vel_mps.setZero();
  w.ball.relative_m =
      w.ball.state.pos_m - Eigen::Vector3d(w.me.pos_m.x(), w.me.pos_m.y(), w.me.z_m);
  w.ball.relativeSeen_s = w.serverTime_s;
  const double t = c.ballTime_s + a.controlTime_s;
  const double speed = a.moveShare * p.body.maxSpeed_mps;
  // Their keeper guards the mirror image of our guard spot for the new ball.
  const Eigen::Vector2d guard = -guardPointFor(w.field, -ball);
  for (auto& o : w.opponents) {
    if (isKeeper(wm, o)) {
      advance(o, guard, 0.0, t, speed);
    } else {
      advance(o, ball, kOpponentStop_m, t, speed);
    }
  }
  return w;
}

ShotPass findShotPass(const WorldModel& wm, const PassTrace& pass, const AgentParams& p,
                      const AttackParams& a) {
  ShotPass best;
  int tried = 0;
  for (std::size_t i = 0; i < pass.candidates.size(); ++i) {
    const PassCandidateTrace& c = pass.candidates[i];
    // Towards their goal only; a cut-back from the wing counts (nearer the goal centre).
    if (!c.ok || (c.target_m - wm.theirGoal()).norm() >= (wm.ballPos() - wm.theirGoal()).norm()) {
      continue;
    }
    ++tried;
    const ShootTrace s = shootToGoal(worldAfterPass(wm, c, p, a), p);
    if (!s.ok || s.chosen < 0) continue;
    const double dt = s.targets[static_cast<std::size_t>(s.chosen)].dt_s;
    if (best.candidate < 0 || dt > best.dt_s) {
      best.candidate = static_cast<int>(i);
      best.dt_s = dt;
    }
  }
  char buf[96];
  if (best.candidate >= 0) {
    const auto& c = pass.candidates[static_cast<std::size_t>(best.candidate)];
    std::snprintf(buf, sizeof buf, "to #%d, his shot dt %.2f s", c.receiver.unum, best.dt_s);
  } else {
    std::snprintf(buf, sizeof buf, "%d receivers nearer their goal, none with a shot", tried);
  }
  best.reason = buf;
  return best;
}

int blockedShotTarget(const WorldModel& wm, const ShootTrace& shoot, const AttackParams& a) {
  if (!wm.ball.known() || (wm.theirGoal() - wm.ballPos()).norm() > a.shootAnyway_m) return -1;
  int best = -1;
  for (std::size_t i = 0; i < shoot.targets.size(); ++i) {
    const ShootTargetTrace& t = shoot.targets[i];
    if (t.refusal != Refusal::GoalieFaster) continue;
    if (best < 0 || t.dt_s > shoot.targets[static_cast<std::size_t>(best)].dt_s) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

bool keeperCoversGoal(const FieldGeometry& field, double goalieReach_m) {
  return goalieReach_m >= field.goalWidth_m / 2.0 - field.ballRadius_m;
}

std::optional<Eigen::Vector2d> finishingSpot(const FieldGeometry& field, const FormationSlot& slot,
                                             const Eigen::Vector2d& ball, const AttackParams& a) {
  if (slot.role != Role::Attacker || !ball.allFinite() || ball.x() < a.runFromX_m) {
    return std::nullopt;
  }
  const double side = slot.home_m.y() >= 0.0 ? 1.0 : -1.0;
  return Eigen::Vector2d(field.halfLength() - a.spotDepth_m, side * a.spotOffsetY_m);
}

}  // namespace scorpius::agent
