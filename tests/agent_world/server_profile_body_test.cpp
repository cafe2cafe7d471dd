// The body an agent plays with comes from the server profile it plays on (team_config.h
// bodyForServerProfile): the shipped profiles against the measured facts of
// /work/shared/reference/simspark-protocols.md section 5.5, and bad profiles refused with the
// file and the key named.

#include <gtest/gtest.h>

#include <string>

#include "agent/decide/agent_params.h"
#include "agent/team/team_config.h"

namespace scorpius::agent {
namespace {

const std::string kAssets = SCORPIUS_ASSET_DIR;

AgentParams shipped() {
  auto p = loadAgentParams(kAssets + "/params/agent.json");
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : AgentParams{};
}

TEST(ServerProfileBody, StockServerGivesTheMeasuredKickReachAndCatch) {
  const BodyParams base = shipped().body;
  auto b = loadBodyForServerProfile(kAssets + "/profiles/rcssserver3d-0.7.3-sphere.json", base);
  ASSERT_TRUE(b.ok()) << b.error().message;
  // simspark-protocols.md 5.5.3: about 4.83 P m/s rolling and 5.20 P m/s in the air.
  EXPECT_NEAR(b->kickSpeedPerPowerGround_mps, 4.83, 0.05);
  EXPECT_NEAR(b->kickSpeedPerPowerAir_mps, 5.20, 0.05);
  // 5.5.2: collider radius read as 1.0 m, + 0.042 + margin 0.07 = 1.112 m.
  EXPECT_NEAR(b->kickReach_m, 1.112, 1e-9);
  EXPECT_NEAR(b->catchReach_m, 1.842, 1e-9);    // 5.5.5: 1.0 + 0.042 + 0.8
  EXPECT_DOUBLE_EQ(b->catchAreaDepth_m, 16.5);  // the hard-coded penalty box
  EXPECT_DOUBLE_EQ(b->maxKickForce, 100.0);
  // The drive is the same on both servers: vT = 0.0513 * 100 / 1.505, tau = 1 / 1.505.
  EXPECT_NEAR(b->maxSpeed_mps, 3.41, 0.005);
  EXPECT_NEAR(b->driveTimeConstant_s, 0.665, 0.001);
  // What no profile says stays agent.json's.
  EXPECT_DOUBLE_EQ(b->kickDelay_s, base.kickDelay_s);
  EXPECT_DOUBLE_EQ(b->viewHalfAngle_rad, base.viewHalfAngle_rad);
}

TEST(ServerProfileBody, EmbeddedProfileReproducesAgentJsonsBody) {
  const BodyParams base = shipped().body;
  auto b = loadBodyForServerProfile(kAssets + "/profiles/embedded.json", base);
  ASSERT_TRUE(b.ok()) << b.error().message;
  // agent.json was measured on the embedded server: the profile gives the same body back.
  EXPECT_NEAR(b->kickSpeedPerPowerGround_mps, base.kickSpeedPerPowerGround_mps, 1e-12);
  EXPECT_NEAR(b->kickSpeedPerPowerAir_mps, base.kickSpeedPerPowerAir_mps, 1e-12);
  EXPECT_NEAR(b->kickReach_m, base.kickReach_m, 1e-9);
  EXPECT_NEAR(b->catchReach_m, base.catchReach_m, 1e-9);
  EXPECT_NEAR(b->maxSpeed_mps, base.maxSpeed_mps, 0.005);
  EXPECT_NEAR(b->driveTimeConstant_s, base.driveTimeConstant_s, 0.001);
  EXPECT_NEAR(b->catchAreaDepth_m, base.catchAreaDepth_m, 1e-12);
  EXPECT_NEAR(b->maxPanAngle_rad, base.maxPanAngle_rad, 1e-12);
  EXPECT_NEAR(b->maxKickDegree_rad, base.maxKickDegree_rad, 1e-12);  // 45 < the clamp of 50
}

// The shooters' belief of the opponent keeper's reach follows the server's catch reach; on the
// embedded profile it stays agent.json's number exactly (the embedded matches do not change).
TEST(ServerProfileBody, TheOpponentKeepersReachFollowsTheServersCatch) {
  const AgentParams base = shipped();
  const auto on = [&](const char* profile) {
    auto b = loadBodyForServerProfile(kAssets + "/profiles/" + profile, base.body);
    EXPECT_TRUE(b.ok()) << profile;
    return withServerBody(base, b.ok() ? b.value() : base.body);
  };
  const AgentParams embedded = on("embedded.json");
  EXPECT_EQ(embedded.players.goalieReach_m, base.players.goalieReach_m);
  const AgentParams stock = on("rcssserver3d-0.7.3-sphere.json");
  EXPECT_NEAR(stock.players.goalieReach_m, base.players.goalieReach_m + (1.842 - 1.062), 1e-9);
  EXPECT_NEAR(stock.body.catchReach_m, 1.842, 1e-9);
  // The paper's keeper: 0.324 m, 15.5 % of the 2.1 m goal as 1.131 m was of a 7.32 m one.
  const AgentParams paper = on("embedded-paper-keeper.json");
  EXPECT_NEAR(paper.body.catchReach_m, 0.324, 1e-9);
  EXPECT_NEAR(paper.body.catchReach_m / 2.1, 1.131 / 7.32, 0.001);
  EXPECT_NEAR(paper.players.goalieReach_m, base.players.goalieReach_m - (1.062 - 0.324), 1e-9);
  // Nothing else of the profile differs from the embedded one.
  EXPECT_EQ(paper.body.kickReach_m, embedded.body.kickReach_m);
  EXPECT_EQ(paper.body.maxSpeed_mps, embedded.body.maxSpeed_mps);
  // The paper's goal rate: the sweep's 0.2 m margin, 0.462 m of reach (22 % of the goal).
  const AgentParams rate = on("embedded-paper-goal-rate.json");
  EXPECT_NEAR(rate.body.catchReach_m, 0.462, 1e-9);
  EXPECT_NEAR(rate.players.goalieReach_m, base.players.goalieReach_m - (1.062 - 0.462), 1e-9);
  EXPECT_EQ(rate.body.kickReach_m, embedded.body.kickReach_m);
  EXPECT_EQ(rate.body.maxSpeed_mps, embedded.body.maxSpeed_mps);
}

TEST(ServerProfileBody, BadProfilesAreRefusedNamingFileAndKey) {
  const BodyParams base;
  auto missing =
      bodyForServerProfile(R"({"effectorRadius_m": 0.22, "kick": {"steps": 10}})", "p.json", base);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "p.json: kick.forcePerPower_N missing or not a number");
  auto broken = bodyForServerProfile("{\"kick\": [1,", "q.json", base);
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().message.find("q.json: "), std::string::npos);
  EXPECT_NE(broken.error().message.find("column 13"), std::string::npos) << broken.error().message;
  auto none = loadBodyForServerProfile(kAssets + "/profiles/no-such.json", base);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no-such.json: cannot open"), std::string::npos);
}

}  // namespace
}  // namespace scorpius::agent
