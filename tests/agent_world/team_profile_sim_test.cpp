// A team given a server profile (TeamConfig::serverProfile, `--profile` of match and team)
// plays with that server's body: in a seeded in-process kick-off its pass decisions ask for
// the kick power that the profile's kick speed needs, not agent.json's.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "agent/team/team.h"
#include "sim/match_server.h"

namespace scorpius::agent {
namespace {

const std::string kAssets = SCORPIUS_ASSET_DIR;

// Launch speed per power unit of every ground kick (pass or shot) the left team weighed in its
// first seconds (its kick-off, 11 players so that teammates stand within a ground pass);
// empty when none was weighed.
std::vector<double> groundPassSpeedPerPower(const std::string& profile) {
  sim::MatchServer server(sim::defaultSimParams(), 5, {});
  TeamConfig lc = scorpiusTeam("Left", kAssets);
  lc.hint = Side::Left;
  lc.serverProfile = profile;
  TeamConfig rc = baselineTeam("Right", kAssets);
  rc.hint = Side::Right;
  std::vector<std::unique_ptr<protocol::AgentPort>> lp, rp;
  for (int i = 0; i < 11; ++i) lp.push_back(server.connectInProcess());
  for (int i = 0; i < 3; ++i) rp.push_back(server.connectInProcess());
  auto left = Team::create(lc, std::move(lp));
  auto right = Team::create(rc, std::move(rp));
  EXPECT_TRUE(left.ok() && right.ok());
  std::vector<double> out;
  if (!left.ok() || !right.ok()) return out;
  for (int c = 0; c < 600 && out.empty(); ++c) {
    EXPECT_TRUE(left.value()->step().ok());
    EXPECT_TRUE(right.value()->step().ok());
    server.runCycle();
    for (const auto& t : left.value()->traces()) {
      const auto take = [&out](const ShootToPositionTrace& shot) {
        if (shot.elevation_rad == 0.0 && shot.power > 1.0 && shot.launchSpeed_mps > 0.0) {
          out.push_back(shot.launchSpeed_mps / shot.power);
        }
      };
      for (const auto& cand : t.pass.candidates) take(cand.shot);
      for (const auto& target : t.shoot.targets) take(target.shot);
    }
  }
  return out;
}

TEST(TeamProfile, AgentsKickWithTheProfilesKickSpeed) {
  const auto stock = groundPassSpeedPerPower(kAssets + "/profiles/rcssserver3d-0.7.3-sphere.json");
  const auto own = groundPassSpeedPerPower("");
  ASSERT_FALSE(stock.empty());
  ASSERT_FALSE(own.empty());
  // 0.7.3: 4.83 m/s per power on the ground (simspark-protocols.md 5.5.3); agent.json: 0.160.
  for (double v : stock) EXPECT_NEAR(v, 4.83, 0.05);
  for (double v : own) EXPECT_NEAR(v, 0.160, 1e-9);
}

TEST(TeamProfile, AMissingProfileStopsTheTeamWithItsName) {
  sim::MatchServer server(sim::defaultSimParams(), 1, {});
  TeamConfig c = scorpiusTeam("Left", kAssets);
  c.serverProfile = kAssets + "/profiles/missing.json";
  std::vector<std::unique_ptr<protocol::AgentPort>> ports;
  ports.push_back(server.connectInProcess());
  auto team = Team::create(c, std::move(ports));
  ASSERT_FALSE(team.ok());
  EXPECT_NE(team.error().message.find("missing.json: cannot open"), std::string::npos)
      << team.error().message;
}

}  // namespace
}  // namespace scorpius::agent
