#pragma once
// Plays a tournament's matches in this process, one after the other: each seed one embedded
// match (no rendering), team A on the left or, for even seeds, on the right. Parallel runs use
// child processes (cmd_tournament.cpp), not threads: ODE's threading support aborts when two
// worlds step in two threads at once ("ReleaseAJob" assertion, seen with --jobs 2).

#include <functional>
#include <string>
#include <vector>

#include "monitor/tournament_record.h"
#include "sim/sim_params.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct TournamentPlan {
  TournamentSetup setup;
  std::vector<std::uint64_t> seeds;
  sim::SimParams params;
  std::string assetDir;
  // The profile file the server was made from (empty: the embedded default). Both teams play
  // with that server's body too, as in `scorpius match --profile`.
  std::string serverProfile;
};

// One match, with the per-section strategy counts and goal times that MatchStats lacks.
Result<MatchRecord> playTournamentMatch(const TournamentPlan& plan, std::uint64_t seed);

// Game seconds played so far over all matches, matches finished, the plan's total game seconds.
using TournamentProgress = std::function<void(double played_s, int finished, double total_s)>;

// Every seed of the plan; the records come back in seed order.
Result<TournamentResults> playTournament(const TournamentPlan& plan,
                                         const TournamentProgress& progress);

}  // namespace scorpius::cli
