// Whole teams in a seeded in-process match: scorpius (the full method) against the baseline
// (the paper's previous version), 11 v 11, through the same AgentPorts a real server uses.

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "agent/team/team.h"
#include "sim/match_server.h"
#include "tests/sanitized_build.h"

namespace scorpius::agent {
namespace {

const std::string kAssets = SCORPIUS_ASSET_DIR;

struct MatchOutcome {
  int scoreLeft = 0, scoreRight = 0;
  std::uint64_t hash = 0;
  int kicks = 0, kicksLeft = 0, kicksRight = 0, touches = 0, goals = 0;
  double ballTravel_m = 0.0;  // summed per-cycle ball displacement
  std::size_t agentsAtEnd = 0;
  std::vector<std::string> log;          // the server's event lines (drops, refusals)
  std::vector<std::string> actionsLeft;  // the left team's actions on the last cycle
};

std::vector<std::unique_ptr<protocol::AgentPort>> connect(sim::MatchServer& server, int n) {
  std::vector<std::unique_ptr<protocol::AgentPort>> ports;
  ports.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ports.push_back(server.connectInProcess());
  return ports;
}

// shared: both teams take clones of these engines (Team::create's second form); nullptr: each
// team loads its own.
MatchOutcome playMatch(std::uint64_t seed, double gameSeconds, int players,
                       const TeamEngines* shared = nullptr) {
  MatchOutcome out;
  sim::MatchServerConfig sc;
  sc.log = [&out](const std::string& line) { out.log.push_back(line); };
  sim::MatchServer server(sim::defaultSimParams(), seed, sc);
  TeamConfig lc = scorpiusTeam("Scorpius", kAssets);
  lc.hint = Side::Left;
  TeamConfig rc = baselineTeam("Baseline", kAssets);
  rc.hint = Side::Right;
  auto left = shared ? Team::create(lc, connect(server, players), *shared)
                     : Team::create(lc, connect(server, players));
  auto right = shared ? Team::create(rc, connect(server, players), *shared)
                      : Team::create(rc, connect(server, players));
  EXPECT_TRUE(left.ok()) << (left.ok() ? "" : left.error().message);
  EXPECT_TRUE(right.ok()) << (right.ok() ? "" : right.error().message);
  if (!left.ok() || !right.ok()) return out;
  const int maxCycles = static_cast<int>((gameSeconds + 10.0) / 0.02);
  Eigen::Vector3d lastBall = server.state().ball.pos_m;
  for (int c = 0; c < maxCycles; ++c) {
    Status ls = left.value()->step();
    Status rs = right.value()->step();
    EXPECT_TRUE(ls.ok()) << (ls.ok() ? "" : ls.error().message);
    EXPECT_TRUE(rs.ok()) << (rs.ok() ? "" : rs.error().message);
    if (!ls.ok() || !rs.ok()) break;
    const sim::StepEvents ev = server.runCycle();
    for (const auto& e : ev.events) {
      if (e.kind == sim::EventKind::Kick) {
        ++out.kicks;
        const Side s = server.state().agents.at(e.agent).id.side;
        (s == Side::Left ? out.kicksLeft : out.kicksRight)++;
      }
      if (e.kind == sim::EventKind::Goal) ++out.goals;
      if (e.kind == sim::EventKind::Touch) ++out.touches;
    }
    out.ballTravel_m += (server.state().ball.pos_m - lastBall).head<2>().norm();
    lastBall = server.state().ball.pos_m;
    if (sim::gameTime_s(server.params(), server.state()) >= gameSeconds) break;
  }
  out.scoreLeft = server.state().referee.scoreLeft;
  out.scoreRight = server.state().referee.scoreRight;
  out.hash = sim::stateHash(server.state());
  out.agentsAtEnd = server.connectedAgents();
  for (const auto& t : left.value()->traces()) out.actionsLeft.push_back(t.action);
  return out;
}

TEST(Match, ElevenAgainstElevenPlaysDeterministically) {
  const double seconds = test::matchSeconds(40.0, 15.0);
  const MatchOutcome a = playMatch(7, seconds, 11);
  const MatchOutcome b = playMatch(7, seconds, 11);
  for (const auto& line : a.log) ADD_FAILURE() << "server: " << line;
  EXPECT_EQ(a.agentsAtEnd, 22u);
  // Players actually play: both teams kick and the ball travels far beyond the kick-off spot.
  EXPECT_GT(a.kicksLeft, 0);
  EXPECT_GT(a.kicksRight, 0);
  EXPECT_GT(a.ballTravel_m, 30.0);
  EXPECT_EQ(a.scoreLeft, b.scoreLeft);
  EXPECT_EQ(a.scoreRight, b.scoreRight);
  EXPECT_EQ(a.kicks, b.kicks);
  EXPECT_EQ(a.hash, b.hash);
  std::cout << "score " << a.scoreLeft << ":" << a.scoreRight << " kicks " << a.kicksLeft << "/"
            << a.kicksRight << " touches " << a.touches << " ball travel " << a.ballTravel_m
            << " m\n";
}

TEST(Match, DifferentSeedsGiveDifferentMatches) {
  const MatchOutcome a = playMatch(7, 5.0, 2);
  const MatchOutcome c = playMatch(8, 5.0, 2);
  EXPECT_NE(a.hash, c.hash);
}

TEST(Team, CreateRejectsBadInput) {
  auto none = Team::create(scorpiusTeam("Scorpius", kAssets), {});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no ports"), std::string::npos);
  sim::MatchServerConfig sc;
  sc.log = [](const std::string&) {};
  sim::MatchServer server(sim::defaultSimParams(), 1, sc);
  auto missing = Team::create(scorpiusTeam("Scorpius", "/nonexistent"), connect(server, 1));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/params/agent.json"), std::string::npos)
      << missing.error().message;
  EXPECT_FALSE(parseTeamKind("scorpio").ok());
  EXPECT_EQ(parseTeamKind("baseline").value(), TeamKind::Baseline);
}

// Engines loaded once and shared (EmbeddedMatch, the tournament, bench_match): the clones share
// the sampled surfaces and the teams play the match of teams that load their own.
TEST(Team, SharedEnginesPlayTheSameMatchAsOwnEngines) {
  TeamEngineCache cache;
  auto engines = cache.forDir(kAssets);
  ASSERT_TRUE(engines.ok()) << engines.error().message;
  auto again = cache.forDir(kAssets);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(engines.value(), again.value());  // loaded once
  const TeamEngines& e = *engines.value();
  EXPECT_EQ(&e.passType.clone().surface(), &e.passType.surface());
  EXPECT_EQ(&e.strategy.clone().surface(), &e.strategy.surface());
  EXPECT_EQ(&e.positioning.clone().surface(), &e.positioning.surface());
  const MatchOutcome own = playMatch(7, 5.0, 2);
  const MatchOutcome shared = playMatch(7, 5.0, 2, &e);
  EXPECT_EQ(own.agentsAtEnd, 4u);
  ASSERT_EQ(own.actionsLeft.size(), 2u);
  EXPECT_FALSE(own.actionsLeft[0].empty());
  EXPECT_EQ(own.hash, shared.hash);
  EXPECT_EQ(own.kicks, shared.kicks);
  EXPECT_EQ(own.touches, shared.touches);
  EXPECT_EQ(own.actionsLeft, shared.actionsLeft);

  sim::MatchServerConfig sc;
  sc.log = [](const std::string&) {};
  sim::MatchServer server(sim::defaultSimParams(), 1, sc);
  auto elsewhere = Team::create(scorpiusTeam("Scorpius", "/elsewhere"), connect(server, 1), e);
  ASSERT_FALSE(elsewhere.ok());
  EXPECT_NE(elsewhere.error().message.find("fuzzy engines loaded from " + kAssets),
            std::string::npos)
      << elsewhere.error().message;
  auto missing = cache.forDir("/nonexistent");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/fuzzy/strategy.fll"), std::string::npos)
      << missing.error().message;
}

TEST(Team, OnePlayerFinishesItsHandshakeAndTraces) {
  sim::MatchServerConfig sc;
  sc.log = [](const std::string&) {};
  sim::MatchServer server(sim::defaultSimParams(), 3, sc);
  TeamConfig cfg = scorpiusTeam("Solo", kAssets);
  cfg.hint = Side::Left;
  auto team = Team::create(cfg, connect(server, 1));
  ASSERT_TRUE(team.ok()) << team.error().message;
  for (int c = 0; c < 20 && !team.value()->ready(); ++c) {
    ASSERT_TRUE(team.value()->step().ok());
    server.runCycle();
  }
  ASSERT_TRUE(team.value()->ready());
  ASSERT_TRUE(team.value()->step().ok());
  EXPECT_EQ(team.value()->side(), Side::Left);
  ASSERT_EQ(team.value()->traces().size(), 1u);
  EXPECT_EQ(team.value()->traces()[0].player.unum, 1);
  EXPECT_EQ(team.value()->traces()[0].action, "Beam");  // BeforeKickOff
}

}  // namespace
}  // namespace scorpius::agent
