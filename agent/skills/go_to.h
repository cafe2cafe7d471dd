#pragma once
// Driving to a point with the sphere's first-order drive (simspark-protocols.md §5.5.4):
// dv/dt = (vT/Pmax) P / tau - v / tau. The wanted velocity slows down so that active braking
// at a planned deceleration stops at the target (the drive can brake, a coasting sphere would
// need v tau), and the force is what reaches that velocity within kResponse_s.

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/skills/action.h"
#include "agent/world/world_model.h"

namespace scorpius::agent {

// Drives towards target_m (own-side frame) at no more than maxSpeed_mps, arriving with
// arriveSpeed_mps (0: stop there); returns the distance.
double driveTo(Action& a, const WorldModel& wm, const Eigen::Vector2d& target_m,
               const AgentParams& p, double maxSpeed_mps, double arriveSpeed_mps = 0.0);
double driveTo(Action& a, const WorldModel& wm, const Eigen::Vector2d& target_m,
               const AgentParams& p);

}  // namespace scorpius::agent
