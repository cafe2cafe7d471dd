// protocol/agent_effectors.h and agent_perceptors.h against the real 0.7.3 agent traffic
// (fixtures/README.md sections 3.3 and 4.3).

#include <cmath>
#include <cstdio>

#include "fixture_lines.h"
#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"

namespace scorpius::protocol {
namespace {

using sim::testing::readTraffic;

TEST(AgentMessages, SphereSampleEveryPerceptParsesAndWritesBackByteForByte) {
  int recv = 0, agentStates = 0, withBall = 0, hear = 0, identity = 0;
  for (const auto& t : readTraffic("rcssserver3d-sphereagent-sample.txt")) {
    if (!t.received) continue;
    ++recv;
    auto p = parsePercept(t.payload, "sphere sample");
    ASSERT_TRUE(p.ok()) << t.lineNo << ": " << p.error().message;
    ASSERT_TRUE(p->gameState.has_value()) << t.lineNo;
    ASSERT_TRUE(p->vision.has_value()) << t.lineNo;
    EXPECT_TRUE(p->vision->myPos_m.has_value()) << t.lineNo;
    agentStates += p->agentState.has_value();
    withBall += p->vision->ball.has_value();
    hear += static_cast<int>(p->heard.size());
    identity += p->gameState->unum.has_value();
    EXPECT_EQ(writePercept(*p), t.payload) << "line " << t.lineNo;  // the exact inverse
  }
  EXPECT_EQ(recv, 150);
  EXPECT_EQ(agentStates, 15);  // every 10 cycles
  EXPECT_EQ(withBall, 47);
  EXPECT_EQ(hear, 1);
  EXPECT_EQ(identity, 1);  // unum/team only in the first GS after init
}

TEST(AgentMessages, SphereSampleFacts) {
  const auto lines = readTraffic("rcssserver3d-sphereagent-sample.txt");
  auto first = parsePercept(lines.front().payload);
  ASSERT_TRUE(first.ok());
  EXPECT_DOUBLE_EQ(first->serverTime_s, 5.68);
  ASSERT_TRUE(first->vision->ball);
  EXPECT_EQ(*first->vision->ball, (Polar{1.03, 90.00, -13.85}));  // before init, at (0, -1)
  EXPECT_EQ(first->agentState->battery, 100.0);
  EXPECT_EQ(first->agentState->temperature, 23.0);
  bool sawIdentity = false, sawHear = false;
  for (const auto& t : lines) {
    if (!t.received) continue;
    auto p = parsePercept(t.payload);
    ASSERT_TRUE(p.ok());
    if (p->gameState->unum) {
      EXPECT_EQ(*p->gameState->unum, 5);
      EXPECT_EQ(p->gameState->team, Side::Left);
      EXPECT_DOUBLE_EQ(p->serverTime_s, 5.72);
      sawIdentity = true;
    }
    for (const auto& h : p->heard) {
      EXPECT_EQ(h.team, "Sphere");
      EXPECT_DOUBLE_EQ(h.gameTime_s, 1.40);
      EXPECT_TRUE(h.self);
      EXPECT_EQ(h.message, "sphere");
      EXPECT_DOUBLE_EQ(p->serverTime_s, 7.92);
      sawHear = true;
    }
  }
  EXPECT_TRUE(sawIdentity);
  EXPECT_TRUE(sawHear);
}

TEST(AgentMessages, NaoSampleParsesWithOwnBodyAndHear) {
  int recv = 0, sees = 0, ownBody = 0, identity = 0, other = 0;
  bool heardHello50 = false;
  for (const auto& t : readTraffic("rcssserver3d-agent-sample.txt")) {
    if (!t.received) continue;
    ++recv;
    auto p = parsePercept(t.payload, "nao sample");
    ASSERT_TRUE(p.ok()) << t.lineNo << ": " << p.error().message;
    identity += p->gameState->unum.has_value();
    other += p->otherPerceptors > 0;
    for (const auto& h : p->heard) {
      if (h.message == "hello50") {
        heardHello50 = true;
        EXPECT_TRUE(h.self);
        EXPECT_EQ(h.team, "LeftTeam");
        EXPECT_DOUBLE_EQ(p->serverTime_s, 6.26);
      }
    }
    if (!p->vision) continue;
    ++sees;
    for (const auto& pl : p->vision->players) {
      if (pl.team == "LeftTeam" && pl.id == 1) {
        ++ownBody;
        EXPECT_FALSE(pl.parts.empty());
        EXPECT_FALSE(pl.parts.front().name.empty());  // (rlowerarm (pol ...)) form
      }
    }
  }
  EXPECT_EQ(recv, 132);
  EXPECT_EQ(sees, 44);
  EXPECT_EQ(ownBody, 43);  // the agent sees its own arms: filter by own id
  EXPECT_EQ(identity, 1);
  EXPECT_EQ(other, recv);  // GYR, ACC, HJ are skipped but counted
  EXPECT_TRUE(heardHello50);
}

TEST(AgentMessages, EverySendParsesAsEffectorsAndWritesBack) {
  for (const char* name :
       {"rcssserver3d-agent-sample.txt", "rcssserver3d-sphereagent-sample.txt"}) {
    int sends = 0;
    for (const auto& t : readTraffic(name)) {
      if (t.received) continue;
      ++sends;
      auto e = parseEffectors(t.payload, name);
      ASSERT_TRUE(e.ok()) << name << ":" << t.lineNo << ": " << e.error().message;
      ASSERT_EQ(e->size(), 1u);
      EXPECT_EQ(writeEffectors(*e), t.payload) << name << ":" << t.lineNo;
    }
    EXPECT_EQ(sends, std::string(name).find("sphere") != std::string::npos ? 80 : 131);
  }
  auto init = parseEffectors("(init (unum 5)(teamname Sphere))");
  ASSERT_TRUE(init.ok());
  EXPECT_EQ(std::get<InitCommand>(init->front()), (InitCommand{5, "Sphere"}));
  auto kick = parseEffectors("(kick 20 100)");
  EXPECT_EQ(std::get<KickCommand>(kick->front()), (KickCommand{20, 100}));
}

TEST(AgentMessages, BadEffectorsNameTheByte) {
  auto unknown = parseEffectors("(drive 1 0 0)(fly 3)", "agent 7");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("agent 7: byte 13"), std::string::npos)
      << unknown.error().message;
  auto nan = parseEffectors("(kick 0 nan)");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("finite"), std::string::npos);
  EXPECT_FALSE(parseEffectors("(drive 1 0").ok());
  EXPECT_FALSE(parseEffectors("(beam 1 2)").ok());
  EXPECT_FALSE(parseEffectors("(init (unum 1))").ok());
  EXPECT_TRUE(isValidSayMessage("hello50"));
  EXPECT_FALSE(isValidSayMessage("a(b"));
  EXPECT_FALSE(isValidSayMessage("with space"));
  EXPECT_FALSE(isValidSayMessage(std::string(21, 'x')));
}

