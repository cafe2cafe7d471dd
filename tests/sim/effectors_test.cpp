// Effectors against simspark-protocols.md section 5.5: kick speed per power by profile, kick
// reach (3-D), drive terminal speed 0.0341 P m/s and time constant 0.665 s, right-team
// mirroring, catch conditions, pan/tilt clamps and wrapping, beam rules.

#include <cmath>
#include <numbers>

#include "sim/effectors.h"
#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

using protocol::BeamCommand;
using protocol::CatchCommand;
using protocol::DriveCommand;
using protocol::KickCommand;
using protocol::PanTiltCommand;
using testing::paramsWith;
using testing::placeAgent;
using testing::playOn;
using testing::stepIdle;
using testing::stepWith;

// Speed of the ball right after the 10-step push of (kick 0 power), agent 0.22 m behind it.
double kickSpeed(const SimParams& p, double power, std::uint64_t seed = 3) {
  SimState s = makeSimState(p, seed);
  playOn(s);
  const AgentSlot a = placeAgent(p, s, Side::Left, 2, -12.22, -4);
  s.ball.pos_m = {-12, -4, p.ball.radius_m};
  stepWith(p, s, a, KickCommand{0, power});
  for (int i = 0; i < p.profile.kick.steps; ++i) stepIdle(p, s);
  return s.ball.vel_mps.head<2>().norm();
}

TEST(Kick, Stock073ProfileGivesAbout4point83MetresPerSecondPerPowerUnit) {
  const SimParams p = paramsWith("rcssserver3d-0.7.3-sphere");
  for (double power : {1.0, 2.0, 5.0, 10.0}) {
    const double v = kickSpeed(p, power);
    // section 5.5.3: 4.83 P rolling; realised power has noise sigma 0.4.
    EXPECT_NEAR(v / 4.83, power, 1.6 + 0.05 * power) << "power " << power;
  }
}

TEST(Kick, EmbeddedProfileFullPowerIsAboutSixteenMetresPerSecond) {
  const SimParams p = paramsWith("embedded");
  const double v = kickSpeed(p, 100);
  EXPECT_GT(v, 14.0);
  EXPECT_LT(v, 18.0);
  const double half = kickSpeed(p, 50);
  EXPECT_NEAR(half / v, 0.5, 0.05);
}

TEST(Kick, ReachIsTheThreeDimensionalDistance) {
  for (const char* name : {"embedded", "rcssserver3d-0.7.3-sphere"}) {
    const SimParams p = paramsWith(name);
    const double reach = p.profile.effectorRadius_m + p.ball.radius_m + p.profile.kick.margin_m;
    SimState s = makeSimState(p, 1);
    const AgentSlot a = placeAgent(p, s, Side::Left, 2, 0, 0);
    const double dz = p.agent.radius_m - p.ball.radius_m;
    const double inside = std::sqrt(std::pow(reach - 0.005, 2) - dz * dz);
    const double outside = std::sqrt(std::pow(reach + 0.005, 2) - dz * dz);
    s.ball.pos_m = {inside, 0, p.ball.radius_m};
    EXPECT_TRUE(canKick(p, s.agents[a], s.ball)) << name;
    s.ball.pos_m = {outside, 0, p.ball.radius_m};
    EXPECT_FALSE(canKick(p, s.agents[a], s.ball)) << name;
  }
  EXPECT_NEAR(paramsWith("rcssserver3d-0.7.3-sphere").profile.effectorRadius_m + 0.042 + 0.07,
              1.112, 1e-9);  // section 5.5.2
}

TEST(Kick, DirectionIsTheBallBearingForBothTeams) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 5);
  playOn(s);
  const AgentSlot a = placeAgent(p, s, Side::Right, 3, 5.0, 2.0);
  s.ball.pos_m = {5.0 + 0.2 * std::cos(0.8), 2.0 + 0.2 * std::sin(0.8), p.ball.radius_m};
  stepWith(p, s, a, KickCommand{0, 60});
  for (int i = 0; i < 10; ++i) stepIdle(p, s);
  const double heading = std::atan2(s.ball.vel_mps.y(), s.ball.vel_mps.x());
  EXPECT_NEAR(heading, 0.8, 0.08);  // not mirrored for the right team (section 5.5.3)
}

