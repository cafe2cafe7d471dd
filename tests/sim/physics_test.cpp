// The ball in ODE against ball-physics.md: rolling decay k ~ 1.05 /s (section 1.1, measured
// 1.06 on 0.7.3), airborne drag 0.385 /s, bounce restitution in the calibration band of
// section 4 (0.55..0.80), and the 5/7 rule when a spinless ball lands.

#include <algorithm>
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

// The deepest the ball's centre gets into the post (positive: inside the sum of the radii) while
// a ball is shot along the goal line at the right goal's y = -1.10 post, and where it ends.
struct PostHit {
  double deepest_m = -1.0;
  Eigen::Vector3d end_m = Eigen::Vector3d::Zero();
};

PostHit shootAlongTheLineAtThePost(double speed_mps, double startY_m, double z_m) {
  const SimParams p = defaultSimParams();
  SimState s = makeSimState(p, 1);
  playOn(s);
  const Eigen::Vector2d axis(p.field.halfLength() + p.goal.postRadius_m,
                             -(p.field.goalWidth_m / 2 + p.goal.postRadius_m));
  s.ball.pos_m = {p.field.halfLength(), startY_m, z_m};
  s.ball.vel_mps = {0, speed_mps, 0};
  PostHit hit;
  for (int i = 0; i < 150; ++i) {  // 3 s
    stepIdle(p, s);
    const double gap = (s.ball.pos_m.head<2>() - axis).norm();
    hit.deepest_m = std::max(hit.deepest_m, p.goal.postRadius_m + p.ball.radius_m - gap);
  }
  hit.end_m = s.ball.pos_m;
  return hit;
}

// A kick-in cross at 10-20 m/s moves 0.2-0.4 m a step, more than a post and the ball are thick
// together: in one step it used to land inside the post and stay there (the keeper study's
// stuck balls). Sub-steps near the goal frame keep it out: it bounces off, as a slow ball does.
TEST(Physics, AFastCrossBouncesOffThePostInsteadOfStickingInIt) {
  for (double speed : {10.0, 15.0, 20.0}) {
    for (double phase : {0.0, 0.25, 0.5, 0.75}) {
      for (double z : {0.042, 0.3}) {
        const double startY = -4.0 - phase * speed * 0.02;  // where in a step it meets the post
        const PostHit hit = shootAlongTheLineAtThePost(speed, startY, z);
        SCOPED_TRACE("speed " + std::to_string(speed) + " phase " + std::to_string(phase) + " z " +
                     std::to_string(z));
        EXPECT_LT(hit.deepest_m, 0.03);  // soft contacts give a little, never the post's width
        // Back off the post, or out over the line to a restart: not pressed against it.
        const Eigen::Vector2d axis(15.05, -1.10);
        EXPECT_GT((hit.end_m.head<2>() - axis).norm(), 0.092 + 0.005);
      }
    }
  }
}

// The same for a ball dropping onto the crossbar from a high shot (8 m/s down): it rests on the
// net's roof or falls off, never inside the bar.
TEST(Physics, ABallDroppingOnTheBarDoesNotSinkIntoIt) {
  const SimParams p = defaultSimParams();
  const Eigen::Vector2d bar(p.field.halfLength() + p.goal.postRadius_m,
                            p.field.goalHeight_m + p.goal.postRadius_m);  // (x, z) of its axis
  for (double phase : {0.0, 0.25, 0.5, 0.75}) {
    for (double dx : {-0.04, 0.0, 0.03}) {
      SimState s = makeSimState(p, 1);
      playOn(s);
      s.ball.pos_m = {bar.x() + dx, 0.3, 1.5 + phase * 8.0 * 0.02};
      s.ball.vel_mps = {0, 0, -8};
      double deepest = -1.0;
      for (int i = 0; i < 100; ++i) {
        stepIdle(p, s);
        const Eigen::Vector2d xz(s.ball.pos_m.x(), s.ball.pos_m.z());
        deepest = std::max(deepest, p.goal.postRadius_m + p.ball.radius_m - (xz - bar).norm());
      }
      SCOPED_TRACE("phase " + std::to_string(phase) + " dx " + std::to_string(dx));
      EXPECT_LT(deepest, 0.03);
    }
  }
}

// A ball pressed a centimetre into a post while on the ground: with infinite friction on the
// post it could not leave it (leaving needs its post contact to slide), so kicks along the post
// did not move it and the keeper study had balls frozen at a post for minutes.
TEST(Physics, ABallPressedIntoThePostCanBeKickedAlongIt) {
  const SimParams p = defaultSimParams();
  for (double gap : {0.082, 0.088}) {  // centre to post axis; touching is 0.092
    SimState s = makeSimState(p, 1);
    playOn(s);
    const double fieldSide = std::atan2(-0.019, -0.082);  // in front of the y = -1.10 post
    s.ball.pos_m = {15.05 + gap * std::cos(fieldSide), -1.10 + gap * std::sin(fieldSide),
                    p.ball.radius_m};
    for (int i = 0; i < 10; ++i) stepIdle(p, s);
    const Eigen::Vector3d before = s.ball.pos_m;
    const AgentSlot kicker =
        testing::placeAgent(p, s, Side::Left, 9, before.x() - 0.007, before.y() - 0.266);
    testing::stepWith(p, s, kicker, protocol::KickCommand{0.0, 20.0});
    for (int i = 0; i < 50; ++i) stepIdle(p, s);
    SCOPED_TRACE("gap " + std::to_string(gap));
    EXPECT_GT((s.ball.pos_m - before).norm(), 1.0);
  }
}

}  // namespace
}  // namespace scorpius::sim
