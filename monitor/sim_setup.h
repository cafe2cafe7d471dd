#pragma once
// Builds the embedded server's parameters from the command line: the built-in embedded profile,
// or a server profile file from assets/profiles/.

#include <string>

#include "sim/sim_params.h"
#include "soccer/result.h"

namespace scorpius::cli {

// `profile` empty: the embedded defaults. Otherwise a JSON profile path.
Result<sim::SimParams> simParamsFor(const std::string& profile);

}  // namespace scorpius::cli
