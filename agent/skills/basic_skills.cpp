#include "agent/skills/basic_skills.h"

#include <algorithm>
#include <cmath>

#include "protocol/agent_effectors.h"

namespace scorpius::agent {

void drive(Action& a, const Eigen::Vector3d& force, const BodyParams& body) {
  Eigen::Vector3d f = force;
  const double n = f.norm();
  if (n > body.maxDrivePower) f *= body.maxDrivePower / n;
  a.drive = f;
}

void kick(Action& a, double elevation_rad, double power, const BodyParams& body) {
  a.kick = KickOrder{std::clamp(elevation_rad, 0.0, body.maxKickDegree_rad),
                     std::clamp(power, 0.0, body.maxKickForce)};
}

void panTilt(Action& a, double dPan_rad, double dTilt_rad, const BodyParams& body) {
  a.panTilt_rad =
      Eigen::Vector2d(std::clamp(dPan_rad, -body.maxPanAngle_rad, body.maxPanAngle_rad),
                      std::clamp(dTilt_rad, -body.maxTiltAngle_rad, body.maxTiltAngle_rad));
}

void say(Action& a, std::string_view message) {
  if (protocol::isValidSayMessage(message)) a.say = std::string(message);
}

void catchBall(Action& a, const WorldModel& wm) {
  if (wm.self.unum == 1) a.catchBall = true;
}

void beam(Action& a, const WorldModel& wm, const Eigen::Vector2d& pos_m, double rot_rad) {
  const bool allowed = wm.playMode == PlayMode::BeforeKickOff ||
                       wm.playMode == PlayMode::GoalLeft || wm.playMode == PlayMode::GoalRight;
  if (allowed) a.beam = Eigen::Vector3d(pos_m.x(), pos_m.y(), rot_rad);
}

bool canCatch(const WorldModel& wm, const AgentParams& p) {
  if (wm.self.unum != 1 || !wm.ball.known()) return false;
  const Eigen::Vector2d ball = wm.ballPos();
  const bool inArea = ball.x() <= -wm.field.halfLength() + p.body.catchAreaDepth_m &&
                      std::abs(ball.y()) <= p.body.catchAreaHalfWidth_m;
  const Eigen::Vector3d self(wm.me.pos_m.x(), wm.me.pos_m.y(), wm.me.z_m);
  return inArea && (wm.ball.state.pos_m - self).norm() <= p.body.catchReach_m;
}

}  // namespace scorpius::agent
