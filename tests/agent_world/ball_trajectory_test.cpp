// ball::Trajectory (contacts solved once, for the pass and shot makers) against the free
// functions it replaces: the same doubles bit for bit, on the real ball of the 0.7.3 monitor
// sample and on seeded launches that fly, bounce, roll and stop. A pass or shot verdict that
// reads the trajectory is therefore the verdict it was before.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "fixture_ball_track.h"
#include "soccer/ball_trajectory.h"

namespace scorpius {
namespace {

using ball::BallModelParams;

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool sameState(const BallState& a, const BallState& b) {
  for (int i = 0; i < 3; ++i) {
    if (!sameBits(a.pos_m[i], b.pos_m[i]) || !sameBits(a.vel_mps[i], b.vel_mps[i])) return false;
  }
  return true;
}

// Every query a maker makes, on one start state; returns the number of checks made.
int expectIdentical(const BallState& s, const BallModelParams& p) {
  const ball::Trajectory trajectory(s, p);
  int checks = 0;
  for (double t = 0.0; t <= 6.0; t += 0.037) {
    EXPECT_TRUE(sameState(trajectory.at(t), ball::predict(s, t, p))) << "t = " << t;
    ++checks;
  }
  for (double d = 0.0; d <= 30.0; d += 0.29) {
    const auto a = trajectory.timeToCover(d);
    const auto b = ball::timeToCover(s, d, p);
    EXPECT_EQ(a.has_value(), b.has_value()) << "d = " << d;
    if (a && b) {
      EXPECT_TRUE(sameBits(*a, *b)) << "d = " << d << ": " << *a << " vs " << *b;
      // The makers' pattern: where is the ball when it has covered d?
      EXPECT_TRUE(sameState(trajectory.at(*a), ball::predict(s, *b, p))) << "d = " << d;
    }
    ++checks;
  }
  // The speeds the players ask about (MaxBallControllableSpeed and others), the start's own
  // speed, and the zero a decaying ball never reaches.
  const double start = s.vel_mps.head<2>().norm();
  for (double v : {0.0, 0.3, 1.0, 2.5, 6.0, 15.0, start, 0.5 * start}) {
    const double a = trajectory.timeUntilSpeedBelow(v);
    const double b = ball::timeUntilSpeedBelow(s, v, p);
    EXPECT_TRUE(sameBits(a, b)) << "v = " << v << ": " << a << " vs " << b;
    ++checks;
  }
  return checks;
}

TEST(BallTrajectory, GivesTheFreeFunctionsBitsOnTheRealMonitorBall) {
  auto track = readFixtureBallTrack("rcssserver3d-monitor-sample.txt");
  ASSERT_TRUE(track.ok()) << track.error().message;
  const auto moving = samplesBetween(*track, 0, 400);
  ASSERT_GE(moving.size(), 60u);
  const BallModelParams p;
  int checks = 0;
  for (std::size_t i = 1; i + 1 < moving.size(); ++i)
    checks += expectIdentical(stateAt(moving, i), p);
  EXPECT_GT(checks, 5000);
}

TEST(BallTrajectory, GivesTheFreeFunctionsBitsOnSeededLaunches) {
  const BallModelParams p;
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> speed(0.0, 25.0), elev(0.0, 1.2), dir(-3.2, 3.2),
      height(p.restHeight_m, 2.0), vz(-6.0, 6.0);
  int airborne = 0, landed = 0;
  for (int k = 0; k < 300; ++k) {
    BallState s;
    const double v = speed(rng), e = k % 3 == 0 ? 0.0 : elev(rng), a = dir(rng);
    s.pos_m = {1.0, -2.0, k % 5 == 0 ? height(rng) : p.restHeight_m};
    s.vel_mps = {v * std::cos(e) * std::cos(a), v * std::cos(e) * std::sin(a),
                 k % 7 == 0 ? vz(rng) : v * std::sin(e)};
    expectIdentical(s, p);
    if (ball::phaseOf(s, p) != ball::BallPhase::Airborne) continue;
    ++airborne;
    if (ball::phaseOf(ball::predict(s, 3.0, p), p) != ball::BallPhase::Airborne) ++landed;
  }
  // The set covers pure rolls, flights still up after 3 s and flights that bounced down to a roll.
  EXPECT_GT(airborne, 100);
  EXPECT_GT(landed, 50);
  EXPECT_LT(landed, airborne);
}

TEST(BallTrajectory, PredictPathIsPredictAtEveryStep) {
  const BallModelParams p;
  BallState s;
  s.pos_m = {0.0, 0.0, p.restHeight_m};
  s.vel_mps = {9.0, 2.0, 6.0};  // a lob: flight, bounces, roll
  const auto path = ball::predictPath(s, 3.0, 0.1, p);
  ASSERT_EQ(path.size(), 31u);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_TRUE(sameState(path[i], ball::predict(s, static_cast<double>(i) * 0.1, p))) << i;
  }
}

// The contacts are solved lazily, as far as each question needs: a fresh trajectory asked
// about its far end first, questions in a random order, and a copy of a half-solved one must
// all give the full walk's bits (a flight solved from the wrong state, or the rolling
// remainder taken before the last flight, would not).
TEST(BallTrajectory, AnswersDoNotDependOnTheOrderOfTheQuestions) {
  const BallModelParams p;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(0.5, 20.0), elev(0.05, 1.1), t(0.0, 5.0),
      d(0.0, 25.0);
  int bounced = 0;
  for (int k = 0; k < 200; ++k) {
    BallState s;
    const double v = speed(rng), e = elev(rng);
    s.pos_m = {0.5, 1.0, p.restHeight_m};
    s.vel_mps = {v * std::cos(e), 0.3 * v * std::cos(e), v * std::sin(e)};
    const double far = t(rng) + 1.0;
    const ball::Trajectory farFirst(s, p);
    ASSERT_TRUE(sameState(farFirst.at(far), ball::predict(s, far, p))) << k;
    const ball::Trajectory byDistance(s, p);
    const double dist = d(rng);
    const auto a = byDistance.timeToCover(dist), b = ball::timeToCover(s, dist, p);
    ASSERT_EQ(a.has_value(), b.has_value()) << k;
    if (a) {
      ASSERT_TRUE(sameBits(*a, *b)) << k;
    }
    const ball::Trajectory mixed(s, p);
    (void)mixed.at(0.3 * far);  // solves the first flights only
    // Copies carry the half-solved state on: one constructed, one assigned over a trajectory
    // solved farther.
    const ball::Trajectory copy = mixed;  // NOLINT(performance-unnecessary-copy-initialization)
    ball::Trajectory assigned(s, p);
    (void)assigned.at(far);
    assigned = mixed;
    for (int q = 0; q < 12; ++q) {
      const double tq = t(rng), dq = d(rng);
      ASSERT_TRUE(sameState(mixed.at(tq), ball::predict(s, tq, p))) << k << " t " << tq;
      ASSERT_TRUE(sameState(copy.at(tq), ball::predict(s, tq, p))) << k << " t " << tq;
      ASSERT_TRUE(sameState(assigned.at(tq), ball::predict(s, tq, p))) << k << " t " << tq;
      const double vq = 0.1 * dq;  // speeds 0-2.5 m/s, from a half-solved copy
      ASSERT_TRUE(sameBits(copy.timeUntilSpeedBelow(vq), ball::timeUntilSpeedBelow(s, vq, p)))
          << k << " v " << vq;
      const auto x = copy.timeToCover(dq), y = ball::timeToCover(s, dq, p);
      ASSERT_EQ(x.has_value(), y.has_value()) << k << " d " << dq;
      if (x) {
        ASSERT_TRUE(sameBits(*x, *y)) << k << " d " << dq;
      }
    }
    bounced += ball::phaseOf(ball::predict(s, far, p), p) != ball::BallPhase::Airborne;
  }
  EXPECT_GT(bounced, 50);  // many questions past the last flight, into the roll
}

}  // namespace
}  // namespace scorpius