TEST(AgentMessages, BadPerceptsAreErrors) {
  EXPECT_FALSE(parsePercept("(GS (t 0) (pm PlayOn))").ok());  // no time
  EXPECT_FALSE(parsePercept("(time (now 1))(GS (t 0) (pm Nonsense))").ok());
  auto bad = parsePercept("(time (now 1))(See (B (pol 1 x 3)))", "recv");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("recv: byte"), std::string::npos) << bad.error().message;
}

}  // namespace
}  // namespace scorpius::protocol

namespace scorpius::protocol {
namespace {

TEST(AgentMessages, FixedPointTextEqualsPrintf) {
  // The writer's own formatter against printf("%.2f") over ties, negatives and magnitudes.
  const double values[] = {0.0,   -0.0,   0.125,  0.135,      -0.004, -0.005, 1.005,    2.675,
                           15.01, -13.85, 99.995, 123456.789, -1e-9,  1e17,   0.994999, 0.995};
  for (double v : values) {
    Percept p;
    p.serverTime_s = v;
    char expect[64];
    std::snprintf(expect, sizeof expect, "(time (now %.2f))", v);
    EXPECT_EQ(writePercept(p), expect) << v;
  }
  for (int i = -20000; i <= 20000; i += 7) {
    Percept p;
    p.serverTime_s = i * 0.0013;
    char expect[64];
    std::snprintf(expect, sizeof expect, "(time (now %.2f))", i * 0.0013);
    ASSERT_EQ(writePercept(p), expect) << i;
  }
}

}  // namespace
}  // namespace scorpius::protocol
