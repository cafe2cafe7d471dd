// The parameter file (assets/params/agent.json) and the say encoding.

#include <gtest/gtest.h>

#include <string>

#include "agent/decide/agent_params.h"
#include "agent/world/say_codec.h"
#include "protocol/agent_effectors.h"

namespace scorpius::agent {
namespace {

const std::string kFile = std::string(SCORPIUS_ASSET_DIR) + "/params/agent.json";

TEST(AgentParams, TheShippedFileHasEveryKeyAndLoads) {
  auto p = loadAgentParams(kFile);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_NEAR(p->dribble.secureDribbleAngle_rad, std::numbers::pi / 6, 1e-9);  // 30 deg in file
  EXPECT_EQ(p->shoot.goalTargets, 7);
  EXPECT_NEAR(p->ballModel.rollingDecay_per_s, 1.06, 1e-12);
  // The file and the struct's defaults tell the same story: a tuned value goes into both.
  EXPECT_EQ(writeAgentParams(*p), writeAgentParams(AgentParams{}));
}

TEST(AgentParams, WriterAndReaderAreInverse) {
  AgentParams a;
  a.mark.markSecureDistance_m = 1.75;
  a.body.maxKickDegree_rad = 0.5;
  auto b = parseAgentParams(writeAgentParams(a), "written");
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->mark.markSecureDistance_m, 1.75);
  EXPECT_NEAR(b->body.maxKickDegree_rad, 0.5, 1e-6);
}

TEST(AgentParams, BadFilesGiveOneLineNamingFileAndKey) {
  std::string text = writeAgentParams(AgentParams{});
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  auto missing = parseAgentParams(replace("\"markSecureDistance_m\"", "\"markSecureDistanc_m\""),
                                  "agent.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "agent.json: mark.markSecureDistance_m: missing");
  auto wrongType = parseAgentParams(replace("\"value\": 7", "\"value\": \"seven\""), "agent.json");
  ASSERT_FALSE(wrongType.ok());
  EXPECT_NE(wrongType.error().message.find("shoot.goalTargets"), std::string::npos);
  auto broken = parseAgentParams("{\"ballModel\": ", "agent.json");
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().message.rfind("agent.json: byte ", 0), 0u);
  auto absent = loadAgentParams("/nonexistent/agent.json");
  ASSERT_FALSE(absent.ok());
  EXPECT_EQ(absent.error().message.find('\n'), std::string::npos);
}

TEST(SayCodec, BallMessageRoundTripsWithin20ServerSafeCharacters) {
  SayMessage m;
  m.sender = 7;
  m.observed_s = 123.46;
  m.ballPos_m = {-12.34, 5.67};
  m.ballVel_mps = {3.21, -0.5};
  m.senderPos_m = {-10.0, 4.0};
  m.marking = 11;
  const std::string text = encodeSay(m);
  EXPECT_LE(text.size(), kMaxSayLength);
  EXPECT_TRUE(protocol::isValidSayMessage(text));  // the server's own rule (section 4.6)
  const auto back = decodeSay(text, 123.52);       // heard two cycles later
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->sender, 7);
  EXPECT_NEAR(back->observed_s, 123.46, 1e-9);
  EXPECT_NEAR((back->ballPos_m - m.ballPos_m).norm(), 0.0, 0.006);  // 7.8 mm steps
  EXPECT_NEAR((back->ballVel_mps - m.ballVel_mps).norm(), 0.0, 0.008);
  EXPECT_NEAR((back->senderPos_m - m.senderPos_m).norm(), 0.0, 0.006);
  EXPECT_EQ(back->marking, 11);
}

TEST(SayCodec, GoalieAlertCarriesThreeOpponentsAndUnwrapsTheCycleCounter) {
  SayMessage m;
  m.kind = SayMessage::Kind::Opponents;
  m.sender = 1;
  m.observed_s = 81.9;  // 4095 cycles: the counter wraps at 4096
  m.opponents = {{9, {-11.0, 2.0}}, {10, {-12.5, -1.0}}, {11, {-9.0, 0.5}}};
  const std::string text = encodeSay(m);
  EXPECT_EQ(text.size(), 19u);
  EXPECT_TRUE(protocol::isValidSayMessage(text));
  const auto back = decodeSay(text, 82.0);  // cycle 4100 -> 4 after the wrap
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->observed_s, 81.9, 1e-9);
  ASSERT_EQ(back->opponents.size(), 3u);
  EXPECT_EQ(back->opponents[1].unum, 10);
  EXPECT_NEAR((back->opponents[1].pos_m - Eigen::Vector2d(-12.5, -1.0)).norm(), 0.0, 0.006);
}

TEST(SayCodec, RejectsWhatIsNotOurs) {
  EXPECT_FALSE(decodeSay("hello50", 1.0).has_value());  // the Nao fixture's message
  EXPECT_FALSE(decodeSay("sphere", 1.0).has_value());   // the sphere fixture's message
  EXPECT_FALSE(decodeSay("B7", 1.0).has_value());
  EXPECT_FALSE(decodeSay("B0000000000000000", 1.0).has_value());  // sender 0
}

}  // namespace
}  // namespace scorpius::agent
