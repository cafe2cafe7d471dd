// Issue 9 fault tests of the agent gateway: 21 scripted agents play while a 22nd floods the
// server with oversized, malformed, too deeply nested or too many messages. The flooder is
// disconnected with one clear log line, and every other agent receives exactly the percepts it
// receives in the same match without the flooder, byte for byte. Also: connection limit,
// a silent agent timed out over TCP while others play, loopback binding.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/match_server.h"
#include "sim_test_util.h"
#include "tcp_client.h"

namespace scorpius::sim {
namespace {

using namespace std::chrono_literals;

constexpr int kPlayers = 21;
constexpr int kCycles = 160;     // past the automatic kick-off at 2 s, into PlayOn
constexpr int kFloodCycle = 50;  // the flooder sends plain (syn) before this cycle

// What a scripted player sends in a cycle: join, beam to a spot, then drive at the ball and kick.
std::string playerMessage(int i, int cycle) {
  const bool left = i < 11;
  const int unum = left ? i + 1 : i - 10;
  if (cycle == 0) return "(scene rsg/agent/sphere.rsg)(syn)";
  if (cycle == 1) {
    return "(init (unum " + std::to_string(unum) + ")(teamname " + (left ? "Alpha" : "Beta") +
           "))(syn)";
  }
  const bool kickOffTaker = left && unum == 1;
  if (cycle == 2) {
    if (kickOffTaker) return "(beam -0.3 0 0)(syn)";
    return "(beam " + std::to_string(-1 - unum) + " " + std::to_string(unum - 6) + " 0)(syn)";
  }
  // Pressed against the half-way line (the referee keeps it in its half), it takes the kick-off
  // with the first kick after BeforeKickOff.
  if (kickOffTaker) return "(drive 20 0 0)(kick 0 30)(syn)";
  std::string m =
      "(drive " + std::to_string(40 + 5 * unum) + " " + std::to_string(6 - unum) + " 0)";
  if (cycle % 25 == 0) m += "(kick 10 40)(pantilt 30 0)";
  if (cycle % 40 == 0) m += "(say p" + std::to_string(i) + ")";
  return m + "(syn)";
}

struct MatchRun {
  std::vector<std::vector<std::string>> percepts;  // per player, in order
  std::vector<std::string> log;
  SimState state;
};

// Plays kCycles cycles. `flood` (when set) is called every cycle for the extra agent, which
// connects after player `floodAfter`.
MatchRun play(std::uint64_t seed, const std::function<void(protocol::AgentPort&, int)>& flood,
              int floodAfter = 10) {
  MatchRun run;
  MatchServerConfig config;
  config.syncTimeout = 2000ms;
  config.log = [&run](const std::string& line) { run.log.push_back(line); };
  MatchServer server(defaultSimParams(), seed, config);
  std::vector<std::unique_ptr<protocol::AgentPort>> players;
  std::unique_ptr<protocol::AgentPort> flooder;
  for (int i = 0; i < kPlayers; ++i) {
    players.push_back(server.connectInProcess());
    if (flood && i == floodAfter) flooder = server.connectInProcess();
  }
  run.percepts.resize(kPlayers);
  for (int cycle = 0; cycle < kCycles; ++cycle) {
    for (int i = 0; i < kPlayers; ++i) {
      while (auto m = players[i]->receive(0ms)) {
        if (!m->has_value()) break;
        run.percepts[i].push_back(**m);
      }
      EXPECT_TRUE(players[i]->send(playerMessage(i, cycle)).ok()) << i << " at " << cycle;
    }
    if (flooder) {
      if (cycle < kFloodCycle) {
        EXPECT_TRUE(flooder->send("(syn)").ok());
      } else {
        flood(*flooder, cycle);
      }
    }
    server.runCycle();
  }
  run.state = server.state();
  return run;
}

// The players' bodies and the ball, without the flooder's (disconnected, bodiless) slot.
std::uint64_t stateHashOfPlayers(SimState s) {
  s.agents.erase(std::remove_if(s.agents.begin(), s.agents.end(),
                                [](const AgentBody& a) { return !a.hasBody; }),
                 s.agents.end());
  s.warnings = {};
  return stateHash(s);
}

void expectOthersUnaffected(const MatchRun& base, const MatchRun& flooded) {
  for (int i = 0; i < kPlayers; ++i) {
    ASSERT_EQ(base.percepts[i].size(), flooded.percepts[i].size()) << "player " << i;
    EXPECT_GT(base.percepts[i].size(), static_cast<std::size_t>(kCycles - 5));
    for (std::size_t k = 0; k < base.percepts[i].size(); ++k) {
      ASSERT_EQ(base.percepts[i][k], flooded.percepts[i][k]) << "player " << i << " msg " << k;
    }
  }
  EXPECT_EQ(base.state.referee.playMode, flooded.state.referee.playMode);
  // The match went on: kicked off and played on past the flood.
  EXPECT_NE(flooded.state.referee.playMode, PlayMode::BeforeKickOff);
  EXPECT_NE(flooded.state.referee.playMode, PlayMode::KickOffLeft);
  EXPECT_EQ(base.state.referee.gameCycles, flooded.state.referee.gameCycles);
  EXPECT_EQ(stateHashOfPlayers(base.state), stateHashOfPlayers(flooded.state));
}

int linesWith(const MatchRun& r, const std::string& what) {
  int n = 0;
  for (const auto& l : r.log) n += l.find(what) != std::string::npos;
  return n;
}

class Flooder : public ::testing::Test {
 protected:
  static const MatchRun& baseline() {
    static const MatchRun base = play(11, nullptr);
    return base;
  }
};

TEST_F(Flooder, OversizedMessagesDisconnectOnlyTheFlooder) {
  const MatchRun r = play(11, [](protocol::AgentPort& p, int) {
    (void)p.send("(say " + std::string(8000, 'x') + ")(syn)");
  });
  expectOthersUnaffected(baseline(), r);
  EXPECT_EQ(r.state.warnings.oversizedMessage, 1u);
  EXPECT_EQ(linesWith(r,
                      "sim: cycle 50: agent in-process #12 disconnected: message of 8011 "
                      "bytes exceeds 4096"),
            1);
}

TEST_F(Flooder, MalformedMessagesDisconnectOnlyTheFlooder) {
  const MatchRun r = play(11, [](protocol::AgentPort& p, int) { (void)p.send("(drive 1 0)(syn"); });
  expectOthersUnaffected(baseline(), r);
  EXPECT_EQ(r.state.warnings.malformedMessage, 1u);
  EXPECT_EQ(linesWith(r, "in-process #12 disconnected: in-process #12 message: byte"), 1);
}

TEST_F(Flooder, NestingBombIsRefusedByTheDepthLimit) {
  const MatchRun r = play(11, [](protocol::AgentPort& p, int) {
    (void)p.send(std::string(2000, '(') + std::string(2000, ')'));
  });
  expectOthersUnaffected(baseline(), r);
  EXPECT_EQ(r.state.warnings.malformedMessage, 1u);
  // The reader stops at the ninth '(' (byte 8): MatchServerConfig::maxNestingDepth = 8.
  EXPECT_EQ(linesWith(r, "message: byte 8: nesting deeper than 8 levels"), 1)
      << (r.log.empty() ? "" : r.log.back());
}

TEST_F(Flooder, TooManyMessagesAreAFlood) {
  const MatchRun r = play(11, [](protocol::AgentPort& p, int) {
    for (int k = 0; k < 500; ++k) (void)p.send("(pantilt 1 0)");
  });
  expectOthersUnaffected(baseline(), r);
  EXPECT_EQ(r.state.warnings.flood, 1u);
  EXPECT_EQ(linesWith(r, "disconnected: flood: more than 64 messages queued"), 1);
}

TEST_F(Flooder, ADifferentSeedChangesThePercepts) {
  // The comparison above can fail: the same players with another seed see other noise.
  const MatchRun other = play(12, nullptr);
  EXPECT_NE(other.percepts[0], baseline().percepts[0]);
}

TEST(GatewayLimits, ConnectionsBeyondTheLimitAreRefused) {
  MatchServerConfig config;
  config.syncTimeout = 50ms;
  config.maxConnections = 2;
  std::vector<std::string> log;
  config.log = [&log](const std::string& l) { log.push_back(l); };
  MatchServer server(defaultSimParams(), 4, config);
  ASSERT_TRUE(server.listen("127.0.0.1", 0).ok());
  testing::TcpClient a(server.tcpPort()), b(server.tcpPort()), c(server.tcpPort());
  ASSERT_TRUE(a.sendFrame("(syn)") && b.sendFrame("(syn)"));
  server.runCycle();
  EXPECT_EQ(server.connectedAgents(), 2u);
  EXPECT_EQ(server.state().warnings.refusedConnection, 1u);
  EXPECT_FALSE(c.receive(500).has_value());
  EXPECT_TRUE(c.closedByServer());
  int refused = 0;
  for (const auto& l : log)
    refused += l.find("refused: already 2 connections") != std::string::npos;
  EXPECT_EQ(refused, 1);
}

TEST(GatewayLimits, SilentTcpAgentIsTimedOutWhileAnotherPlays) {
  MatchServerConfig config;
  config.syncTimeout = 30ms;
  config.log = [](const std::string&) {};
  MatchServer server(defaultSimParams(), 6, config);
  ASSERT_TRUE(server.listen("127.0.0.1", 0).ok());
  testing::TcpClient silent(server.tcpPort());
  auto player = server.connectInProcess();
  for (int cycle = 0; cycle < 12; ++cycle) {
    ASSERT_TRUE(player->send(playerMessage(0, cycle)).ok());
    server.runCycle();
    while (auto m = player->receive(0ms)) {
      if (!m->has_value()) break;
    }
  }
  EXPECT_EQ(server.state().warnings.syncTimeout, 3u);  // maxMissedSyncs, then dropped
  EXPECT_EQ(server.connectedAgents(), 1u);
  EXPECT_TRUE(server.state().agents[0].hasBody);  // the player joined and stays
  EXPECT_FALSE(server.state().agents[1].connected);
  EXPECT_FALSE(silent.receive(200).has_value());
  EXPECT_TRUE(silent.closedByServer());
}

TEST(GatewayLimits, ABadBindAddressIsAClearError) {
  MatchServer server(defaultSimParams(), 7);
  const Status bad = server.listen("300.1.2.3", 0);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "agent gateway: 300.1.2.3: not an IPv4 address");
}

}  // namespace
}  // namespace scorpius::sim
