#include "agent/play/goalie.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "agent/skills/basic_skills.h"

namespace scorpius::agent {
namespace {

constexpr double kGuardDepth_m = 0.3;   // in front of the goal line: room to step sideways
constexpr double kPostMargin_m = 0.25;  // about one sphere radius inside each post
// The referee places goal kicks on the penalty-area line; this much slack keeps such a ball
// inside for the check.
constexpr double kAreaSlack_m = 0.3;

bool inPenaltyArea(const WorldModel& wm, const Eigen::Vector2d& p) {
  return p.x() <= -wm.field.halfLength() + wm.field.penaltyLength_m + kAreaSlack_m &&
         std::abs(p.y()) <= wm.field.penaltyWidth_m / 2.0 + kAreaSlack_m;
}

}  // namespace

GoalieVerdict checkCatch(const GoalieInputs& in) {
  if (!canCatch(in.wm, in.params)) return {false, "ball not in catch reach and area"};
  const double speed = in.wm.ball.state.vel_mps.head<2>().norm();
  // A slow ball is kicked away instead: holding it gains nothing for a sphere goalie.
  if (speed <= in.params.dribble.maxBallControllableSpeed_mps) return {false, "ball slow: clear"};
  return {true, "moving ball in reach"};
}

GoalieVerdict checkGoalieClear(const GoalieInputs& in) {
  if (!in.wm.ball.known()) return {false, "ball unknown"};
  if (in.ourGoalKick) return {true, "our goal kick"};
  if (!inPenaltyArea(in.wm, in.wm.ballPos())) return {false, "ball outside our penalty area"};
  if (!in.nearestToBall) return {false, "a teammate is nearer the ball"};
  return {true, "ball in our penalty area, we are nearest"};
}

GoalieVerdict checkGuard(const GoalieInputs&) {
  return {true, "guard the goal line"};
}

GoalieAction selectGoalieAction(const GoalieInputs& in, std::vector<CheckTrace>& checks,
                                std::string& reason) {
  for (const GoalieCheck& c : kGoalie) {
    GoalieVerdict v = c.run(in);
    if (!v.applies) {  // the reason lives on only in the trace
      checks.push_back({std::string(c.name), false, std::move(v.reason)});
      continue;
    }
    checks.push_back({std::string(c.name), true, v.reason});
    reason = std::move(v.reason);
    return c.action;
  }
  return GoalieAction::Guard;
}

Eigen::Vector2d guardPoint(const WorldModel& wm) {
  if (!wm.ball.known()) return {-wm.field.halfLength() + kGuardDepth_m, 0.0};
  return guardPointFor(wm.field, wm.ballPos());
}

Eigen::Vector2d guardPointFor(const FieldGeometry& field, const Eigen::Vector2d& ball) {
  const double x = -field.halfLength() + kGuardDepth_m;
  const double maxY = field.goalWidth_m / 2.0 - kPostMargin_m;
  const Eigen::Vector2d d = ball - Eigen::Vector2d(-field.halfLength(), 0.0);
  // Where the line from the goal centre to the ball crosses x; a ball behind that line
  // (d.x small) gives the post on its side.
  const double y = d.x() > 1e-3 ? d.y() * kGuardDepth_m / d.x() : (d.y() >= 0 ? maxY : -maxY);
  return {x, std::clamp(y, -maxY, maxY)};
}

}  // namespace scorpius::agent