TEST(Drive, Stock073TerminalSpeedAndTimeConstant) {
  const SimParams p = paramsWith("rcssserver3d-0.7.3-sphere");
  for (double power : {100.0, 50.0}) {
    SimState s = makeSimState(p, 2);
    playOn(s);
    const AgentSlot a = placeAgent(p, s, Side::Left, 4, -5, 5);
    stepWith(p, s, a, DriveCommand{power, 0, 0});
    for (int i = 1; i < 33; ++i) stepIdle(p, s);  // t = 0.66 s, about one time constant
    const double vTau = s.agents[a].vel_mps.x();
    for (int i = 0; i < 300; ++i) stepIdle(p, s);
    const double vT = s.agents[a].vel_mps.x();
    EXPECT_NEAR(vT, 0.0341 * power, 0.02 * 0.0341 * power) << power;  // section 5.5.4
    EXPECT_NEAR(vTau / vT, 1 - std::exp(-1.0), 0.03) << power;
    EXPECT_NEAR(s.agents[a].vel_mps.y(), 0, 0.01);
  }
}

TEST(Drive, RightTeamIsMirroredAndLengthIsClamped) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 2);
  playOn(s);
  const AgentSlot r = placeAgent(p, s, Side::Right, 4, 5, -5);
  stepWith(p, s, r, DriveCommand{0, 200, 0});
  for (int i = 0; i < 300; ++i) stepIdle(p, s);
  EXPECT_NEAR(s.agents[r].vel_mps.y(), -3.41, 0.07);  // clamped to 100, world -y
  EXPECT_NEAR(s.agents[r].vel_mps.x(), 0, 0.05);
}

TEST(Drive, ForceStartsAtZero) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 2);
  const AgentSlot a = addAgent(s);
  testing::stepWith(p, s, a, protocol::SceneCommand{"rsg/agent/sphere.rsg", -1});
  testing::stepWith(p, s, a, protocol::InitCommand{3, "T"});
  const Eigen::Vector3d start = s.agents[a].pos_m;
  for (int i = 0; i < 50; ++i) stepIdle(p, s);
  EXPECT_LT((s.agents[a].pos_m - start).head<2>().norm(), 1e-6);
}

TEST(Catch, GoalieOnlyInsideTheAreaAndWithinReach) {
  for (const char* name : {"embedded", "rcssserver3d-0.7.3-sphere"}) {
    const SimParams p = paramsWith(name);
    const auto& pr = p.profile;
    const double reach = pr.effectorRadius_m + p.ball.radius_m + pr.catching.margin_m;
    const double drop = pr.effectorRadius_m + p.ball.radius_m + pr.kick.margin_m;
    SimState s = makeSimState(p, 1);
    playOn(s);
    const AgentSlot g = placeAgent(p, s, Side::Left, 1, -14.5, 0.5);
    const AgentSlot f = placeAgent(p, s, Side::Left, 2, -14.5, -2.5);
    s.ball.pos_m = {-14.5 + 0.9 * reach, 0.5, p.ball.radius_m};
    EXPECT_TRUE(canCatch(p, s.agents[g], s.ball)) << name;
    s.ball.pos_m = {-14.5, -2.5 + 0.5, p.ball.radius_m};
    EXPECT_FALSE(canCatch(p, s.agents[f], s.ball)) << name << ": unum 2 never catches";
    s.ball.pos_m = {-14.5, 0.5 - 1.05 * reach, p.ball.radius_m};
    EXPECT_FALSE(canCatch(p, s.agents[g], s.ball)) << name << ": out of reach";
    s.ball.pos_m = {-14.5 + 0.5, 0.5, p.ball.radius_m};
    s.ball.vel_mps = {-2, 0, 0};
    stepWith(p, s, g, CatchCommand{});
    EXPECT_NEAR(s.ball.pos_m.x(), s.agents[g].pos_m.x() + drop, 0.05) << name;
    EXPECT_LT(s.ball.vel_mps.norm(), 0.1) << name;
  }
  // The area: 16.5 m deep on 0.7.3 (ball at x = 1.4 is inside), 1.8 m on the embedded server.
  for (const char* name : {"embedded", "rcssserver3d-0.7.3-sphere"}) {
    const SimParams p = paramsWith(name);
    SimState s = makeSimState(p, 1);
    const AgentSlot g = placeAgent(p, s, Side::Left, 1, 1.0, 0);
    s.ball.pos_m = {1.4, 0, p.ball.radius_m};
    EXPECT_EQ(canCatch(p, s.agents[g], s.ball), std::string(name) != "embedded") << name;
  }
}

