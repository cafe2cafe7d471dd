#include "agent/team/team_config.h"

#include <utility>

namespace scorpius::agent {

std::string_view teamKindName(TeamKind k) {
  return k == TeamKind::Scorpius ? "scorpius" : "baseline";
}

Result<TeamKind> parseTeamKind(std::string_view text) {
  if (text == "scorpius") return TeamKind::Scorpius;
  if (text == "baseline") return TeamKind::Baseline;
  return Error{"team kind '" + std::string(text) + "': expected scorpius or baseline"};
}

TeamConfig scorpiusTeam(std::string name, std::string assetDir) {
  TeamConfig c;
  c.name = std::move(name);
  c.kind = TeamKind::Scorpius;
  c.assetDir = std::move(assetDir);
  return c;
}

TeamConfig baselineTeam(std::string name, std::string assetDir) {
  TeamConfig c = scorpiusTeam(std::move(name), std::move(assetDir));
  c.kind = TeamKind::Baseline;
  c.switches = PlaySwitches{
      .strategy = false, .passType = false, .dribble = true, .marking = false, .say = false};
  return c;
}

}  // namespace scorpius::agent
