#pragma once
// Everything a team loads once at start and its players share read-only: the part-1
// parameters (assets/params/agent.json), the formation (assets/formations/<name>.json) and
// the three fuzzy engines (assets/fuzzy/*.fll), whose lookup surfaces are const and shared.

#include <string>

#include "agent/decide/phase1.h"
#include "agent/fuzzy/pass_type_engine.h"
#include "agent/fuzzy/positioning_engine.h"
#include "agent/fuzzy/strategy_engine.h"
#include "agent/strategy/formation.h"
#include "soccer/result.h"

namespace scorpius::agent {

struct PlayAssets {
  AgentParams params;
  Formation formation;
  StrategyEngine strategy;
  PassTypeEngine passType;
  PositioningEngine positioning;
};

// The three fuzzy engines of one asset folder (assetDir/fuzzy/*.fll); errors name the file.
struct PlayEngines {
  StrategyEngine strategy;
  PassTypeEngine passType;
  PositioningEngine positioning;
};
Result<PlayEngines> loadPlayEngines(const std::string& assetDir);

// assetDir is the folder holding params/, formations/ and fuzzy/; errors name the file.
Result<PlayAssets> loadPlayAssets(const std::string& assetDir, const std::string& formation);

}  // namespace scorpius::agent
