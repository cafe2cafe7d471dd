#include "monitor/sim_setup.h"

#include "monitor/render_cli_options.h"
#include "monitor/team_spec.h"
#include "sim/server_profile.h"

namespace scorpius::cli {

Result<sim::SimParams> simParamsFor(const std::string& profile) {
  sim::SimParams params = sim::defaultSimParams();
  if (!profile.empty()) {
    auto loaded = sim::loadServerProfile(profile);
    if (!loaded) return loaded.error();
    params.profile = std::move(loaded).value();
  }
  if (Status s = sim::validate(params); !s) return s.error();
  return params;
}

Result<MatchConfig> embeddedMatchConfig(const EmbeddedMatchSpec& spec) {
  MatchConfig c;
  auto params = simParamsFor(spec.profile);
  if (!params) return Error{"--profile: " + params.error().message};
  c.params = std::move(params).value();
  c.seed = spec.seed;
  c.seconds = spec.seconds;
  const std::string assets = spec.assetDir.empty() ? defaultAssetDir() : spec.assetDir;
  auto left = parseTeamSpec(spec.left, assets);
  if (!left) return Error{"--left: " + left.error().message};
  auto right = parseTeamSpec(spec.right, assets);
  if (!right) return Error{"--right: " + right.error().message};
  if (left->name == right->name) right->name += "2";  // the server needs two team names
  c.left = std::move(left).value();
  c.right = std::move(right).value();
  c.left.serverProfile = c.right.serverProfile = spec.profile;
  return c;
}

}  // namespace scorpius::cli
