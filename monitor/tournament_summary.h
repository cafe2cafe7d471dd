#pragma once
// The summary of a tournament, from team A's point of view: mean goals for and against with
// 95% Student-t intervals, win/draw/loss, and two paired tests of the per-match goal difference
// (one-sample t-test; Wilcoxon signed-rank, exact). Also pooled pass, possession and strategy
// figures per team.

#include <array>
#include <iosfwd>
#include <string>

#include "monitor/statistics.h"
#include "monitor/tournament_record.h"

namespace scorpius::cli {

struct TeamSummary {
  double meanShots = 0.0;
  double meanPossession = 0.0;  // share of cycles this team touched the ball last
  std::array<int, kPassTypes> passes{};
  std::array<int, kPassTypes> passesCompleted{};
  std::array<double, kStrategies> strategyShare{};  // of all decisions, pooled over matches
  // Per ball section (own goal line first): the share of each strategy within that section.
  std::array<std::array<double, kStrategies>, kBallSections> strategyShareBySection{};
  std::array<double, kBallSections> sectionShare{};  // of all decisions, where the ball was
};

struct TournamentSummary {
  int matches = 0;
  int wins = 0, draws = 0, losses = 0;  // team A's
  stats::MeanInterval goalsFor;         // team A's goals
  stats::MeanInterval goalsAgainst;
  stats::MeanInterval goalDifference;
  stats::TTest tTest;
  stats::SignedRankTest wilcoxon;
  TeamSummary a;
  TeamSummary b;
};

TournamentSummary summarize(const TournamentResults& results);

std::string summaryJson(const TournamentResults& results);
void printSummary(const TournamentResults& results, std::ostream& out);

}  // namespace scorpius::cli
