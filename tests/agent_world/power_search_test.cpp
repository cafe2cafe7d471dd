// canShootToPosition's power search (agent/decide/can_shoot_to_position.cpp) finds the former
// 14-step bisection's power with a bracket narrowed by regula falsi, and skips elevations
// whose apex cannot clear an opponent on the path. Checked here, bit for bit, against the
// former search written out again on the ball model (one ball::Trajectory per question, as it
// was), on seeded random passes with and without opponents on the line, with the shipped
// parameters and with other kick scales; and the closed-form travel-time bound behind the
// makers' prunes against travelTime itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "agent/decide/can_shoot_to_position.h"
#include "agent/decide/time_models.h"
#include "scenario_world.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

constexpr double kDeg = kPi / 180.0;

double speedAt(const BallState& s, double distance, const AgentParams& p) {
  const ball::Trajectory ball(s, p.ballModel);
  const auto t = ball.timeToCover(distance);
  return t ? ball.at(*t).vel_mps.head<2>().norm() : 0.0;
}

// The former power search: 14 halvings of [0, MaxKickForce], a full trajectory each.
double formerPower(const Eigen::Vector2d& ball, double dir, double elev, double distance,
                   double arrival, const AgentParams& p) {
  if (elev <= 1e-6) {
    return powerForSpeed(ball::rollingLaunchSpeed(distance, arrival, p.ballModel), false, p.body);
  }
  const double maxPower = p.body.maxKickForce;
  if (speedAt(launchedBall(ball, dir, elev, maxPower, p), distance, p) < arrival) {
    return 2.0 * maxPower;
  }
  double lo = 0.0, hi = maxPower;
  for (int i = 0; i < 14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (speedAt(launchedBall(ball, dir, elev, mid, p), distance, p) >= arrival ? hi : lo) = mid;
  }
  return hi;
}

// The former canShootToPosition around it: every elevation, every blocker checked on the
// trajectory at the power found.
ShootToPositionTrace formerShot(const WorldModel& wm, const Eigen::Vector2d& target, double arrival,
                                const AgentParams& p) {
  ShootToPositionTrace out;
  const Eigen::Vector2d ball = wm.ballPos();
  const Eigen::Vector2d d = target - ball;
  out.distance_m = d.norm();
  const double dir = std::atan2(d.y(), d.x());
  const Eigen::Vector2d u = d / out.distance_m;
  std::vector<double> blockers;
  for (const auto& o : wm.opponents) {
    const Eigen::Vector2d r = o.pos_m - ball;
    const double along = r.dot(u);
    if (along <= 0.0 || along >= out.distance_m) continue;
    if (std::abs(u.x() * r.y() - u.y() * r.x()) <= p.players.opponentReach_m) {
      blockers.push_back(along);
    }
  }
  bool foundMin = false;
  const double step = 5.0 * kDeg;
  for (double elev = 0.0; elev <= p.body.maxKickDegree_rad + 1e-9; elev += step) {
    const double power = formerPower(ball, dir, elev, out.distance_m, arrival, p);
    const BallState s = launchedBall(ball, dir, elev, std::min(power, p.body.maxKickForce), p);
    const ball::Trajectory flight(s, p.ballModel);
    // As the maker checks them, in the opponents' order: a blocker the ball stops short of
    // ends the check (the power check then decides).
    bool clears = true;
    for (const double b : blockers) {
      const auto t = flight.timeToCover(b);
      if (!t) break;
      if (flight.at(*t).pos_m.z() <= p.players.maxInterceptHeight_m) {
        clears = false;
        break;
      }
    }
    if (!clears) continue;
    if (!foundMin) out.minElevation_rad = elev;
    foundMin = true;
    const auto t = flight.timeToCover(out.distance_m);
    const double va = t ? flight.at(*t).vel_mps.head<2>().norm() : 0.0;
    if (power > p.body.maxKickForce || va + 1e-9 < arrival) continue;
    out.ok = true;
    out.refusal = Refusal::Accepted;
    out.elevation_rad = elev;
    out.power = std::max(power, 1.0);
    out.launchSpeed_mps = s.vel_mps.norm();
    out.arrivalSpeed_mps = va;
    return out;
  }
  out.refusal = foundMin ? Refusal::TooFar : Refusal::TooSteep;
  if (!foundMin) out.minElevation_rad = p.body.maxKickDegree_rad + step;
  return out;
}

struct Tally {
  int cases = 0, accepted = 0, lifted = 0, blocked = 0, steep = 0;
};

