#include "monitor/tournament_summary.h"

#include <cstdio>
#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

namespace scorpius::cli {
namespace {

double ratio(double part, double whole) {
  return whole == 0.0 ? 0.0 : part / whole;
}

TeamSummary teamSummary(const TournamentResults& r, bool teamA) {
  TeamSummary s;
  std::array<std::array<double, kStrategies>, kBallSections> counts{};
  double all = 0.0;
  for (const MatchRecord& m : r.matches) {
    const TeamRecord& t = teamA ? m.a : m.b;
    s.meanShots += t.shots;
    s.meanPossession +=
        ratio(static_cast<double>(t.possessionCycles), static_cast<double>(m.cycles));
    for (std::size_t i = 0; i < kPassTypes; ++i) {
      s.passes[i] += t.passes[i];
      s.passesCompleted[i] += t.passesCompleted[i];
    }
    for (std::size_t sec = 0; sec < kBallSections; ++sec) {
      for (std::size_t k = 0; k < kStrategies; ++k) {
        counts[sec][k] += static_cast<double>(t.strategyBySection[sec][k]);
        all += static_cast<double>(t.strategyBySection[sec][k]);
      }
    }
  }
  const double n = static_cast<double>(r.matches.size());
  s.meanShots = ratio(s.meanShots, n);
  s.meanPossession = ratio(s.meanPossession, n);
  for (std::size_t sec = 0; sec < kBallSections; ++sec) {
    double inSection = 0.0;
    for (double c : counts[sec]) inSection += c;
    s.sectionShare[sec] = ratio(inSection, all);
    for (std::size_t k = 0; k < kStrategies; ++k) {
      s.strategyShareBySection[sec][k] = ratio(counts[sec][k], inSection);
      s.strategyShare[k] += ratio(counts[sec][k], all);
    }
  }
  return s;
}

nlohmann::json intervalJson(const stats::MeanInterval& ci) {
  return {{"mean", ci.mean}, {"ci95_low", ci.low()}, {"ci95_high", ci.high()}};
}

nlohmann::json teamJson(const TeamSummary& t, const std::string& spec) {
  nlohmann::json passes = nlohmann::json::object();
  for (std::size_t i = 0; i < kPassTypes; ++i) {
    passes[kPassTypeNames[i]] = {{"kicked", t.passes[i]},
                                 {"completed", t.passesCompleted[i]},
                                 {"success_rate", ratio(t.passesCompleted[i], t.passes[i])}};
  }
  nlohmann::json share = nlohmann::json::object();
  nlohmann::json sections = nlohmann::json::array();
  for (std::size_t k = 0; k < kStrategies; ++k) share[kStrategyNames[k]] = t.strategyShare[k];
  for (std::size_t sec = 0; sec < kBallSections; ++sec) {
    nlohmann::json row = {{"section", sec + 1}, {"decision_share", t.sectionShare[sec]}};
    for (std::size_t k = 0; k < kStrategies; ++k) {
      row[kStrategyNames[k]] = t.strategyShareBySection[sec][k];
    }
    sections.push_back(row);
  }
  return {{"team", spec},
          {"mean_shots", t.meanShots},
          {"mean_possession", t.meanPossession},
          {"passes", passes},
          {"strategy_share", share},
          {"strategy_share_by_ball_section", sections}};
}

}  // namespace

TournamentSummary summarize(const TournamentResults& results) {
  TournamentSummary s;
  s.matches = static_cast<int>(results.matches.size());
  std::vector<double> goalsFor;
  std::vector<double> goalsAgainst;
  std::vector<double> difference;
  for (const MatchRecord& m : results.matches) {
    goalsFor.push_back(m.a.goals);
    goalsAgainst.push_back(m.b.goals);
    difference.push_back(m.a.goals - m.b.goals);
    s.wins += m.a.goals > m.b.goals ? 1 : 0;
    s.draws += m.a.goals == m.b.goals ? 1 : 0;
    s.losses += m.a.goals < m.b.goals ? 1 : 0;
  }
  s.goalsFor = stats::meanInterval(goalsFor, 0.95);
  s.goalsAgainst = stats::meanInterval(goalsAgainst, 0.95);
  s.goalDifference = stats::meanInterval(difference, 0.95);
  s.tTest = stats::oneSampleTTest(difference);
  s.wilcoxon = stats::wilcoxonSignedRank(difference);
  s.a = teamSummary(results, true);
  s.b = teamSummary(results, false);
  return s;
}

std::string summaryJson(const TournamentResults& results) {
  const TournamentSummary s = summarize(results);
  nlohmann::json seeds = nlohmann::json::array();
  for (const MatchRecord& m : results.matches) seeds.push_back(m.seed);
  const nlohmann::json j = {
      {"team_a", results.setup.teamA},
      {"team_b", results.setup.teamB},
      {"seconds", results.setup.seconds},
      {"profile", results.setup.profile},
      {"matches", s.matches},
      {"seeds", seeds},
      {"wins", s.wins},
      {"draws", s.draws},
      {"losses", s.losses},
      {"goals_for", intervalJson(s.goalsFor)},
      {"goals_against", intervalJson(s.goalsAgainst)},
      {"goal_difference", intervalJson(s.goalDifference)},
      {"t_test", {{"t", s.tTest.t}, {"dof", s.tTest.dof}, {"p_two_sided", s.tTest.pTwoSided}}},
      {"wilcoxon_signed_rank",
       {{"non_zero", s.wilcoxon.nonZero},
        {"w_plus", s.wilcoxon.wPlus},
        {"w_minus", s.wilcoxon.wMinus},
        {"p_two_sided_exact", s.wilcoxon.pTwoSided}}},
      {"a", teamJson(s.a, results.setup.teamA)},
      {"b", teamJson(s.b, results.setup.teamB)}};
  return j.dump(2) + "\n";
}

void printSummary(const TournamentResults& results, std::ostream& out) {
  const TournamentSummary s = summarize(results);
  char line[256];
  out << "scorpius tournament: " << results.setup.teamA << " vs " << results.setup.teamB << ", "
      << s.matches << " matches of " << results.setup.seconds << " s";
  if (results.setup.profile != "embedded") out << " on profile " << results.setup.profile;
  out << "\n";
  auto interval = [&](const char* what, const stats::MeanInterval& ci) {
    std::snprintf(line, sizeof line, "  %-16s %6.2f  95%% CI [%.2f, %.2f]\n", what, ci.mean,
                  ci.low(), ci.high());
    out << line;
  };
  interval("goals for", s.goalsFor);
  interval("goals against", s.goalsAgainst);
  interval("goal difference", s.goalDifference);
  std::snprintf(line, sizeof line,
                "  won %d, drawn %d, lost %d; t-test t=%.3f (dof %d) p=%.4g; "
                "Wilcoxon W+=%.1f W-=%.1f p=%.4g (exact)\n",
                s.wins, s.draws, s.losses, s.tTest.t, s.tTest.dof, s.tTest.pTwoSided,
                s.wilcoxon.wPlus, s.wilcoxon.wMinus, s.wilcoxon.pTwoSided);
  out << line;
  for (const auto& [name, t] : {std::pair{results.setup.teamA, s.a}, {results.setup.teamB, s.b}}) {
    std::snprintf(line, sizeof line,
                  "  %-20s shots %.2f  possession %.0f%%  passes ok/kicked:", name.c_str(),
                  t.meanShots, 100.0 * t.meanPossession);
    out << line;
    for (std::size_t i = 0; i < kPassTypes; ++i) {
      out << " " << kPassTypeNames[i] << " " << t.passesCompleted[i] << "/" << t.passes[i];
    }
    out << "\n";
  }
}

}  // namespace scorpius::cli
