// parsePercept's streaming path (readServerLayout) against the general tree reader
// (parsePerceptGeneral) on the real 0.7.3 traffic (fixtures/README.md sections 3.3 and 4.3):
// the server layouts must take the fast path, and every input, fast or not, must give the
// general reader's result or its error message.

#include <cmath>
#include <string>
#include <vector>

#include "fixture_lines.h"
#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"

namespace scorpius::protocol {
namespace {

using sim::testing::readTraffic;

void expectSame(const Percept& a, const Percept& b, const std::string& where) {
  EXPECT_EQ(a.serverTime_s, b.serverTime_s) << where;
  ASSERT_EQ(a.gameState.has_value(), b.gameState.has_value()) << where;
  if (a.gameState) {
    EXPECT_EQ(a.gameState->unum, b.gameState->unum) << where;
    EXPECT_EQ(a.gameState->team, b.gameState->team) << where;
    EXPECT_EQ(a.gameState->scoreLeft, b.gameState->scoreLeft) << where;
    EXPECT_EQ(a.gameState->scoreRight, b.gameState->scoreRight) << where;
    EXPECT_EQ(a.gameState->gameTime_s, b.gameState->gameTime_s) << where;
    EXPECT_EQ(a.gameState->playMode, b.gameState->playMode) << where;
  }
  ASSERT_EQ(a.heard.size(), b.heard.size()) << where;
  for (std::size_t i = 0; i < a.heard.size(); ++i) {
    EXPECT_EQ(a.heard[i].team, b.heard[i].team) << where;
    EXPECT_EQ(a.heard[i].gameTime_s, b.heard[i].gameTime_s) << where;
    EXPECT_EQ(a.heard[i].self, b.heard[i].self) << where;
    EXPECT_EQ(a.heard[i].direction_deg, b.heard[i].direction_deg) << where;
    EXPECT_EQ(a.heard[i].message, b.heard[i].message) << where;
  }
  ASSERT_EQ(a.agentState.has_value(), b.agentState.has_value()) << where;
  if (a.agentState) {
    EXPECT_EQ(a.agentState->pan_deg, b.agentState->pan_deg) << where;
    EXPECT_EQ(a.agentState->tilt_deg, b.agentState->tilt_deg) << where;
    EXPECT_EQ(a.agentState->battery, b.agentState->battery) << where;
    EXPECT_EQ(a.agentState->temperature, b.agentState->temperature) << where;
  }
  ASSERT_EQ(a.vision.has_value(), b.vision.has_value()) << where;
  if (a.vision) {
    EXPECT_EQ(a.vision->landmarks, b.vision->landmarks) << where;
    EXPECT_EQ(a.vision->ball, b.vision->ball) << where;
    EXPECT_EQ(a.vision->players, b.vision->players) << where;
    EXPECT_EQ(a.vision->lines, b.vision->lines) << where;
    EXPECT_EQ(a.vision->myPos_m, b.vision->myPos_m) << where;
  }
  EXPECT_EQ(a.otherPerceptors, b.otherPerceptors) << where;
}

// parsePercept and the general reader agree: the same percept or the same one-line error.
void expectAgree(const std::string& message, const std::string& where) {
  const auto fast = parsePercept(message, "agent 3");
  const auto general = parsePerceptGeneral(message, "agent 3");
  ASSERT_EQ(fast.ok(), general.ok()) << where << ": " << message;
  if (fast.ok()) {
    expectSame(*fast, *general, where);
  } else {
    EXPECT_EQ(fast.error().message, general.error().message) << where;
  }
}

std::string firstReceived(const std::string& fixture, std::string_view containing) {
  for (const auto& t : readTraffic(fixture)) {
    if (t.received && t.payload.find(containing) != std::string::npos) return t.payload;
  }
  ADD_FAILURE() << fixture << " has no percept with " << containing;
  return {};
}

TEST(PerceptStream, EveryRealPerceptTakesTheFastPathWithTheGeneralResult) {
  int read = 0;
  for (const char* fixture :
       {"rcssserver3d-sphereagent-sample.txt", "rcssserver3d-agent-sample.txt"}) {
    for (const auto& t : readTraffic(fixture)) {
      if (!t.received) continue;
      const std::string where = std::string(fixture) + ":" + std::to_string(t.lineNo);
      Percept fast;
      ASSERT_TRUE(readServerLayout(t.payload, fast)) << where;
      const auto general = parsePerceptGeneral(t.payload);
      ASSERT_TRUE(general.ok()) << where << ": " << general.error().message;
      expectSame(fast, *general, where);
      ++read;
    }
  }
  EXPECT_EQ(read, 150 + 132);  // the RECV lines of the two fixtures (AgentMessages tests)
}

TEST(PerceptStream, EveryPrefixOfARealPerceptAgrees) {
  for (const std::string& real : {firstReceived("rcssserver3d-sphereagent-sample.txt", "(hear"),
                                  firstReceived("rcssserver3d-agent-sample.txt", "(See")}) {
    for (std::size_t n = 0; n <= real.size(); ++n) {
      expectAgree(real.substr(0, n), "prefix " + std::to_string(n));
    }
  }
}

// Forms the general reader reads differently from the exact layout (repeated or extra fields,
// other orders, lists where atoms belong, non-finite or huge numbers): the fast path must give
// way to the general reader in each, so the results or errors stay the general reader's.
TEST(PerceptStream, OtherFormsGiveTheGeneralResult) {
  const std::string t = "(time (now 5.24))";
  const std::vector<std::string> variants = {
      t + "(GS (sr 1) (sl 2) (t 0.00) (pm PlayOn))",
      t + "(GS (sl 1) (sl 2) (t 0.00) (pm PlayOn))",
      t + "(GS (unum 5 6) (team left) (t 1) (pm PlayOn))",
      t + "(GS (team middle) (t 1) (pm PlayOn))",
      t + "(GS (t 1) (pm PlayOn) (extra 3))",
      t + "(GS (t 1))",
      t + "(GS (sl 1e30) (t 1) (pm PlayOn))",
      t + "(GS (t nan) (pm PlayOn))",
      "(time (now 1) (now 2))",
      "(time (now 1))(time (now inf))",
      t + "(hear 1.40 self sphere)(hear Sphere 1.40 -20.5 hi)",
      t + "(hear Sphere 1.40 (x) hi)",
      t + "(hear 1.40)",
      t + "(AgentState (pan_tilt 29.5 -3.4) (battery 90) (temp 24))",
      t + "(AgentState (pan_tilt 1) (battery 90))",
      t + "(AgentState (battery 90) (battery 80))",
      t + "(See (L (pol 1 2 3)))",
      t + "(See (mypos (pol 1 2 3)))",
      t + "(See (B (pol 1 2 3) (pol 1 2 3)))",
      t + "(See (B (pol 1 2)))",
      t + "(See F1L)",
      t + "(See ((pol 1 2 3)))",
      t + "(See (P (team A B) (id 2) (pol 1 2 3)))",
      t + "(See (P (id 2) (team A) (head (pol 1 2 3)) (pol 4 5 6)))",
      t + "(See (P (team (x)) (id 2)))",
      t + "(See (P (id 2.7) (id 3)))",
      t + "(See (G1L (pol 1e400 2 3)))",
      t + "(GYR (n torso) (rt 0 0 0))(See (F1L (pol 1 2 3)) (mypos 1 2 3))",
      t + "foo",
      t + "()",
      t + "(GS (t 1) (pm PlayOn)))",
      "(GS (t 1) (pm PlayOn))",
  };
  for (std::size_t i = 0; i < variants.size(); ++i) {
    expectAgree(variants[i], "variant " + std::to_string(i));
  }
  Percept out;
  EXPECT_TRUE(readServerLayout(variants[0], out));  // the order of (sl) and (sr) is free
  EXPECT_FALSE(readServerLayout(variants[1], out));
  EXPECT_FALSE(readServerLayout(variants[16], out));
}

}  // namespace
}  // namespace scorpius::protocol

