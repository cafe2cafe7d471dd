// The ball in ODE against ball-physics.md: rolling decay k ~ 1.05 /s (section 1.1, measured
// 1.06 on 0.7.3), airborne drag 0.385 /s, bounce restitution in the calibration band of
// section 4 (0.55..0.80), and the 5/7 rule when a spinless ball lands.

#include <cmath>

#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

using testing::playOn;
using testing::stepIdle;

TEST(Physics, RollingBallDecaysAsTheDocumentedModel) {
  const SimParams p = defaultSimParams();
  SimState s = makeSimState(p, 1);
  playOn(s);
  s.ball.pos_m = {-10, 0, p.ball.radius_m};
  s.ball.vel_mps = {4, 0, 0};
  s.ball.angVel_radps = {0, 4 / p.ball.radius_m, 0};  // rolling without slip
  for (int i = 0; i < 10; ++i) stepIdle(p, s);        // settle the contact
  const double v0 = s.ball.vel_mps.x(), x0 = s.ball.pos_m.x();
  for (int i = 0; i < 100; ++i) stepIdle(p, s);  // 2 s
  const double v2 = s.ball.vel_mps.x();
  const double k = std::log(v0 / v2) / 2.0;
  RecordProperty("k_per_s", std::to_string(k));
  EXPECT_GT(k, 1.00);  // ball-physics.md section 4 assertion band
  EXPECT_LT(k, 1.12);
  const double predicted = v0 / 1.053 * (1 - std::exp(-1.053 * 2.0));
  EXPECT_NEAR(s.ball.pos_m.x() - x0, predicted, 0.05 * predicted);
  EXPECT_NEAR(s.ball.pos_m.z(), p.ball.radius_m, 0.003);
}

TEST(Physics, AirborneDragAndBounce) {
  const SimParams p = defaultSimParams();
  SimState s = makeSimState(p, 1);
  playOn(s);
  s.ball.pos_m = {0, 0, 1.0};
  s.ball.vel_mps = {3, 0, 0};
  stepIdle(p, s);
  const double vx0 = s.ball.vel_mps.x();
  for (int i = 0; i < 10; ++i) stepIdle(p, s);
  const double kAir = std::log(vx0 / s.ball.vel_mps.x()) / 0.2;
  EXPECT_GT(kAir, 0.35);
  EXPECT_LT(kAir, 0.42);
  // Fall to the ground, record the impact speed and the next apex.
  double impact = 0, apex = 0, vxBefore = 0, vxAfter = 0;
  bool bounced = false;
  for (int i = 0; i < 200; ++i) {
    const double vz = s.ball.vel_mps.z(), vx = s.ball.vel_mps.x();
    stepIdle(p, s);
    if (!bounced && vz < 0 && s.ball.vel_mps.z() > 0) {
      bounced = true;
      impact = -vz;
      vxBefore = vx;
      vxAfter = s.ball.vel_mps.x();
    }
    if (bounced) apex = std::max(apex, s.ball.pos_m.z());
    if (bounced && s.ball.vel_mps.z() < 0) break;
  }
  ASSERT_TRUE(bounced);
  const double up = std::sqrt(2 * 9.81 * (apex - p.ball.radius_m));
  const double e = up / impact;
  RecordProperty("restitution", std::to_string(e));
  RecordProperty("k_air_per_s", std::to_string(kAir));
  EXPECT_GT(e, 0.55);
  EXPECT_LT(e, 0.85);
  EXPECT_NEAR(vxAfter / vxBefore, 5.0 / 7.0, 0.06);  // no-slip impact of a spinless ball
}

TEST(Physics, BallBouncesOffAPost) {
  const SimParams p = defaultSimParams();
  SimState s = makeSimState(p, 1);
  playOn(s);
  // Aim along the goal line's normal at the left post of the right goal (y = +1.10).
  s.ball.pos_m = {13.0, 1.10, p.ball.radius_m};
  s.ball.vel_mps = {6, 0, 0};
  s.ball.angVel_radps = {0, 6 / p.ball.radius_m, 0};
  bool reversed = false;
  for (int i = 0; i < 60 && !reversed; ++i) {
    stepIdle(p, s);
    reversed = s.ball.vel_mps.x() < 0;
  }
  EXPECT_TRUE(reversed);
  EXPECT_LT(s.ball.pos_m.x(), 15.0 + p.goal.postRadius_m);  // never past the post axis
}

}  // namespace
}  // namespace scorpius::sim
