// DESIGN.md section 3: the ball model in soccer/ (what the agents predict with) calibrated
// against the embedded simulation. A sphere kicks the ball along the ground at several powers;
// from the ball's state once the kick's push is over, the model predicts where the ball stops,
// when it gets half and 80 % of the way there, and how long it rolls. The simulation must agree
// within 3 % of the distance and 0.1 s. The same numbers against the measured 0.7.3 decay are in
// ball-physics.md section 3 (k = 1.063 /s); the model's constant is 1.06 /s.

#include <cmath>
#include <optional>

#include "sim/referee.h"
#include "sim_test_util.h"
#include "soccer/ball_model.h"

namespace scorpius::sim {
namespace {

using testing::placeAgent;
using testing::playOn;
using testing::stepIdle;
using testing::stepWith;

struct Roll {
  BallState start;        // after the push
  double distance_m = 0;  // from start to where the ball rests
  double time50_s = 0;    // from start until half of distance_m is covered
  double time80_s = 0;    // ... until 80 %
  double stopTime_s = 0;  // from start until slower than the model's stopped speed
  double kickSpeed_mps = 0;
};

// Steps (fractional, interpolated inside the crossing step) until the path has covered
// `fraction` of `distance` from its first point.
double timeToFraction(const std::vector<Eigen::Vector2d>& path, double fraction, double distance) {
  double before = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double after = (path[i] - path.front()).norm();
    if (after >= fraction * distance) {
      return static_cast<double>(i - 1) + (fraction * distance - before) / (after - before);
    }
    before = after;
  }
  return static_cast<double>(path.size() - 1);
}

Roll kickAndRoll(double power, std::uint64_t seed, const ball::BallModelParams& model) {
  const SimParams p = defaultSimParams();
  SimState s = makeSimState(p, seed);
  playOn(s);
  const AgentSlot a = placeAgent(p, s, Side::Left, 5, -13.27, 0);
  placeBall(p, s, {-13.0, 0, p.ball.radius_m});
  for (int i = 0; i < 5; ++i) stepIdle(p, s);  // let the ball settle into the grass
  stepWith(p, s, a, protocol::KickCommand{0, power});
  // The push lasts kick.steps; the ball then hops on the elevation noise for a few cycles.
  for (int i = 0; i < p.profile.kick.steps + 20; ++i) stepIdle(p, s);
  Roll r;
  r.start = {s.ball.pos_m, s.ball.vel_mps};
  r.kickSpeed_mps = s.ball.vel_mps.head<2>().norm();
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i < 1500; ++i) {
    path.push_back(s.ball.pos_m.head<2>());
    if (s.ball.vel_mps.head<2>().norm() < model.stoppedSpeed_mps) break;
    stepIdle(p, s);
  }
  r.stopTime_s = static_cast<double>(path.size() - 1) * p.world.cycle_s;
  r.distance_m = (path.back() - path.front()).norm();
  r.time50_s = timeToFraction(path, 0.5, r.distance_m) * p.world.cycle_s;
  r.time80_s = timeToFraction(path, 0.8, r.distance_m) * p.world.cycle_s;
  return r;
}

constexpr double kTimeTolerance_s = 0.1;

TEST(BallModelCalibration, KickedBallsRollAsTheModelPredicts) {
  const ball::BallModelParams model;
  for (double power : {15.0, 30.0, 50.0, 75.0, 100.0}) {
    const Roll r = kickAndRoll(power, static_cast<std::uint64_t>(power), model);
    ASSERT_GT(r.distance_m, 1.0) << "power " << power;
    const double predicted = (ball::stopPoint(r.start, model) - r.start.pos_m.head<2>()).norm();
    EXPECT_NEAR(predicted, r.distance_m, 0.03 * r.distance_m) << "power " << power;
    const auto t50 = ball::timeToCover(r.start, 0.5 * r.distance_m, model);
    const auto t80 = ball::timeToCover(r.start, 0.8 * r.distance_m, model);
    ASSERT_TRUE(t50.has_value() && t80.has_value()) << "power " << power;
    EXPECT_NEAR(*t50, r.time50_s, kTimeTolerance_s) << "power " << power;
    EXPECT_NEAR(*t80, r.time80_s, kTimeTolerance_s) << "power " << power;
    const double tStop = ball::timeUntilSpeedBelow(r.start, model.stoppedSpeed_mps, model);
    EXPECT_NEAR(tStop, r.stopTime_s, 0.03 * r.stopTime_s + 0.1) << "power " << power;
    const std::string line =
        std::to_string(r.kickSpeed_mps) + " m/s, " + std::to_string(r.distance_m) + " m (model " +
        std::to_string(predicted) + " m), t50 " + std::to_string(r.time50_s) + " s (model " +
        std::to_string(*t50) + " s), t80 " + std::to_string(r.time80_s) + " s (model " +
        std::to_string(*t80) + " s), stop " + std::to_string(r.stopTime_s) + " s (model " +
        std::to_string(tStop) + " s)";
    RecordProperty("power" + std::to_string(static_cast<int>(power)), line);
  }
}

TEST(BallModelCalibration, AWrongDecayIsCaught) {
  // The comparison is sharp enough to notice the model decay 1.06 /s replaced by 1.2 /s.
  ball::BallModelParams wrong;
  wrong.rollingDecay_per_s = 1.2;
  const Roll r = kickAndRoll(60, 60, wrong);
  const double predicted = (ball::stopPoint(r.start, wrong) - r.start.pos_m.head<2>()).norm();
  EXPECT_GT(std::abs(predicted - r.distance_m), 0.05 * r.distance_m);
}

}  // namespace
}  // namespace scorpius::sim
