#pragma once
// Team frame <-> field frame. Formations, strategy and positioning work in the team frame,
// where the own goal is at -x and the team attacks +x. The field frame (Frame, the monitor)
// has the left team attacking +x; for the right team the team frame is the field frame turned
// by 180 degrees, as rcssserver3d mirrors beam positions for the right team (x, y -> -x, -y).

#include <Eigen/Core>

#include "agent/strategy/field_rect.h"
#include "soccer/side.h"

namespace scorpius::agent {

// The mapping is its own inverse; both names exist so call sites say which way they go.
inline Eigen::Vector2d toTeamFrame(Side team, const Eigen::Vector2d& field_m) {
  return team == Side::Right ? Eigen::Vector2d(-field_m) : field_m;
}
inline Eigen::Vector2d toFieldFrame(Side team, const Eigen::Vector2d& team_m) {
  return toTeamFrame(team, team_m);
}
inline FieldRect toFieldFrame(Side team, const FieldRect& team_rect) {
  if (team != Side::Right) return team_rect;
  return {-team_rect.max_m, -team_rect.min_m};
}
inline FieldRect toTeamFrame(Side team, const FieldRect& field_rect) {
  return toFieldFrame(team, field_rect);
}

}  // namespace scorpius::agent
