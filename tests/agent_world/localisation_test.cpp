// Self-localisation and the world estimator on the real sphere-agent capture of rcssserver3d
// 0.7.3 (fixtures README section 4): its See carries the true (mypos x y z), so the landmark
// fit can be checked against it. README 4.3: the errors are tiny (0.011 m, 0.09 deg).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "agent/world/localisation.h"
#include "agent/world/world_estimator.h"
#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"

namespace scorpius::agent {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Line {
  bool recv;
  std::string payload;
};

std::vector<Line> readAgentCapture(const std::string& name) {
  std::ifstream in(std::string(SCORPIUS_FIXTURE_DIR) + "/" + name);
  std::vector<Line> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('\t'), b = line.find('\t', a + 1);
    out.push_back({line.rfind("RECV", 0) == 0, line.substr(b + 1)});
  }
  return out;
}

TEST(Localisation, LandmarkFitMatchesTheServersMyposOnTheRealCapture) {
  const auto lines = readAgentCapture("rcssserver3d-sphereagent-sample.txt");
  ASSERT_EQ(lines.size(), 230u);  // 150 RECV + 80 SEND (README 4.1)
  int fixes = 0, yaws = 0;
  double worst = 0.0, worstYaw = 0.0;
  for (const auto& l : lines) {
    if (!l.recv) continue;
    auto p = protocol::parsePercept(l.payload, "sphereagent RECV");
    ASSERT_TRUE(p.ok()) << p.error().message;
    if (p->serverTime_s < 5.78 || !p->vision || !p->vision->myPos_m) continue;
    // The camera pans by 30 deg from the 7.52 s message on (README 4.2).
    const double pan = p->serverTime_s >= 7.519 ? 30.0 * kDeg : 0.0;
    const auto fix = fixFromLandmarks(p->vision->landmarks, pan, 0.0, FieldGeometry{});
    ASSERT_TRUE(fix.has_value());
    const auto& m = *p->vision->myPos_m;
    worst = std::max(worst, (fix->camera_m - Eigen::Vector3d(m[0], m[1], m[2])).norm());
    ++fixes;
    if (fix->yawEstimated) {
      worstYaw = std::max(worstYaw, std::abs(fix->yaw_rad - pan));
      ++yaws;
    }
  }
  EXPECT_GE(fixes, 140);
  EXPECT_GE(yaws, 140);             // four landmarks spread over 60 degrees
  EXPECT_LT(worst, 0.03);           // metres, against the server's own mypos
  EXPECT_LT(worstYaw, 0.3 * kDeg);  // the pan recovered from the landmarks alone
}

TEST(Localisation, GoalPostsAreWhereTheReferenceSays) {
  const FieldGeometry f;
  EXPECT_EQ(*landmarkPosition("G1R", f), Eigen::Vector3d(15, 1.05, 0.8));
  EXPECT_EQ(*landmarkPosition("F2L", f), Eigen::Vector3d(-15, -10, 0));
  EXPECT_FALSE(landmarkPosition("B", f).has_value());
  // README 4.3: from (-1.03, 0.04, 0.40) the sphere sees G1R at (16.07, 3.59 deg, 1.44 deg).
  const Eigen::Vector3d rel = polarToWorld({16.07, 3.59, 1.44}, 0.0, 0.0);
  EXPECT_NEAR((Eigen::Vector3d(-1.03, 0.04, 0.40) + rel - Eigen::Vector3d(15, 1.05, 0.8)).norm(),
              0.0, 0.02);
}

// The whole estimator replaying the capture: our commands go in as the agent sent them.
TEST(WorldEstimator, TracksSelfAndBallOnTheRealCapture) {
  const auto lines = readAgentCapture("rcssserver3d-sphereagent-sample.txt");
  WorldEstimator est(AgentParams{}, "Sphere", 5);
  double worstSelf = 0.0, worstBall = 0.0;
  int ballChecks = 0;
  for (const auto& l : lines) {
    if (!l.recv) {
      auto cmds = protocol::parseEffectors(l.payload, "sphereagent SEND");
      ASSERT_TRUE(cmds.ok()) << cmds.error().message;
      for (const auto& c : *cmds) {
        if (const auto* pt = std::get_if<protocol::PanTiltCommand>(&c)) {
          est.notePanTilt(pt->pan_deg * kDeg, pt->tilt_deg * kDeg);
        }
      }
      continue;
    }
    auto p = protocol::parsePercept(l.payload, "sphereagent RECV");
    ASSERT_TRUE(p.ok());
    est.update(*p);
    const WorldModel& wm = est.model();
    if (p->serverTime_s < 5.9 || !p->vision->myPos_m) continue;  // after the beam settles
    const auto& m = *p->vision->myPos_m;
    worstSelf = std::max(worstSelf, (wm.me.pos_m - Eigen::Vector2d(m[0], m[1])).norm());
    EXPECT_TRUE(wm.me.fixFromLandmarks);
    // Until the sphere touches it at the kick-off (6.54 s) the ball rests on the centre spot.
    if (p->serverTime_s < 6.5 && p->vision->ball) {
      worstBall = std::max(worstBall, wm.ballPos().norm());
      ++ballChecks;
    }
  }
  const WorldModel& wm = est.model();
  EXPECT_EQ(wm.self.side, Side::Left);
  EXPECT_EQ(wm.self.unum, 5);
  EXPECT_EQ(wm.playMode, PlayMode::PlayOn);
  EXPECT_NEAR(wm.me.panWorld_rad, 30.0 * kDeg, 0.5 * kDeg);
  EXPECT_GT(wm.me.vel_mps.x(), 2.5);  // driving at about 3.4 m/s at the end (README 4.2)
  EXPECT_LT(worstSelf, 0.05);
  EXPECT_GE(ballChecks, 20);
  EXPECT_LT(worstBall, 0.05);
}

}  // namespace
}  // namespace scorpius::agent
