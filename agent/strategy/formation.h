#pragma once
// Formation: a formation file (assets/formations/*.json) as data, validated at load. Per
// player (unum 1..11): a static role, a strategic area and its centre, the home position
// (paper section IV). Per role: how far the areas shift with each strategy.
// Everything is in the team frame (agent/strategy/team_frame.h).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "agent/strategy/field_rect.h"
#include "agent/strategy/role.h"
#include "soccer/field_geometry.h"
#include "soccer/result.h"

namespace scorpius::agent {

struct RoleShift {
  // x shift (m) of the role's areas under Danger, Careful, Attack, GoodToGoal (Strategy order).
  std::array<double, 4> strategyShiftX_m{};
  double ballFollowY = 0.0;  // fraction of the ball's y the areas follow sideways, [0, 1]
};

struct FormationSlot {
  std::uint8_t unum = 0;  // 1..11
  Role role = Role::Defender;
  FieldRect area;  // strategic area under the Careful strategy (no shift)
  Eigen::Vector2d home_m = Eigen::Vector2d::Zero();  // centre of `area`
};

struct Formation {
  std::string name;                       // e.g. "4_4_2"
  std::array<FormationSlot, 11> players;  // players[i].unum == i + 1
  std::array<RoleShift, 4> roles;         // indexed by Role

  [[nodiscard]] const FormationSlot& slot(std::uint8_t unum) const { return players.at(unum - 1); }
  [[nodiscard]] const RoleShift& shift(Role r) const { return roles[static_cast<std::size_t>(r)]; }
};

// Errors are one line: "<file>: <key path>: <what is wrong>", e.g.
// "4_4_2.json: players[3].area.min: expected [x, y] numbers".
Result<Formation> loadFormation(const std::string& path, const FieldGeometry& field = {});
Result<Formation> parseFormation(std::string_view json, const std::string& sourceName,
                                 const FieldGeometry& field = {});

}  // namespace scorpius::agent
