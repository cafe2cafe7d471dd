// Regression tests of what the fuzz targets (tests/fuzz/) found: each input is the minimised
// crash or a hand-made equivalent, next to the real message it was mutated from.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "fixture_replay.h"
#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"

namespace scorpius::protocol {
namespace {

// The first SEND of the Nao capture: "(scene rsg/agent/nao/nao_hetero.rsg 0)".
std::string firstNaoSceneCommand() {
  auto text = readTextFile(test::fixturePath("rcssserver3d-agent-sample.txt"));
  EXPECT_TRUE(text) << text.error().message;
  const std::size_t at = text->find("\t(scene ") + 1;  // a SEND line, not the comment
  return text->substr(at, text->find('\n', at) - at);
}

// fuzz_effectors: a robot type beyond int's range was converted with static_cast (UB).
TEST(FuzzFindings, SceneRobotTypeOutOfRangeIsAnErrorNotUndefinedBehaviour) {
  const std::string real = firstNaoSceneCommand();
  auto parsed = parseEffectors(real);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(std::get<SceneCommand>(parsed->at(0)).path, "rsg/agent/nao/nao_hetero.rsg");
  EXPECT_EQ(std::get<SceneCommand>(parsed->at(0)).robotType, 0);

  const std::string found = "(scene rs_hete 00666666666666666666666666666666666)";
  auto bad = parseEffectors(found, "agent 3");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message,
            "agent 3: byte 15: (scene path type): type must be an integer 0..99");
  for (const char* type : {"-1", "4.5", "100", "1e300"}) {
    EXPECT_FALSE(parseEffectors(std::string("(scene rsg/agent/nao/nao_hetero.rsg ") + type + ")"))
        << type;
  }
  auto four = parseEffectors("(scene rsg/agent/nao/nao_hetero.rsg 4)");
  ASSERT_TRUE(four);
  EXPECT_EQ(std::get<SceneCommand>(four->at(0)).robotType, 4);
}

// The first RECV of the sphere-agent capture (5.68 s), with its vision and AgentState.
std::string firstSpherePercept() {
  auto text = readTextFile(test::fixturePath("rcssserver3d-sphereagent-sample.txt"));
  EXPECT_TRUE(text) << text.error().message;
  const std::size_t at = text->find("\t(time ") + 1;
  return text->substr(at, text->find('\n', at) - at);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// fuzz_percept: a huge distance made the "%.2f" fallback of the writer read past its 64-byte
// buffer (ASan: stack-buffer-overflow); the text was cut at 63 characters.
TEST(FuzzFindings, HugePerceptNumbersAreWrittenInFull) {
  const std::string real = firstSpherePercept();
  auto parsed = parsePercept(real);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(writePercept(*parsed), real);  // the writer's promise on real messages
  auto big = parsePercept(replaced(real, "(pol 18.60 36.25", "(pol 1e120 36.25"));
  ASSERT_TRUE(big) << big.error().message;
  char full[200];  // the double nearest 1e120 as "%.2f": 120 digits (9999...) and ".00"
  ASSERT_EQ(std::snprintf(full, sizeof full, "%.2f", 1e120), 123);
  const std::string written = writePercept(*big);
  EXPECT_NE(written.find("(F1R (pol " + std::string(full) + " 36.25 -0.89))"), std::string::npos)
      << written;
  auto again = parsePercept(written);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->vision->landmarks.at(2).pol.dist_m, big->vision->landmarks.at(2).pol.dist_m);
}

// Found next to it by reading the same code: integers were converted with static_cast (UB for
// values an int cannot hold); now they are a one-line error at the argument.
TEST(FuzzFindings, PerceptIntegersOutOfRangeAreErrors) {
  const std::string real = firstSpherePercept();
  auto scores = parsePercept(replaced(real, "(sl 0)", "(sl 1e30)"), "agent 5");
  ASSERT_FALSE(scores);
  EXPECT_EQ(scores.error().message, "agent 5: byte " + std::to_string(real.find("(sl 0)") + 4) +
                                        ": (sl ...): argument 1 is out of range");
  EXPECT_FALSE(parsePercept(replaced(real, "(pan_tilt 0 0)", "(pan_tilt -9e99 0)")));
  auto ok = parsePercept(replaced(real, "(pan_tilt 0 0)", "(pan_tilt 29.5 -3.4)"));
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(ok->agentState->pan_deg, 30);  // rounded half away from zero, as before
  EXPECT_EQ(ok->agentState->tilt_deg, -3);
}

// fuzz_percept, session 5: a list in a hear message's place, (hear team 12.50 8 (now 7.80)),
// was read as an empty message and written back as (hear team 12.50 8.00 ), which does not
// parse; the same for a list in the team's place. Now both are a one-line error there.
TEST(FuzzFindings, AHearMessageOrTeamThatIsAListIsAnError) {
  const std::string head = "(time (now 7.80))";
  const std::string listMessage = head + "(hear Blue 12.50 8 (now 7.80))";
  auto message = parsePercept(listMessage, "agent 2");
  ASSERT_FALSE(message);
  EXPECT_EQ(message.error().message, "agent 2: byte " +
                                         std::to_string(listMessage.rfind("(now 7.80)")) +
                                         ": (hear ...): argument 4 is not an atom");
  auto team = parsePercept(head + "(hear (x) 12.50 8 hello)", "agent 2");
  ASSERT_FALSE(team);
  EXPECT_NE(team.error().message.find("argument 1 is not an atom"), std::string::npos)
      << team.error().message;
  auto fine = parsePercept(head + "(hear Blue 12.50 8 hello)", "agent 2");
  ASSERT_TRUE(fine) << fine.error().message;
  ASSERT_EQ(fine->heard.size(), 1U);
  EXPECT_EQ(fine->heard[0].message, "hello");
  EXPECT_EQ(fine->heard[0].team, "Blue");
}

// fuzz_percept, session 5: a (GS (unum 0) ...) without (team ...) parsed with the side
// Unknown, and the writer wrote "(team unknown)", which the reader refuses. The writer now
// leaves out a team it does not know, so the percept round-trips.
TEST(FuzzFindings, AGameStateWithoutATeamIsWrittenWithoutOne) {
  const std::string text = "(time (now 8.28))(GS (unum 0) (sl 0) (sr 0) (t 1.76) (pm PlayOn))";
  auto parsed = parsePercept(text);
  ASSERT_TRUE(parsed) << parsed.error().message;
  ASSERT_TRUE(parsed->gameState);
  EXPECT_EQ(parsed->gameState->team, Side::Unknown);
  const std::string written = writePercept(*parsed);
  EXPECT_EQ(written.find("(team"), std::string::npos) << written;
  auto again = parsePercept(written);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(writePercept(*again), written);
  const std::string real = firstSpherePercept();  // its first GS names the team: kept
  auto withTeam = parsePercept(real);
  ASSERT_TRUE(withTeam) << withTeam.error().message;
  EXPECT_EQ(writePercept(*withTeam), real);
}

}  // namespace
}  // namespace scorpius::protocol
