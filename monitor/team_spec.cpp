#include "monitor/team_spec.h"

namespace scorpius::cli {
namespace {

bool* switchNamed(agent::PlaySwitches& s, std::string_view name) {
  if (name == "strategy") return &s.strategy;
  if (name == "passtype") return &s.passType;
  if (name == "dribble") return &s.dribble;
  if (name == "marking") return &s.marking;
  if (name == "say") return &s.say;
  return nullptr;
}

Status applySwitches(std::string_view list, agent::TeamConfig& team) {
  while (!list.empty()) {
    const auto comma = list.find(',');
    const std::string_view item = list.substr(0, comma);
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    if (item.size() < 2 || item.front() != '-') {
      return Error{"'" + std::string(item) + "': write a part to switch off as -name"};
    }
    bool* flag = switchNamed(team.switches, item.substr(1));
    if (flag == nullptr) {
      return Error{"unknown part '" + std::string(item.substr(1)) +
                   "' (strategy, passtype, dribble, marking, say)"};
    }
    *flag = false;
    team.name += std::string(1, '-') + std::string(item.substr(1, 3));
  }
  return Ok{};
}

}  // namespace

Result<agent::TeamConfig> parseTeamSpec(std::string_view spec, const std::string& assetDir) {
  const auto colon = spec.find(':');
  auto kind = agent::parseTeamKind(spec.substr(0, colon));
  if (!kind) return kind.error();
  agent::TeamConfig team = *kind == agent::TeamKind::Scorpius
                               ? agent::scorpiusTeam("Scorpius", assetDir)
                               : agent::baselineTeam("Baseline", assetDir);
  if (colon != std::string_view::npos) {
    if (Status s = applySwitches(spec.substr(colon + 1), team); !s) return s.error();
  }
  return team;
}

}  // namespace scorpius::cli
