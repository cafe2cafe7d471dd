#include "agent/strategy/strategic_area.h"

#include <algorithm>
#include <cmath>

namespace scorpius::agent {

namespace {
constexpr std::size_t kCareful = 1;

// The offset along one axis that keeps [lo, hi] + offset inside [-half, half]. The area is
// never larger than the field (validated), so one of the two corrections suffices.
double keepInside(double lo, double hi, double offset, double half) {
  if (lo + offset < -half) return -half - lo;
  if (hi + offset > half) return half - hi;
  return offset;
}
}  // namespace

double strategyShiftX(const RoleShift& shift, double strategyValue) {
  if (!std::isfinite(strategyValue)) return shift.strategyShiftX_m[kCareful];
  const double s = std::clamp(strategyValue, 0.0, 3.0);
  const auto lower = static_cast<std::size_t>(std::min(std::floor(s), 2.0));
  const double t = s - static_cast<double>(lower);
  return (1.0 - t) * shift.strategyShiftX_m[lower] + t * shift.strategyShiftX_m[lower + 1];
}

double strategyShiftX(const RoleShift& shift, const std::array<double, 4>& memberships) {
  double weight = 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < memberships.size(); ++k) {
    const double m = std::isfinite(memberships[k]) ? std::max(memberships[k], 0.0) : 0.0;
    weight += m;
    sum += m * shift.strategyShiftX_m[k];
  }
  return weight > 0.0 ? sum / weight : shift.strategyShiftX_m[kCareful];
}

ShiftedArea shiftArea(const Formation& formation, std::uint8_t unum, double shiftX_m,
                      const Eigen::Vector2d& ballTeam_m, const FieldGeometry& field) {
  const FormationSlot& slot = formation.slot(unum);
  const RoleShift& shift = formation.shift(slot.role);
  const double ballY = std::isfinite(ballTeam_m.y()) ? ballTeam_m.y() : 0.0;
  Eigen::Vector2d offset(shiftX_m, shift.ballFollowY * ballY);
  offset.x() = keepInside(slot.area.min_m.x(), slot.area.max_m.x(), offset.x(), field.halfLength());
  offset.y() = keepInside(slot.area.min_m.y(), slot.area.max_m.y(), offset.y(), field.halfWidth());
  return {slot.area.translated(offset), slot.home_m + offset, offset};
}

ShiftedArea strategicArea(const Formation& formation, std::uint8_t unum, double strategyValue,
                          const Eigen::Vector2d& ballTeam_m, const FieldGeometry& field) {
  const RoleShift& shift = formation.shift(formation.slot(unum).role);
  return shiftArea(formation, unum, strategyShiftX(shift, strategyValue), ballTeam_m, field);
}

ShiftedArea strategicArea(const Formation& formation, std::uint8_t unum,
                          const std::array<double, 4>& strategyMemberships,
                          const Eigen::Vector2d& ballTeam_m, const FieldGeometry& field) {
  const RoleShift& shift = formation.shift(formation.slot(unum).role);
  return shiftArea(formation, unum, strategyShiftX(shift, strategyMemberships), ballTeam_m, field);
}

}  // namespace scorpius::agent
