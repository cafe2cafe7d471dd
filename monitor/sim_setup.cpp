#include "monitor/sim_setup.h"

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

}  // namespace scorpius::cli
