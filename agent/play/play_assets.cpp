#include "agent/play/play_assets.h"

#include <utility>

namespace scorpius::agent {

Result<PlayEngines> loadPlayEngines(const std::string& assetDir) {
  auto strategy = StrategyEngine::load(assetDir + "/fuzzy/strategy.fll");
  if (!strategy) return strategy.error();
  auto passType = PassTypeEngine::load(assetDir + "/fuzzy/pass_type.fll");
  if (!passType) return passType.error();
  auto positioning = PositioningEngine::load(assetDir + "/fuzzy/positioning.fll");
  if (!positioning) return positioning.error();
  return PlayEngines{std::move(strategy.value()), std::move(passType.value()),
                     std::move(positioning.value())};
}

Result<PlayAssets> loadPlayAssets(const std::string& assetDir, const std::string& formation) {
  auto params = loadAgentParams(assetDir + "/params/agent.json");
  if (!params) return params.error();
  auto form = loadFormation(assetDir + "/formations/" + formation + ".json", FieldGeometry{});
  if (!form) return form.error();
  auto engines = loadPlayEngines(assetDir);
  if (!engines) return engines.error();
  return PlayAssets{params.value(), std::move(form.value()), std::move(engines.value().strategy),
                    std::move(engines.value().passType), std::move(engines.value().positioning)};
}

}  // namespace scorpius::agent