TEST(PanTilt, ClampsWrapsAndReports) {
  SimParams p = paramsWith("embedded");
  p.profile.panTilt.sigma_deg = 0;  // the clamps without noise
  SimState s = makeSimState(p, 1);
  const AgentSlot a = placeAgent(p, s, Side::Left, 2, 0, 0);
  constexpr double kDeg = std::numbers::pi / 180;
  stepWith(p, s, a, PanTiltCommand{30, 0});
  EXPECT_NEAR(s.agents[a].pan_rad / kDeg, 30, 1e-9);
  stepWith(p, s, a, PanTiltCommand{120, 0});  // clamped to +90 -> 120
  EXPECT_NEAR(s.agents[a].pan_rad / kDeg, 120, 1e-9);
  stepWith(p, s, a, PanTiltCommand{90, 0});  // 210 wraps to -150
  EXPECT_NEAR(s.agents[a].pan_rad / kDeg, -150, 1e-9);
  stepWith(p, s, a, PanTiltCommand{0, 15});  // +10 at most, range +-10
  EXPECT_NEAR(s.agents[a].tilt_rad / kDeg, 10, 1e-9);
  stepWith(p, s, a, PanTiltCommand{0, 5});
  EXPECT_NEAR(s.agents[a].tilt_rad / kDeg, 10, 1e-9);
  stepWith(p, s, a, PanTiltCommand{0, -25});
  EXPECT_NEAR(s.agents[a].tilt_rad / kDeg, 0, 1e-9);
}

TEST(PanTilt, NoiseHasTheServerSigma) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 9);
  const AgentSlot a = placeAgent(p, s, Side::Left, 2, 0, 0);
  double sum2 = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    s.agents[a].pan_rad = 0;
    stepWith(p, s, a, PanTiltCommand{0, 0});
    sum2 += std::pow(s.agents[a].pan_rad * 180 / std::numbers::pi, 2);
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.25, 0.04);
}

TEST(Beam, OnlyBeforeKickOffAndInsideTheFieldMirroredForTheRightTeam) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 4);
  const AgentSlot r = placeAgent(p, s, Side::Right, 2, 8, 8);
  stepWith(p, s, r, BeamCommand{-3, 1, 0});
  EXPECT_NEAR(s.agents[r].pos_m.x(), 3, 0.06);
  EXPECT_NEAR(s.agents[r].pos_m.y(), -1, 0.06);
  stepWith(p, s, r, BeamCommand{-40, 0, 0});
  EXPECT_EQ(s.warnings.badBeam, 1u);
  playOn(s);
  const Eigen::Vector3d before = s.agents[r].pos_m;
  stepWith(p, s, r, BeamCommand{-5, 0, 0});
  EXPECT_LT((s.agents[r].pos_m - before).norm(), 0.01);  // ignored in PlayOn
}

}  // namespace
}  // namespace scorpius::sim
