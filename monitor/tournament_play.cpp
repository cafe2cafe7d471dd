#include "monitor/tournament_play.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "monitor/embedded_match.h"
#include "monitor/team_spec.h"

namespace scorpius::cli {
namespace {

Result<MatchConfig> configFor(const TournamentPlan& plan, std::uint64_t seed) {
  auto a = parseTeamSpec(plan.setup.teamA, plan.assetDir);
  if (!a) return Error{"--left: " + a.error().message};
  auto b = parseTeamSpec(plan.setup.teamB, plan.assetDir);
  if (!b) return Error{"--right: " + b.error().message};
  MatchConfig c;
  c.params = plan.params;
  c.seed = seed;
  c.seconds = plan.setup.seconds;
  const bool swapped = swappedForSeed(seed);
  auto& leftSpec = swapped ? b : a;
  auto& rightSpec = swapped ? a : b;
  c.left = std::move(leftSpec).value();
  c.right = std::move(rightSpec).value();
  if (c.left.name == c.right.name) c.right.name += "2";  // the server needs two team names
  c.left.serverProfile = c.right.serverProfile = plan.serverProfile;
  // A tournament reads the traces' strategies only, never their predicted ball paths: the
  // same matches without computing them (TeamConfig::ballPathsInTraces, docs/team.md).
  c.left.ballPathsInTraces = c.right.ballPathsInTraces = false;
  return c;
}

// The ball's section along the field in `side`'s attacking frame: 0 at its own goal line.
int ballSection(const sim::SimParams& params, const sim::SimState& state, Side side) {
  const double length = params.field.length_m;
  const double x = side == Side::Right ? -state.ball.pos_m.x() : state.ball.pos_m.x();
  const int section = static_cast<int>(std::floor((x + length / 2.0) / length * kBallSections));
  return std::clamp(section, 0, kBallSections - 1);
}

void countSections(const EmbeddedMatch& m, Side side, TeamRecord& team) {
  auto& counts =
      team.strategyBySection[static_cast<std::size_t>(ballSection(m.params(), m.state(), side))];
  for (const DecisionTrace& t : m.traces(side)) {
    if (t.strategy.evaluated && t.strategy.chosen >= 0 && t.strategy.chosen < kStrategies) {
      ++counts[static_cast<std::size_t>(t.strategy.chosen)];
    }
  }
}

void copyStats(const TeamStats& s, TeamRecord& t) {
  t.goals = s.goals;
  t.kicks = s.kicks;
  t.shots = s.shots;
  t.passes = s.passes;
  t.passesCompleted = s.passesCompleted;
  t.possessionCycles = s.possessionCycles;
}

// Plays the whole match; `onSecond` after every second of game time (for the progress bar).
Result<MatchRecord> play(EmbeddedMatch& m, std::uint64_t seed,
                         const std::function<void(double)>& onSecond) {
  MatchRecord r;
  r.seed = seed;
  r.swapped = swappedForSeed(seed);
  TeamRecord& left = r.swapped ? r.b : r.a;
  TeamRecord& right = r.swapped ? r.a : r.b;
  double reported_s = 0.0;
  while (!m.finished()) {
    const int goalsLeft = m.state().referee.scoreLeft;
    const int goalsRight = m.state().referee.scoreRight;
    if (Status s = m.step(); !s)
      return Error{"seed " + std::to_string(seed) + ": " + s.error().message};
    if (m.state().referee.scoreLeft > goalsLeft) left.goalTimes_s.push_back(m.gameTime_s());
    if (m.state().referee.scoreRight > goalsRight) right.goalTimes_s.push_back(m.gameTime_s());
    countSections(m, Side::Left, left);
    countSections(m, Side::Right, right);
    if (m.gameTime_s() >= reported_s + 1.0) {
      reported_s = m.gameTime_s();
      onSecond(reported_s);
    }
  }
  r.gameTime_s = m.gameTime_s();
  r.cycles = m.stats().cycles();
  copyStats(m.stats().team(Side::Left), left);
  copyStats(m.stats().team(Side::Right), right);
  return r;
}

// `engines` holds the teams' fuzzy engines across the tournament's matches: their surfaces
// are sampled once per process instead of twice per match (the same samples, the same play).
Result<MatchRecord> playSeed(const TournamentPlan& plan, std::uint64_t seed,
                             agent::TeamEngineCache& engines,
                             const std::function<void(double)>& onSecond) {
  auto config = configFor(plan, seed);
  if (!config) return config.error();
  auto match = EmbeddedMatch::create(*config, engines);
  if (!match) return Error{"seed " + std::to_string(seed) + ": " + match.error().message};
  return play(**match, seed, onSecond);
}

}  // namespace

Result<MatchRecord> playTournamentMatch(const TournamentPlan& plan, std::uint64_t seed) {
  agent::TeamEngineCache engines;
  return playSeed(plan, seed, engines, [](double) {});
}

Result<TournamentResults> playTournament(const TournamentPlan& plan,
                                         const TournamentProgress& progress) {
  const std::size_t n = plan.seeds.size();
  std::vector<std::optional<Result<MatchRecord>>> records(n);
  std::vector<double> played(n, 0.0);
  int finished = 0;
  const double total_s = plan.setup.seconds * static_cast<double>(n);
  auto report = [&](std::size_t i, double seconds, bool done) {
    played[i] = seconds;
    finished += done ? 1 : 0;
    double sum = 0.0;
    for (double p : played) sum += p;
    if (progress) progress(sum, finished, total_s);
  };
  agent::TeamEngineCache engines;
  for (std::size_t i = 0; i < n; ++i) {
    records[i].emplace(
        playSeed(plan, plan.seeds[i], engines, [&](double s) { report(i, s, false); }));
    report(i, plan.setup.seconds, true);
  }
  TournamentResults results;
  results.setup = plan.setup;
  for (auto& r : records) {
    if (!*r) return r->error();
    results.matches.push_back(std::move(*r).value());
  }
  std::sort(results.matches.begin(), results.matches.end(),
            [](const MatchRecord& x, const MatchRecord& y) { return x.seed < y.seed; });
  return results;
}

}  // namespace scorpius::cli
