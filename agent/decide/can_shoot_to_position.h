#pragma once
// DM "shoot to a position" (paper §III, Fig. 3): find the lowest kick elevation that lifts the
// ball over every opponent on the way (the minimum angle) and check it against MaxKickDegree,
// then the power that brings the ball there and check it against MaxKickForce.

#include <optional>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "soccer/ball_trajectory.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

struct ShotRequest {
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // own-side frame
  double arrivalSpeed_mps = 1.0;  // least horizontal speed wanted at the target
  bool fullPower = false;         // shoot: kick with MaxKickForce whatever the distance
};

// Inputs: the ball (from), the opponents (obstacles), the body's kick scale. The verdict's
// numbers are in the own-side frame.
[[nodiscard]] ShootToPositionTrace canShootToPosition(const WorldModel& wm,
                                                      const ShotRequest& request,
                                                      const AgentParams& p);

// The same, and `flight` gets the trajectory of the kick of the verdict, when it was solved on
// the way: at elevation_rad with MaxKickForce (fullPower) or with `power` (otherwise) towards
// the target; for a refused full-power request, the one at elevation 0. Empty otherwise, and
// when the power was clamped up to 1 (the kick made is then not the ball solved).
[[nodiscard]] ShootToPositionTrace canShootToPosition(const WorldModel& wm,
                                                      const ShotRequest& request,
                                                      const AgentParams& p,
                                                      std::optional<ball::Trajectory>& flight);

}  // namespace scorpius::agent
