#pragma once
// A team on the command line: "scorpius", "baseline", or either with parts of the method
// switched off for ablations, e.g. "scorpius:-strategy" or "scorpius:-marking,-say".

#include <string>
#include <string_view>

#include "agent/team/team_config.h"
#include "soccer/result.h"

namespace scorpius::cli {

// Switch names: strategy, passtype, dribble, marking, say. Errors name the bad part.
Result<agent::TeamConfig> parseTeamSpec(std::string_view spec, const std::string& assetDir);

}  // namespace scorpius::cli
