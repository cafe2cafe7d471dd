#pragma once
// The paper's basic skills (§II.A): the commands the server implements, as builders that clamp
// to what the body accepts. Each writes one field of the cycle's Action.

#include <string_view>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/skills/action.h"
#include "agent/world/world_model.h"

namespace scorpius::agent {

// A(drive x y z): force in power units, own-side frame, clamped to maxDrivePower in length.
void drive(Action& a, const Eigen::Vector3d& force, const BodyParams& body);
// A(kick alpha f): elevation clamped to [0, MaxKickDegree], power to [0, MaxKickForce].
void kick(Action& a, double elevation_rad, double power, const BodyParams& body);
// A(pantilt angle1 angle2): relative, clamped to the per-command limits.
void panTilt(Action& a, double dPan_rad, double dTilt_rad, const BodyParams& body);
// A(say msg): ignored unless the server would accept the message.
void say(Action& a, std::string_view message);
// A(catch): goalie only (unum 1).
void catchBall(Action& a, const WorldModel& wm);
// beam: only where the server accepts it (BeforeKickOff, Goal_Left/Right).
void beam(Action& a, const WorldModel& wm, const Eigen::Vector2d& pos_m, double rot_rad);

// The goalie may catch: the ball within catch reach (3-D) and inside our catch area.
[[nodiscard]] bool canCatch(const WorldModel& wm, const AgentParams& p);

}  // namespace scorpius::agent