// Random passes from a ball near the centre, opponents often right on the line; with
// `atTheBall`, short passes with the opponents within 1.6 m of the ball (the scenes where the
// search is refused at elevation after elevation, and the maker's skips decide most of them).
Tally compareOnSeededPasses(const AgentParams& p, unsigned seed, int cases,
                            bool atTheBall = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Tally tally;
  for (int c = 0; c < cases; ++c) {
    const Eigen::Vector2d ball{-5.0 + 10.0 * uni(rng), -5.0 + 10.0 * uni(rng)};
    WorldModel wm = scenario(ball - Eigen::Vector2d(0.3, 0.0), ball);
    const double len = atTheBall ? 1.5 + 11.0 * uni(rng) : 1.0 + 19.0 * uni(rng);
    const double ang = 2.0 * kPi * uni(rng);
    const Eigen::Vector2d u{std::cos(ang), std::sin(ang)};
    const Eigen::Vector2d target = ball + len * u;
    const int onLine =
        atTheBall ? 1 + static_cast<int>(2.0 * uni(rng)) : static_cast<int>(3.0 * uni(rng));
    for (int k = 0; k < onLine; ++k) {
      const double along =
          atTheBall ? std::min(0.4 + 1.2 * uni(rng), 0.9 * len) : len * (0.1 + 0.8 * uni(rng));
      const double off = 0.6 * (uni(rng) - 0.5);
      addOpponent(wm, k + 1, ball + along * u + off * Eigen::Vector2d(-u.y(), u.x()));
    }
    addOpponent(wm, 9, ball + Eigen::Vector2d(8.0 * uni(rng) - 4.0, 8.0 * uni(rng) - 4.0));
    const double arrival = 0.5 + 3.0 * uni(rng);
    const ShootToPositionTrace want = formerShot(wm, target, arrival, p);
    const ShootToPositionTrace got = canShootToPosition(wm, {target, arrival, false}, p);
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(c));
    EXPECT_EQ(got.ok, want.ok);
    EXPECT_EQ(got.refusal, want.refusal);
    EXPECT_EQ(got.minElevation_rad, want.minElevation_rad);
    EXPECT_EQ(got.elevation_rad, want.elevation_rad);
    EXPECT_EQ(got.power, want.power);
    EXPECT_EQ(got.launchSpeed_mps, want.launchSpeed_mps);
    EXPECT_EQ(got.arrivalSpeed_mps, want.arrivalSpeed_mps);
    ++tally.cases;
    tally.accepted += want.ok ? 1 : 0;
    tally.lifted += want.ok && want.elevation_rad > 0.0 ? 1 : 0;
    tally.blocked += want.minElevation_rad > 0.0 ? 1 : 0;
    tally.steep += want.minElevation_rad >= 20.0 * kDeg - 1e-9 ? 1 : 0;
  }
  return tally;
}

TEST(PowerSearch, GivesTheFormerBisectionsVerdictBitForBit) {
  const Tally t = compareOnSeededPasses(AgentParams{}, 11, 300);
  // The sample must reach the cases the search is for: lifted passes over an opponent, and
  // blocked ones refused.
  EXPECT_GT(t.lifted, 30);
  EXPECT_GT(t.blocked, 60);
  EXPECT_GT(t.accepted, t.lifted);
  EXPECT_LT(t.accepted, t.cases);
}

// An opponent at the ball: every elevation below the one that clears him has its own
// search refused by the blocker (in the ball's first flight or after its first bounce). The
// maker skips most of them on the flight bounds; the verdicts must stay the search's.
TEST(PowerSearch, OpponentAtTheBallGivesTheFormerVerdictBitForBit) {
  const Tally t = compareOnSeededPasses(AgentParams{}, 14, 300, true);
  EXPECT_GT(t.steep, 60);  // four or more elevations refused before the first that clears
  EXPECT_GT(t.lifted, 60);
  EXPECT_LT(t.accepted, t.cases);
  AgentParams p;
  p.body.maxKickDegree_rad = 60.0 * kDeg;
  p.players.maxInterceptHeight_m = 0.8;
  compareOnSeededPasses(p, 15, 150, true);
}

TEST(PowerSearch, MatchesWithOtherKickScalesAndLimits) {
  AgentParams p;
  p.body.kickSpeedPerPowerAir_mps = 0.21;  // a stronger kicker
  p.body.maxKickDegree_rad = 60.0 * kDeg;
  compareOnSeededPasses(p, 12, 120);
  p = AgentParams{};
  p.body.maxKickForce = 63.0;  // a grid that is not a power of two times 100
  p.players.maxInterceptHeight_m = 0.8;
  compareOnSeededPasses(p, 13, 120);
}

// The power that just keeps the arrival speed lies in the grid's last step below
// MaxKickForce: the kick is then made at MaxKickForce, with that power's own trajectory.
TEST(PowerSearch, ThresholdInTheLastGridStepBelowMax) {
  const AgentParams p;
  const double grid = p.body.maxKickForce / (1 << 14);
  for (int k = 0; k < 9; ++k) {
    const double len = 6.0 + k;
    WorldModel wm = scenario({-0.3, 0.0}, {0.0, 0.0});
    addOpponent(wm, 4, {0.5 * len, 0.05});
    const Eigen::Vector2d target{len, 0.0};
    const BallState s =
        launchedBall({0.0, 0.0}, 0.0, 15.0 * kDeg, p.body.maxKickForce - 0.3 * grid, p);
    const double arrival = speedAt(s, len, p);
    const ShootToPositionTrace want = formerShot(wm, target, arrival, p);
    const ShootToPositionTrace got = canShootToPosition(wm, {target, arrival, false}, p);
    SCOPED_TRACE("distance " + std::to_string(len));
    EXPECT_EQ(got.refusal, want.refusal);
    EXPECT_EQ(got.elevation_rad, want.elevation_rad);
    EXPECT_EQ(got.power, want.power);
    EXPECT_EQ(got.arrivalSpeed_mps, want.arrivalSpeed_mps);
  }
}

TEST(TravelTimeLowerBound, NeverExceedsTheTravelTime) {
  const BodyParams body;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double worstGap_s = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double d = i < 10 ? 1e-4 * i : 30.0 * uni(rng) * uni(rng);
    const double v0 = body.maxSpeed_mps * (1.4 * uni(rng) - 0.2);  // some out of [0, vT]
    const double t = travelTime(d, body, v0);
    const double lb = travelTimeLowerBound(d, body, v0);
    EXPECT_LE(lb, t) << "d " << d << " v0 " << v0;
    worstGap_s = std::max(worstGap_s, t - lb);
  }
  // Tight enough to prune: a player at rest within tau / 3 (d / vT alone is off by tau).
  EXPECT_LT(worstGap_s, body.driveTimeConstant_s / 3.0);
  EXPECT_NEAR(travelTimeLowerBound(6.82, body, body.maxSpeed_mps), 2.0, 1e-8);
}

}  // namespace
}  // namespace scorpius::agent
