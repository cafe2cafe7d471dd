#pragma once
// docs/results.md from tournament runs: each generated block sits between
// <!-- results:NAME --> and <!-- /results:NAME --> and is rewritten from the runs' records, so
// every number in the doc comes from matches.json files (scripts/results).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "monitor/tournament_record.h"
#include "soccer/result.h"

namespace scorpius::cli {

// The paper's Table 1 (seed paper, section V): five matches, team A (the method) against its
// previous version B, as tournament records with goals only, so our statistics apply to it too.
TournamentResults paperTable1();

// Blocks: setup, table1, summary, passes, strategy, ablation, keeper, sweep, goal-rate-table1,
// goal-rate-summary, goal-rate-ablation. The main run is the one with team A "scorpius" and
// team B "baseline" on the embedded profile; the ablation rows are runs whose team A is a
// variant ("scorpius:-part") against "baseline" or "scorpius". The keeper rows are runs on
// embedded-paper-keeper, the goal-rate blocks read embedded-paper-goal-rate, and the sweep
// rows are scorpius-vs-baseline runs on profiles named embedded-margin-<catch margin>.
// Errors name the missing block.
Result<std::string> fillResultsDoc(std::string_view doc,
                                   const std::vector<TournamentResults>& runs);

// The catch margin of a sweep profile, from its name ("embedded-margin-0.2" -> 0.2); nullopt
// for any other profile.
std::optional<double> sweepMargin(const std::string& profile);

// `scorpius snapshot` options for the frame of the main run's first goal by team A (any goal
// if A scored none), on the sides of that match: "--seed S --left X --right Y --at T".
Result<std::string> goalMatchArgs(const TournamentResults& main);

}  // namespace scorpius::cli
