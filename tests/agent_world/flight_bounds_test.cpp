// The closed-form flight bounds behind canShootToPosition's exact skips
// (agent/decide/flight_bounds.h) against the ball model itself, on seeded kicks: every flight
// after the first stays under laterFlightsApex, and every ball launched at sureArrivingSpeed
// arrives with the wanted speed. Each test also shows that a bound a little too tight (the
// restitution 5 % low, the first contact's speed loss left out) is broken by some kick, so a
// wrong bound fails here rather than in a match.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "agent/decide/flight_bounds.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

constexpr double kDeg = 3.141592653589793 / 180.0;

BallState kick(double speed, double elev, const ball::BallModelParams& p) {
  BallState s;
  s.pos_m = {-3.0, 2.0, p.restHeight_m};
  s.vel_mps = {speed * std::cos(elev) * 0.8, speed * std::cos(elev) * 0.6, speed * std::sin(elev)};
  return s;
}

// The highest the ball gets after its first contact, sampled every 2 ms (a bounce is where
// the vertical speed jumps up: in flight it only falls).
double highestAfterFirstContact(const ball::Trajectory& ball) {
  double best = -1.0, lastVz = ball.at(0.0).vel_mps.z();
  bool landed = false;
  for (double t = 0.002; t < 8.0; t += 0.002) {
    const BallState b = ball.at(t);
    landed = landed || b.vel_mps.z() > lastVz;
    lastVz = b.vel_mps.z();
    if (landed) best = std::max(best, b.pos_m.z());
  }
  return best;
}

TEST(FlightBounds, LaterFlightsStayUnderTheirApexBound) {
  const ball::BallModelParams p;
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> speed(1.0, 20.0), elev(3.0 * kDeg, 60.0 * kDeg);
  int bounced = 0, nearBound = 0;
  for (int k = 0; k < 300; ++k) {
    const BallState s = kick(speed(rng), elev(rng), p);
    const double vz = s.vel_mps.z();
    const double highest = highestAfterFirstContact(ball::Trajectory(s, p));
    if (highest < 0.0) continue;
    ++bounced;
    const auto bound = laterFlightsApex(vz, p);
    ASSERT_TRUE(bound);
    ASSERT_LE(highest, *bound) << "kick " << k << " vz " << vz;
    // With 5 % less restitution the bound would be wrong for this kick.
    ball::BallModelParams low = p;
    low.restitution *= 0.95;
    nearBound += highest > *laterFlightsApex(vz, low);
  }
  EXPECT_GT(bounced, 250);
  EXPECT_GT(nearBound, 20);
  ball::BallModelParams bouncy = p;
  bouncy.restitution = 1.2;  // later flights could rise higher than the first: no bound
  EXPECT_FALSE(laterFlightsApex(3.0, bouncy));
}

double speedAt(const ball::Trajectory& ball, double distance) {
  const auto t = ball.timeToCover(distance);
  return t ? ball.at(*t).vel_mps.head<2>().norm() : 0.0;
}

TEST(FlightBounds, EveryBallFromTheSureSpeedOnArrives) {
  const ball::BallModelParams p;
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> dist(0.5, 20.0), arrival(0.2, 4.0), elev(0.0, 50.0 * kDeg),
      faster(1.0, 1.5);
  int lofted = 0, keepNeeded = 0;
  for (int k = 0; k < 400; ++k) {
    const double d = dist(rng), va = arrival(rng), e = k % 4 == 0 ? 0.0 : elev(rng);
    const double vx = sureArrivingSpeed(d, va, p);
    for (const double scale : {1.0, faster(rng)}) {
      const ball::Trajectory ball(kick(vx * scale / std::cos(e), e, p), p);
      ASSERT_GE(speedAt(ball, d), va) << "kick " << k << " d " << d << " e " << e;
    }
    lofted += e > 0.0;
    // Without the first contact's loss (keep vx - kMax d >= va) some lofted balls fall short.
    const double kMax = std::max(p.airDecay_per_s, p.rollingDecay_per_s);
    const ball::Trajectory naive(kick((va + kMax * d) / std::cos(e), e, p), p);
    keepNeeded += speedAt(naive, d) < va;
  }
  EXPECT_GT(lofted, 250);
  EXPECT_GT(keepNeeded, 10);
  ball::BallModelParams noKeep = p;
  noKeep.impactKeep = 0.0;  // a contact that stops the ball: nothing is sure to arrive
  EXPECT_TRUE(std::isinf(sureArrivingSpeed(5.0, 1.0, noKeep)));
}

// Z(b) is the model's own first flight: the height of the ball when it has covered b, for
// every b the flight reaches, and it grows with the launch speed (the skips rely on both).
TEST(FlightBounds, FirstFlightHeightIsTheModelsAndGrowsWithSpeed) {
  const ball::BallModelParams p;
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> speed(2.0, 20.0), elev(5.0 * kDeg, 50.0 * kDeg),
      share(0.02, 0.98);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    const double v = speed(rng), e = elev(rng);
    const BallState s = kick(v, e, p);
    const ball::Trajectory ball(s, p);
    const double vx = v * std::cos(e);
    const double b = share(rng) * vx / p.airDecay_per_s;  // somewhere the flight could reach
    const double z = firstFlightHeight(b, vx, e, p);
    ASSERT_LE(z, firstFlightHeight(b, vx * 1.01, e, p));
    if (z < p.restHeight_m + 1e-6) continue;  // down before b: a later flight or the roll
    const auto t = ball.timeToCover(b);
    ASSERT_TRUE(t);
    ASSERT_NEAR(ball.at(*t).pos_m.z(), z, 1e-9) << "kick " << k << " b " << b;
    ++checked;
  }
  EXPECT_GT(checked, 60);
}

}  // namespace
}  // namespace scorpius::agent
