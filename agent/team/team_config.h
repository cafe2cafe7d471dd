#pragma once
// TeamConfig: which team plays (the full method or the paper's "previous version"), under
// which name, from which assets, with which parts of the method switched on.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "agent/play/player_brain.h"
#include "soccer/result.h"
#include "soccer/side.h"

namespace scorpius::agent {

enum class TeamKind : std::uint8_t {
  Scorpius,  // the full method: fuzzy strategy, pass type and positioning, marking, say
  Baseline,  // paper §V's previous version: same skills, crisp rules (all switches off)
};

[[nodiscard]] std::string_view teamKindName(TeamKind k);
// "scorpius" or "baseline"; errors name the text.
[[nodiscard]] Result<TeamKind> parseTeamKind(std::string_view text);

struct TeamConfig {
  std::string name = "Scorpius";
  TeamKind kind = TeamKind::Scorpius;
  // The side we expect the server to give us (first to init is left); Unknown accepts any.
  Side hint = Side::Unknown;
  std::string assetDir = "assets";  // holds params/, formations/, fuzzy/
  std::string formation = "4_4_2";
  PlaySwitches switches;  // ablations; the baseline's are all off
  // How long step() waits for each player's percept: 0 for an in-process server that has
  // already delivered them; a few ms over TCP.
  std::chrono::milliseconds pollTimeout{0};
};

// The two teams as the issue defines them; both play the same formation and skills.
[[nodiscard]] TeamConfig scorpiusTeam(std::string name, std::string assetDir);
[[nodiscard]] TeamConfig baselineTeam(std::string name, std::string assetDir);

}  // namespace scorpius::agent
