#include "monitor/match_report.h"

#include <iomanip>
#include <ostream>

#include <nlohmann/json.hpp>

namespace scorpius::cli {
namespace {

constexpr const char* kStrategyNames[4] = {"Danger", "Careful", "Attack", "GoodToGoal"};
constexpr const char* kPassNames[3] = {"secure", "normal", "risky"};

double share(std::uint64_t part, std::uint64_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}

nlohmann::json teamJson(const TeamStats& t, const std::string& kind, std::uint64_t cycles) {
  nlohmann::json passes = nlohmann::json::object();
  for (std::size_t i = 0; i < 3; ++i) {
    passes[kPassNames[i]] = {{"kicked", t.passes[i]}, {"completed", t.passesCompleted[i]}};
  }
  std::uint64_t decisions = 0;
  for (auto n : t.strategyDecisions) decisions += n;
  nlohmann::json strategy = nlohmann::json::object();
  for (std::size_t i = 0; i < 4; ++i) {
    strategy[kStrategyNames[i]] = share(t.strategyDecisions[i], decisions);
  }
  return {{"name", t.name},
          {"kind", kind},
          {"goals", t.goals},
          {"kicks", t.kicks},
          {"shots", t.shots},
          {"passes", passes},
          {"possession", share(t.possessionCycles, cycles)},
          {"strategy_share", strategy}};
}

void printTeamRow(const TeamStats& t, std::uint64_t cycles, std::ostream& out) {
  out << "  " << std::left << std::setw(12) << t.name << std::right << std::setw(6) << t.goals
      << std::setw(7) << t.kicks << std::setw(7) << t.shots;
  for (std::size_t i = 0; i < 3; ++i) {
    out << std::setw(6) << t.passesCompleted[i] << "/" << std::left << std::setw(3) << t.passes[i]
        << std::right;
  }
  out << std::setw(9) << std::fixed << std::setprecision(0)
      << 100.0 * share(t.possessionCycles, cycles) << "%\n";
  out.unsetf(std::ios::fixed);
}

}  // namespace

void printMatchSummary(const EmbeddedMatch& match, std::uint64_t seed, std::ostream& out) {
  const TeamStats& l = match.stats().team(Side::Left);
  const TeamStats& r = match.stats().team(Side::Right);
  out << "scorpius match: " << match.team(Side::Left).config().name << " " << l.goals << ":"
      << r.goals << " " << match.team(Side::Right).config().name << " after " << match.gameTime_s()
      << " s of game time (seed " << seed << ")\n";
  out << "  team         goals  kicks  shots  passes ok/kicked: secure normal risky  possession\n";
  printTeamRow(l, match.stats().cycles(), out);
  printTeamRow(r, match.stats().cycles(), out);
}

std::string matchResultJson(const EmbeddedMatch& match, std::uint64_t seed) {
  const auto& stats = match.stats();
  const nlohmann::json j = {
      {"seed", seed},
      {"game_time_s", match.gameTime_s()},
      {"cycles", stats.cycles()},
      {"left", teamJson(stats.team(Side::Left),
                        std::string(agent::teamKindName(match.team(Side::Left).config().kind)),
                        stats.cycles())},
      {"right", teamJson(stats.team(Side::Right),
                         std::string(agent::teamKindName(match.team(Side::Right).config().kind)),
                         stats.cycles())},
  };
  return j.dump(2) + "\n";
}

}  // namespace scorpius::cli
