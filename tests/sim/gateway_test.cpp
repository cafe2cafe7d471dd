// The agent gateway in-process and over TCP on loopback (handshake scene/init/beam, perceptors,
// drive, disconnect on junk, a silent agent timed out) and the monitor gateway on TCP (a stream
// the project's own MonitorDecoder accepts, trainer commands).

#include <atomic>
#include <cmath>
#include <thread>

#include "protocol/agent_perceptors.h"
#include "protocol/monitor_decoder.h"
#include "sim/match_server.h"
#include "sim/monitor_gateway.h"
#include "sim_test_util.h"
#include "tcp_client.h"

namespace scorpius::sim {
namespace {

using namespace std::chrono_literals;

MatchServerConfig quietConfig(std::chrono::milliseconds timeout) {
  MatchServerConfig c;
  c.syncTimeout = timeout;
  c.log = [](const std::string&) {};
  return c;
}

TEST(Gateway, InProcessHandshakeAndPerceptors) {
  MatchServer server(defaultSimParams(), 1, quietConfig(1000ms));
  auto port = server.connectInProcess();
  ASSERT_TRUE(port->send("(scene rsg/agent/sphere.rsg)(syn)").ok());
  server.runCycle();
  auto first = port->receive(0ms);
  ASSERT_TRUE(first.ok() && first->has_value());
  ASSERT_TRUE(protocol::parsePercept(**first).ok()) << **first;
  ASSERT_TRUE(port->send("(init (unum 7)(teamname Blue))(syn)").ok());
  server.runCycle();
  auto second = protocol::parsePercept(*port->receive(0ms).value());
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->gameState->unum, 7);
  EXPECT_EQ(second->gameState->team, Side::Left);
  // Oversized: the agent is dropped, the match goes on.
  ASSERT_TRUE(port->send(std::string(5000, ' ') + "(syn)").ok());
  server.runCycle();
  server.runCycle();
  EXPECT_EQ(server.state().warnings.oversizedMessage, 1u);
  EXPECT_EQ(server.connectedAgents(), 0u);
  EXPECT_FALSE(port->send("(syn)").ok());
}

TEST(Gateway, TcpAgentJoinsPlaysAndIsDroppedForJunk) {
  // The server loop spins through empty cycles until the agent has joined, so the kick-off wait
  // may already be over when it inits; an automatic kick-off would then refuse its beam.
  SimParams params = defaultSimParams();
  params.profile.referee.autoKickOff = false;
  MatchServer server(params, 2, quietConfig(2000ms));
  ASSERT_TRUE(server.listen("127.0.0.1", 0).ok());
  std::atomic<bool> stop{false};
  std::thread loop([&] {
    for (int i = 0; i < 100000 && !stop; ++i) server.runCycle();
  });
  testing::TcpClient agent(server.tcpPort());
  ASSERT_TRUE(agent.connected());
  ASSERT_TRUE(agent.sendFrame("(scene rsg/agent/sphere.rsg)(syn)"));
  auto m = agent.receive();
  ASSERT_TRUE(m.has_value());
  ASSERT_TRUE(agent.sendFrame("(init (unum 3)(teamname TcpTeam))(syn)"));
  auto joined = protocol::parsePercept(agent.receive().value_or(""));
  ASSERT_TRUE(joined.ok());
  EXPECT_EQ(joined->gameState->unum, 3);
  ASSERT_TRUE(agent.sendFrame("(beam -6 0 0)(syn)"));
  double firstX = 0, lastX = 0;
  int sees = 0;
  for (int i = 0; i < 60; ++i) {
    auto msg = agent.receive();
    ASSERT_TRUE(msg.has_value()) << i;
    auto p = protocol::parsePercept(*msg);
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_TRUE(p->gameState.has_value()) << i;
    EXPECT_EQ(p->gameState->playMode, PlayMode::BeforeKickOff) << i;
    if (p->vision && p->vision->myPos_m) {
      // Percepts already in flight when the beam was sent still show the init spot: the beam
      // shows from the first See near x = -6 on (as on the real server, two messages later).
      const double x = (*p->vision->myPos_m)[0];
      if (sees > 0 || std::abs(x + 6) <= 0.3) {
        if (sees++ == 0) firstX = x;
        lastX = x;
      }
    }
    ASSERT_TRUE(agent.sendFrame("(drive 100 0 0)(syn)"));
  }
  EXPECT_GT(sees, 15);
  EXPECT_NEAR(firstX, -6, 0.3);
  EXPECT_GT(lastX, firstX + 0.5);              // driven along +x
  ASSERT_TRUE(agent.sendFrame("(drive 1 0"));  // malformed: dropped
  while (agent.receive(3000).has_value()) {
  }
  EXPECT_TRUE(agent.closedByServer());
  stop = true;
  loop.join();
  EXPECT_EQ(server.state().warnings.malformedMessage, 1u);
  EXPECT_EQ(server.connectedAgents(), 0u);
}

TEST(Gateway, SilentAgentIsTimedOutAndTheMatchGoesOn) {
  MatchServer server(defaultSimParams(), 3, quietConfig(40ms));
  ASSERT_TRUE(server.listen("127.0.0.1", 0).ok());
  testing::TcpClient silent(server.tcpPort());
  ASSERT_TRUE(silent.connected());
  for (int i = 0; i < 20; ++i) server.runCycle();
  EXPECT_GE(server.state().warnings.syncTimeout, 3u);
  EXPECT_EQ(server.connectedAgents(), 0u);
  EXPECT_EQ(server.state().cycle, 20);
}

TEST(Gateway, OversizedTcpFrameDropsOnlyThatAgent) {
  MatchServer server(defaultSimParams(), 5, quietConfig(200ms));
  ASSERT_TRUE(server.listen("127.0.0.1", 0).ok());
  testing::TcpClient good(server.tcpPort()), bad(server.tcpPort());
  ASSERT_TRUE(good.sendFrame("(scene rsg/agent/sphere.rsg)(syn)"));
  ASSERT_TRUE(bad.sendRaw(std::string("\x00\x01\x86\xa0", 4) + "(syn)"));  // 100000 bytes
  for (int i = 0; i < 3; ++i) {
    server.runCycle();
    (void)good.receive(1000);
    ASSERT_TRUE(good.sendFrame("(syn)"));
  }
  EXPECT_EQ(server.state().warnings.oversizedMessage, 1u);
  EXPECT_EQ(server.connectedAgents(), 1u);
  EXPECT_FALSE(bad.receive(200).has_value());
  EXPECT_TRUE(bad.closedByServer());
}

TEST(MonitorGateway, StreamsADecodableSceneAndAcceptsTrainerCommands) {
  const SimParams p = defaultSimParams();
  MatchServer server(p, 4, quietConfig(1000ms));
  MonitorGatewayConfig mc;
  mc.log = [](const std::string&) {};
  MonitorGateway monitors(mc);
  ASSERT_TRUE(monitors.listen("127.0.0.1", 0).ok());
  auto port = server.connectInProcess();
  testing::TcpClient viewer(monitors.port());
  ASSERT_TRUE(viewer.connected());
  ASSERT_TRUE(viewer.sendFrame("(playMode PlayOn)(ball (pos 3 2 0.042)(vel 1 0 0))"));
  protocol::MonitorDecoder decoder;
  int messages = 0;
  auto cycle = [&](const std::string& agentMessage) {
    ASSERT_TRUE(port->send(agentMessage).ok());
    StepEvents ev = server.runCycle();
    monitors.update(server.params(), server.mutableState(), ev.events);
    (void)port->receive(0ms);
  };
  cycle("(scene rsg/agent/sphere.rsg)(syn)");
  cycle("(init (unum 1)(teamname Blue))(syn)");
  for (int i = 0; i < 40; ++i) {
    cycle("(syn)");
    while (auto payload = viewer.receive(messages == 0 ? 2000 : 0)) {
      ASSERT_TRUE(decoder.decode(*payload).ok()) << payload->substr(0, 200);
      ++messages;
    }
  }
  EXPECT_GE(messages, 15);
  EXPECT_GE(decoder.stats().fullScenes, 1u);
  EXPECT_GE(decoder.stats().deltas, 10u);
  EXPECT_EQ(server.state().referee.playMode, PlayMode::PlayOn);
  const Frame f = decoder.frame();
  EXPECT_NEAR(f.ball.pos_m.x(), server.state().ball.pos_m.x(), 0.05);  // the ball rolls on
  EXPECT_GT(f.ball.pos_m.x(), 3.2);
  EXPECT_EQ(f.players.size(), 1u);
  EXPECT_EQ(f.game.playMode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace scorpius::sim