namespace scorpius::protocol {
namespace {

// parseEffectors reads the every-cycle effectors while tokenizing; the other forms and every
// error still come from the tree reader (the messages of BadEffectorsNameTheByte and these).
TEST(EffectorStream, CommonAndOtherFormsReadAsBefore) {
  auto all = parseEffectors(
      "(drive 1.5 -0 2e1)(kick 20 100)(pantilt -3.25 0)(say hi)(catch)"
      "(beam -1 0.5 90)(syn)");
  ASSERT_TRUE(all.ok()) << all.error().message;
  ASSERT_EQ(all->size(), 7u);
  EXPECT_EQ(std::get<DriveCommand>((*all)[0]), (DriveCommand{1.5, -0.0, 20.0}));
  EXPECT_TRUE(std::signbit(std::get<DriveCommand>((*all)[0]).y));
  EXPECT_EQ(std::get<KickCommand>((*all)[1]), (KickCommand{20, 100}));
  EXPECT_EQ(std::get<PanTiltCommand>((*all)[2]), (PanTiltCommand{-3.25, 0}));
  EXPECT_EQ(std::get<SayCommand>((*all)[3]).message, "hi");
  EXPECT_TRUE(std::holds_alternative<CatchCommand>((*all)[4]));
  EXPECT_EQ(std::get<BeamCommand>((*all)[5]), (BeamCommand{-1, 0.5, 90}));
  EXPECT_TRUE(std::holds_alternative<SynCommand>((*all)[6]));
  auto mixed = parseEffectors("(drive 1 2 3)(init (unum 5)(teamname Sphere))(he1 2.5)(syn)");
  ASSERT_TRUE(mixed.ok()) << mixed.error().message;
  EXPECT_EQ(std::get<InitCommand>((*mixed)[1]), (InitCommand{5, "Sphere"}));
  auto arity = parseEffectors("(syn)(drive 1 2 3 4)", "agent 2");
  ASSERT_FALSE(arity.ok());
  EXPECT_EQ(arity.error().message, "agent 2: byte 5: (drive ...): expected 3 arguments, found 4");
  auto inf = parseEffectors("(kick 20 inf)", "agent 2");
  ASSERT_FALSE(inf.ok());
  EXPECT_EQ(inf.error().message, "agent 2: byte 9: (kick ...): argument 2 must be a finite number");
  EXPECT_FALSE(parseEffectors("(say (x))").ok());
  EXPECT_FALSE(parseEffectors("(syn").ok());
}

}  // namespace
}  // namespace scorpius::protocol
