#pragma once
// Strategic position (paper section IV, Fig. 9): the player is drawn from his home position
// towards the ball until he is the positioning engine's distance away from it, and never
// leaves his (shifted) strategic area.

#include <cstdint>

#include <Eigen/Core>

#include "agent/fuzzy/positioning_engine.h"
#include "agent/strategy/formation.h"
#include "agent/strategy/strategic_area.h"
#include "soccer/field_geometry.h"

namespace scorpius::agent {

// On the segment from the ball to `home`, `keepDistance_m` from the ball (home itself if the
// ball is closer than that), clamped into `area`. Continuous in every argument.
Eigen::Vector2d strategicPosition(const FieldRect& area, const Eigen::Vector2d& home_m,
                                  const Eigen::Vector2d& ballTeam_m, double keepDistance_m);

// All of phase 2 for one player: the area for the strategy, the distance for his role.
Eigen::Vector2d strategicPosition(const Formation& formation, std::uint8_t unum,
                                  double strategyValue, const Eigen::Vector2d& ballTeam_m,
                                  const PositioningDistances& distances,
                                  const FieldGeometry& field = {});

}  // namespace scorpius::agent
