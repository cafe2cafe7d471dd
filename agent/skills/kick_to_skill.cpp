#include "agent/skills/kick_to_skill.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agent/decide/time_models.h"
#include "agent/skills/basic_skills.h"
#include "agent/skills/go_to.h"

namespace scorpius::agent {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kCircle_m = 0.6;                // radius at which we walk round the ball
constexpr double kCircleStep_rad = 60 * kDeg;    // how far round the circle each waypoint lies
constexpr double kCircle_mps = 1.5;              // speed through the circling waypoints
constexpr double kBackToBehind_rad = 60 * kDeg;  // GoAround -> GoBehind below this
constexpr double kBackToAround_rad = 75 * kDeg;  // GoBehind -> GoAround above this
constexpr double kReachMargin_m = 0.01;
constexpr double kWalkInAngle_rad = 15 * kDeg;
constexpr double kArrive_mps = 1.0;         // lined up: run through the kick point this fast
constexpr double kArriveOffLine_mps = 0.3;  // still turning onto the line: slower
constexpr double kLead = 0.6;               // aim this far back along the line per metre of gap
constexpr double kSlideZone_m = 0.1;        // this near the kick point we slide onto the line
constexpr double kSlideStep_m = 0.05;       // aim this far ahead of us along the line
constexpr double kSlideLateral_m = 0.12;    // farther off the line: curve in from behind first
constexpr double kMinBehind_m = 0.15;       // never aim nearer the ball centre than this
constexpr double kSlide_mps = 0.3;
constexpr int kWaitKickCycles = 4;  // the kick acts 3 cycles after the command (§5.5.3)

double bearing(const Eigen::Vector2d& v) {
  return std::atan2(v.y(), v.x());
}

}  // namespace

std::string_view stateName(KickToSkill::State s) {
  switch (s) {
    case KickToSkill::State::GoAround:
      return "GoAround";
    case KickToSkill::State::GoBehind:
      return "GoBehind";
    case KickToSkill::State::Kick:
      return "Kick";
    case KickToSkill::State::WaitKick:
      return "WaitKick";
    case KickToSkill::State::Done:
      return "Done";
  }
  return "Done";
}

double offKickLine(const WorldModel& wm, const Eigen::Vector2d& target_m) {
  const Eigen::Vector2d rel = -wm.ballFromMe().head<2>();
  const Eigen::Vector2d dir = target_m - wm.ballPos();
  if (rel.norm() < 1e-9 || dir.norm() < 1e-9) return 0.0;
  return std::abs(wrapAngle(bearing(rel) - (bearing(dir) + std::numbers::pi)));
}

bool inKickReach(const WorldModel& wm, const AgentParams& p, double margin_m) {
  return wm.ballFromMe().norm() <= p.body.kickReach_m - margin_m;
}

double kickTolerance(const KickToOrder& o, const AgentParams& p) {
  return std::max(o.tolerance_rad, p.shoot.alignTolerance_rad);
}

bool kickReady(const WorldModel& wm, const KickToOrder& o, const AgentParams& p) {
  return inKickReach(wm, p, kReachMargin_m) && offKickLine(wm, o.target_m) <= kickTolerance(o, p);
}

void KickToSkill::run(const WorldModel& wm, const KickToOrder& order, const AgentParams& p,
                      Action& a, std::vector<SkillTrace>& path) {
  auto step = [&](State s) {
    switch (s) {
      case State::GoAround:
        return goAround(wm, order, p, a);
      case State::GoBehind:
        return goBehind(wm, order, p, a);
      case State::Kick:
        return doKick(wm, order, p, a);
      case State::WaitKick:
        return waitKick(p, a);
      case State::Done:
        break;
    }
    return State::Done;
  };
  State next = step(state_);
  if (next != state_) {
    // CABSL: the state entered acts in the same cycle (one hop, so a cycle stays bounded).
    state_ = next;
    stateCycles_ = 0;
    next = step(state_);
    if (next != state_) state_ = next;
  } else {
    ++stateCycles_;
  }
  path.push_back({std::string(name_), std::string(stateName(state_)), stateCycles_});
}

KickToSkill::State KickToSkill::goAround(const WorldModel& wm, const KickToOrder& o,
                                         const AgentParams& p, Action& a) {
  const double off = offKickLine(wm, o.target_m);
  if (off <= kBackToBehind_rad) return State::GoBehind;
  const Eigen::Vector2d ball = wm.me.pos_m + wm.ballFromMe().head<2>();
  const double now = bearing(wm.me.pos_m - ball);
  const double want = bearing(o.target_m - ball) + std::numbers::pi;
  const double turn = wrapAngle(want - now);
  const double next = now + std::copysign(std::min(std::abs(turn), kCircleStep_rad), turn);
  // Keep moving through the waypoints: stopping at each one is what made circling slow.
  driveTo(a, wm, ball + kCircle_m * Eigen::Vector2d(std::cos(next), std::sin(next)), p,
          p.body.maxSpeed_mps, kCircle_mps);
  return State::GoAround;
}

KickToSkill::State KickToSkill::goBehind(const WorldModel& wm, const KickToOrder& o,
                                         const AgentParams& p, Action& a) {
  const double off = offKickLine(wm, o.target_m);
  if (off > kBackToAround_rad) return State::GoAround;
  if (kickReady(wm, o, p)) return State::Kick;
  const Eigen::Vector2d ball = wm.me.pos_m + wm.ballFromMe().head<2>();
  const Eigen::Vector2d dir = (o.target_m - wm.ballPos()).normalized();
  const double behind = (ball - wm.me.pos_m).dot(dir);  // along the kick line
  const double lateral = std::abs(Eigen::Vector2d(-dir.y(), dir.x()).dot(wm.me.pos_m - ball));
  const double d = p.shoot.behindDistance_m;
  if (behind > d + kSlideZone_m || lateral > kSlideLateral_m) {
    // Aim at a point back along the kick line, as far behind the kick point as we are from
    // it: the path bends onto the line and we arrive moving along the kick direction, so the
    // kick fires on the way in instead of after a stop (a stop costs drive time constants).
    const Eigen::Vector2d kickPoint = ball - d * dir;
    const double gap = (kickPoint - wm.me.pos_m).norm();
    const double arrive = off <= kWalkInAngle_rad ? kArrive_mps : kArriveOffLine_mps;
    driveTo(a, wm, kickPoint - kLead * gap * dir, p, p.body.maxSpeed_mps, arrive);
  } else {
    // Close to the ball: slide onto the line a little ahead of where we are, so the bearing
    // turns onto the kick direction while we close in on the reach.
    const Eigen::Vector2d aim = ball - std::max(behind - kSlideStep_m, kMinBehind_m) * dir;
    driveTo(a, wm, aim, p, p.body.maxSpeed_mps, kSlide_mps);
  }
  return State::GoBehind;
}

KickToSkill::State KickToSkill::doKick(const WorldModel& wm, const KickToOrder& o,
                                       const AgentParams& p, Action& a) {
  if (!kickReady(wm, o, p)) return State::GoBehind;
  kick(a, o.elevation_rad, o.power, p.body);
  drive(a, Eigen::Vector3d::Zero(), p.body);
  return State::WaitKick;
}

KickToSkill::State KickToSkill::waitKick(const AgentParams& p, Action& a) {
  drive(a, Eigen::Vector3d::Zero(), p.body);
  return stateCycles_ + 1 >= kWaitKickCycles ? State::Done : State::WaitKick;
}

}  // namespace scorpius::agent
