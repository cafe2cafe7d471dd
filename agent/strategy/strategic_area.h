#pragma once
// Strategic areas that move with the team strategy (paper section IV: "the players switched
// their strategic area smoothly as the team strategy changed"). The shift is a continuous
// function of the strategy (crisp value or memberships) and of the ball's y, so a small
// change of either moves every area a little, never a jump.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "agent/strategy/field_rect.h"
#include "agent/strategy/formation.h"
#include "soccer/field_geometry.h"

namespace scorpius::agent {

struct ShiftedArea {
  FieldRect area;                                      // the strategic area now (team frame)
  Eigen::Vector2d home_m = Eigen::Vector2d::Zero();    // its centre: the home position now
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // how far it moved from the formation
};

// The role's x shift for a crisp strategy value: piecewise linear through the shifts at
// 0 Danger, 1 Careful, 2 Attack, 3 GoodToGoal (clamped outside [0, 3]; NaN gives Careful).
double strategyShiftX(const RoleShift& shift, double strategyValue);
// The same weighted by strategy memberships (Danger..GoodToGoal); all zero gives Careful.
double strategyShiftX(const RoleShift& shift, const std::array<double, 4>& memberships);

// Player `unum`'s area shifted by `shiftX_m` along x and by ballFollowY * ball y sideways,
// then moved back inside the field if the shift pushed it out.
ShiftedArea shiftArea(const Formation& formation, std::uint8_t unum, double shiftX_m,
                      const Eigen::Vector2d& ballTeam_m, const FieldGeometry& field = {});

ShiftedArea strategicArea(const Formation& formation, std::uint8_t unum, double strategyValue,
                          const Eigen::Vector2d& ballTeam_m, const FieldGeometry& field = {});
ShiftedArea strategicArea(const Formation& formation, std::uint8_t unum,
                          const std::array<double, 4>& strategyMemberships,
                          const Eigen::Vector2d& ballTeam_m, const FieldGeometry& field = {});

}  // namespace scorpius::agent
