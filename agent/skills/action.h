#pragma once
// Action: one cycle's effector commands as the skills build them, in SI units and the own-side
// frame (which is the frame drive and beam use on the wire). toEffectors turns it into the
// protocol's effector structs; degrees appear only there.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "protocol/agent_effectors.h"

namespace scorpius::agent {

struct KickOrder {
  double elevation_rad = 0.0;
  double power = 0.0;  // wire power units
};

struct Action {
  std::optional<Eigen::Vector3d> drive;  // force vector in power units, own-side frame
  std::optional<KickOrder> kick;
  std::optional<Eigen::Vector2d> panTilt_rad;  // relative change (pan, tilt)
  std::optional<std::string> say;
  bool catchBall = false;
  std::optional<Eigen::Vector3d> beam;  // x, y (m, own-side frame), rotation (rad)
};

// The commands in wire order; (syn) last when `sync` (sync mode: one per cycle).
[[nodiscard]] std::vector<protocol::Effector> toEffectors(const Action& a, bool sync);

}  // namespace scorpius::agent
