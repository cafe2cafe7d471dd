#include "agent/strategy/positioning.h"

#include <algorithm>
#include <cmath>

namespace scorpius::agent {

Eigen::Vector2d strategicPosition(const FieldRect& area, const Eigen::Vector2d& home_m,
                                  const Eigen::Vector2d& ballTeam_m, double keepDistance_m) {
  if (!ballTeam_m.allFinite() || !std::isfinite(keepDistance_m)) return area.clamp(home_m);
  const Eigen::Vector2d toHome = home_m - ballTeam_m;
  const double gap = toHome.norm();
  const double keep = std::max(keepDistance_m, 0.0);
  // gap > keep > = 0 makes the division safe; at gap == keep both branches give home.
  const Eigen::Vector2d target =
      gap > keep ? Eigen::Vector2d(ballTeam_m + toHome * (keep / gap)) : home_m;
  return area.clamp(target);
}

Eigen::Vector2d strategicPosition(const Formation& formation, std::uint8_t unum,
                                  double strategyValue, const Eigen::Vector2d& ballTeam_m,
                                  const PositioningDistances& distances,
                                  const FieldGeometry& field) {
  const ShiftedArea a = strategicArea(formation, unum, strategyValue, ballTeam_m, field);
  const double keep = distances.forRole(formation.slot(unum).role);
  return strategicPosition(a.area, a.home_m, ballTeam_m, keep);
}

}  // namespace scorpius::agent
