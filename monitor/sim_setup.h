#pragma once
// Builds the embedded server's parameters from the command line: the built-in embedded profile,
// or a server profile file from assets/profiles/; and the match every command plays from a seed.

#include <cstdint>
#include <string>

#include "monitor/embedded_match.h"
#include "sim/sim_params.h"
#include "soccer/result.h"

namespace scorpius::cli {

// `profile` empty: the embedded defaults. Otherwise a JSON profile path.
Result<sim::SimParams> simParamsFor(const std::string& profile);

// An embedded match as `match`, `snapshot` and `contact-sheet` name it on the command line.
struct EmbeddedMatchSpec {
  std::string profile;  // empty: embedded
  std::uint64_t seed = 1;
  double seconds = 600.0;
  std::string left = "scorpius", right = "baseline";  // team specs (team_spec.h)
  std::string assetDir;                               // empty: defaultAssetDir()
};

// The server from the profile and both teams from their specs, each playing with that profile's
// body (TeamConfig::serverProfile), so one seed and profile give one match in every command.
// Errors name the option: "--left: unknown part 'x'", "--profile: ...".
Result<MatchConfig> embeddedMatchConfig(const EmbeddedMatchSpec& spec);

}  // namespace scorpius::cli
