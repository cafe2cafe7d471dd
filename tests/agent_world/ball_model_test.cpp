// The ball model against ball-physics.md (derived and measured numbers) and against the real
// rcssserver3d 0.7.3 ball runs in the fixtures.

#include <gtest/gtest.h>

#include <cmath>

#include "soccer/ball_model.h"
#include "tests/agent_world/fixture_ball_track.h"

namespace scorpius {
namespace {

using ball::BallModelParams;

BallState rolling(double vx, double vy = 0.0) {
  BallState s;
  s.pos_m = {0.0, 0.0, 0.0403};
  s.vel_mps = {vx, vy, 0.0};
  return s;
}

TEST(BallModel, RollingMatchesTheMeasuredStoppingDistances) {
  const BallModelParams p;
  // ball-physics.md section 3 table, "measured (k 1.06)" column.
  EXPECT_NEAR(ball::rollingStopDistance(5.0, p), 4.72, 0.01);
  EXPECT_NEAR(ball::rollingStopDistance(10.0, p), 9.43, 0.01);
  EXPECT_NEAR((ball::stopPoint(rolling(5.0), p) - Eigen::Vector2d(4.72, 0)).norm(), 0.0, 0.01);
  // Per-cycle factor 0.979 (section 1.1).
  const BallState next = ball::predict(rolling(2.0), 0.02, p);
  EXPECT_NEAR(next.vel_mps.x() / 2.0, 0.979, 0.0005);
}

TEST(BallModel, TimeToCoverInvertsTheDistanceAndRefusesTheUnreachable) {
  const BallModelParams p;
  const auto t = ball::rollingTimeToCover(3.0, 5.0, p);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(ball::rollingDistance(5.0, *t, p), 3.0, 1e-9);
  EXPECT_FALSE(ball::rollingTimeToCover(4.8, 5.0, p).has_value());  // beyond v0/k = 4.72 m
  const auto general = ball::timeToCover(rolling(5.0), 3.0, p);
  ASSERT_TRUE(general.has_value());
  EXPECT_NEAR(*general, *t, 1e-9);
  // v(s) = v0 - k s, so a launch of va + k d arrives with va.
  const double v0 = ball::rollingLaunchSpeed(6.0, 1.0, p);
  const auto tt = ball::rollingTimeToCover(6.0, v0, p);
  ASSERT_TRUE(tt.has_value());
  EXPECT_NEAR(ball::predict(rolling(v0), *tt, p).vel_mps.x(), 1.0, 1e-9);
}

TEST(BallModel, FlightDecaysLikeTheMeasuredAirDragAndBouncesAsMeasured) {
  const BallModelParams p;
  BallState s;
  s.pos_m = {1.0, 0.5, 0.3};
  s.vel_mps = {2.920, 0.0, 3.0};
  // Horizontal 2.920 -> 2.663 m/s over 0.24 s of flight (section 3).
  EXPECT_NEAR(ball::predict(s, 0.24, p).vel_mps.x(), 2.663, 0.005);
  // The first contact keeps 5/7 of the horizontal speed (measured 0.72) and bounces with e.
  const auto contact = ball::timeToCover(s, 0.0, p);
  ASSERT_TRUE(contact.has_value());
  BallState before = s, after = s;
  for (double t = 0.0; t < 2.0; t += 0.001) {
    after = ball::predict(s, t, p);
    if (after.vel_mps.z() > 0.0 && before.vel_mps.z() < 0.0) break;
    before = after;
  }
  EXPECT_NEAR(after.vel_mps.x() / before.vel_mps.x(), 0.714, 0.01);
  EXPECT_NEAR(after.vel_mps.z() / -before.vel_mps.z(), 0.68, 0.02);
  EXPECT_EQ(ball::phaseOf(ball::predict(s, 3.0, p), p), ball::BallPhase::Rolling);
}

TEST(BallModel, SpeedThresholdTime) {
  const BallModelParams p;
  const double t = ball::timeUntilSpeedBelow(rolling(4.0), 1.0, p);
  EXPECT_NEAR(t, std::log(4.0) / 1.06, 1e-9);
  EXPECT_EQ(ball::timeUntilSpeedBelow(rolling(0.5), 1.0, p), 0.0);
}

// The real 0.7.3 monitor sample: the ball rolls from message 192 to the (dropBall) at 250.
TEST(BallModel, PredictsTheRealRollingBallOfTheMonitorSample) {
  auto track = readFixtureBallTrack("rcssserver3d-monitor-sample.txt");
  ASSERT_TRUE(track.ok()) << track.error().message;
  const auto roll = samplesBetween(*track, 192, 249);
  ASSERT_GE(roll.size(), 50u);
  const double k = fitRollingDecay(roll, 2);
  EXPECT_GT(k, 1.00);  // ball-physics.md section 4.5
  EXPECT_LT(k, 1.12);
  const BallModelParams p;
  const BallState start = stateAt(roll, 2);
  double worst = 0.0;
  for (std::size_t i = 3; i < roll.size(); ++i) {
    const BallState pred = ball::predict(start, roll[i].time_s - roll[2].time_s, p);
    worst = std::max(worst, (pred.pos_m.head<2>() - roll[i].pos_m.head<2>()).norm());
  }
  EXPECT_LT(worst, 0.03) << "metres, over " << roll.back().time_s - roll[2].time_s << " s";
}

// The sparkmonitor log: 5 Hz samples of a ball rolling from record 66 to 114.
TEST(BallModel, FitsTheRealRollingBallOfTheSparkmonitorLog) {
  auto track = readFixtureBallTrack("rcssserver3d-sparkmonitor-sample.log");
  ASSERT_TRUE(track.ok()) << track.error().message;
  const auto roll = samplesBetween(*track, 67, 110);
  ASSERT_GE(roll.size(), 20u);
  const double k = fitRollingDecay(roll, 1);
  EXPECT_NEAR(k, 1.062, 0.03);
  const BallModelParams p;
  const BallState start = stateAt(roll, 1);
  const Eigen::Vector2d rest = ball::stopPoint(start, p);
  const double travelled = (roll.back().pos_m.head<2>() - start.pos_m.head<2>()).norm();
  EXPECT_LT((rest - roll.back().pos_m.head<2>()).norm(), 0.05 * travelled + 0.02);
}

}  // namespace
}  // namespace scorpius
