// Phase-1 decision makers on constructed world states (paper section III), and their exact
// prunes (the lower bounds that skip most path points, the elevations no arriving ball can
// clear, the nearest-opponent bound) against the unpruned scans written out again here,
// bit for bit over seeded world states.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "agent/decide/can_dribble.h"
#include "agent/decide/can_pass.h"
#include "agent/decide/can_shoot_to_position.h"
#include "agent/decide/find_opponent_to_mark.h"
#include "agent/decide/shoot_to_goal.h"
#include "agent/decide/time_models.h"
#include "soccer/ball_trajectory.h"
#include "tests/agent_world/scenario_world.h"

namespace scorpius::agent {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ShootToGoal, FindsTheFreeShotWhenTheGoalieIsOutOfPosition) {
  WorldModel wm = scenario({5.7, 0.0}, {6.0, 0.0});
  addOpponent(wm, 1, {12.0, 6.0});  // the keeper has wandered out
  const AgentParams p;
  const ShootTrace shot = shootToGoal(wm, p);
  // 7 lateral targets at 3 heights (the ground first): agent.json shoot.heightTargets.
  ASSERT_EQ(shot.targets.size(), 21u);
  ASSERT_TRUE(shot.ok);
  const auto& best = shot.targets[static_cast<std::size_t>(shot.chosen)];
  EXPECT_GT(best.dt_s, 0.0);
  EXPECT_EQ(best.refusal, Refusal::Accepted);
  EXPECT_EQ(best.goalie.unum, 1);
  EXPECT_NEAR(best.dt_s, best.Tg_s - (best.Tb_s + best.Tr_s), 1e-12);  // equation (1)
  // The target farthest from the keeper (at -y) leaves him the most time, the one at +y the least.
  EXPECT_GT(shot.targets.front().dt_s, shot.targets[6].dt_s);
  EXPECT_LE(best.shot.power, p.body.maxKickForce);
}

TEST(ShootToGoal, RefusesTheShotTheGoalieCovers) {
  WorldModel wm = scenario({2.7, 0.0}, {3.0, 0.0});
  addOpponent(wm, 1, {14.6, 0.0});  // on his line, in the middle of the goal
  const ShootTrace shot = shootToGoal(wm, AgentParams{});
  EXPECT_FALSE(shot.ok);
  EXPECT_EQ(shot.chosen, -1);
  for (const auto& t : shot.targets) {
    EXPECT_LT(t.dt_s, 0.0);  // the goalie gets there first ...
    // ... or the ball lifted over him would pass over the bar (shoot_heights_test.cpp).
    EXPECT_EQ(t.refusal, t.shot.ok ? Refusal::GoalieFaster : Refusal::TooSteep);
  }
}

TEST(ShootToGoal, AnEmptyGoalIsAlwaysAShot) {
  const WorldModel wm = scenario({-0.3, 0.0}, {0.0, 0.0});
  const ShootTrace shot = shootToGoal(wm, AgentParams{});
  ASSERT_TRUE(shot.ok);
  EXPECT_GT(shot.targets[static_cast<std::size_t>(shot.chosen)].dt_s, 50.0);
}

TEST(CanShootToPosition, LiftsTheBallOverAnOpponentOnThePathOrRefuses) {
  WorldModel wm = scenario({-0.3, 0.0}, {0.0, 0.0});
  AgentParams p;
  const ShootToPositionTrace free = canShootToPosition(wm, {{8.0, 0.0}, 1.0, false}, p);
  ASSERT_TRUE(free.ok);
  EXPECT_EQ(free.minElevation_rad, 0.0);
  // v0 = va + k d for a ground ball: (1 + 1.06 * 8) / 0.16 power units.
  EXPECT_NEAR(free.power, (1.0 + 1.06 * 8.0) / p.body.kickSpeedPerPowerGround_mps, 1e-6);
  addOpponent(wm, 5, {3.0, 0.1});
  const ShootToPositionTrace lifted = canShootToPosition(wm, {{8.0, 0.0}, 1.0, false}, p);
  ASSERT_TRUE(lifted.ok);
  EXPECT_GT(lifted.minElevation_rad, 0.0);
  EXPECT_GE(lifted.elevation_rad, lifted.minElevation_rad);
  p.body.maxKickDegree_rad = 2.0 * kDeg;  // too flat to clear him
  EXPECT_EQ(canShootToPosition(wm, {{8.0, 0.0}, 1.0, false}, p).refusal, Refusal::TooSteep);
  p = AgentParams{};
  p.body.maxKickForce = 10;  // 1.6 m/s cannot carry the ball 8 m
  EXPECT_EQ(canShootToPosition(wm, {{8.0, 0.0}, 1.0, false}, p).refusal, Refusal::TooFar);
}

TEST(CanPass, RefusesAPassThroughAnOpponentsReach) {
  WorldModel wm = scenario({-0.3, 0.0}, {0.0, 0.0});
  addTeammate(wm, 7, {8.0, 0.0});
  addOpponent(wm, 4, {4.0, 0.8});  // beside the line, half way
  const AgentParams p;
  const PassCandidateTrace c = canPass(wm, wm.teammates[0], {PassType::Secure, 0.0}, p);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.refusal, Refusal::Intercepted);
  ASSERT_EQ(c.opponents.size(), 1u);
  EXPECT_TRUE(c.opponents[0].intercepts);
  EXPECT_LE(c.opponents[0].t_s, c.opponents[0].t1_s);
  EXPECT_NEAR(c.opponents[0].p_m.y(), 0.0, 1e-9);  // p(i) lies on the ball path
  EXPECT_LT(c.t1_s, c.t2_s);                       // it is not the race to the ball
}

TEST(CanPass, AcceptsTheOpenPassAndTheTypeDecidesABorderlineOne) {
  WorldModel wm = scenario({-0.3, 0.0}, {0.0, 0.0});
  addTeammate(wm, 7, {8.0, 0.0});
  addOpponent(wm, 4, {2.0, 8.0});
  const AgentParams p;
  const PassCandidateTrace open = canPass(wm, wm.teammates[0], {PassType::Secure, 0.0}, p);
  EXPECT_TRUE(open.ok) << refusalName(open.refusal);
  EXPECT_GT(open.receiverMargin_s, p.pass.secure.secureTime_s);
  EXPECT_FALSE(open.opponents[0].intercepts);
  // An opponent 2.6 m off the path: a risky pass goes, a secure one (E1 0.5 m) does not.
  wm.opponents[0].pos_m = {4.0, 2.6};
  EXPECT_TRUE(canPass(wm, wm.teammates[0], {PassType::Risky, 0.0}, p).ok);
  EXPECT_FALSE(canPass(wm, wm.teammates[0], {PassType::Secure, 0.0}, p).ok);
  const PassTrace all = evaluatePasses(
      wm,
      [](const PlayerBelief&) {
        return PassRequest{PassType::Risky, 0.0};
      },
      p);
  ASSERT_EQ(all.candidates.size(), 1u);
  EXPECT_EQ(all.chosen, 0);
}

TEST(CanPass, RefusesWhenAnOpponentIsFirstAtTheBall) {
  WorldModel wm = scenario({-3.0, 0.0}, {0.0, 0.0});  // we are 3 m away
  addTeammate(wm, 7, {8.0, 0.0});
  addOpponent(wm, 4, {0.5, -0.6});  // he stands next to the ball
  const PassCandidateTrace c = canPass(wm, wm.teammates[0], {PassType::Risky, 0.0}, AgentParams{});
  EXPECT_EQ(c.refusal, Refusal::OpponentFirstToBall);
  EXPECT_GE(c.t1_s, c.t2_s);
}

TEST(CanDribble, TheConeRejectsAnOpponentInsideIt) {
  WorldModel wm = scenario({-0.3, 0.0}, {0.0, 0.0});
  addOpponent(wm, 6, {1.5 * std::cos(10 * kDeg), 1.5 * std::sin(10 * kDeg)});
  const AgentParams p;
  const DribbleTrace in = canDribble(wm, 0.0, p);
  EXPECT_FALSE(in.ok);
  EXPECT_EQ(in.refusal, Refusal::OpponentInCone);
  ASSERT_EQ(in.opponentsInCone.size(), 1u);
  EXPECT_EQ(in.opponentsInCone[0].unum, 6);
  // The same distance but 60 degrees off the direction: outside the 30 degree cone.
  wm.opponents[0].pos_m = {4.0 * std::cos(60 * kDeg), 4.0 * std::sin(60 * kDeg)};
  const DribbleTrace out = canDribble(wm, 0.0, p);
  EXPECT_TRUE(out.ok) << refusalName(out.refusal);
  EXPECT_TRUE(out.opponentsInCone.empty());
  EXPECT_EQ(out.nearestAfterT1, wm.self);
  EXPECT_GT(out.predictedBall_m.x(), 0.5);  // the push rolls on before it is controllable
}

TEST(CanDribble, RefusesWhenAnOpponentWinsTheRaceToTheDribbledBall) {
  WorldModel wm = scenario({-0.3, 0.0}, {0.0, 0.0});
  const AgentParams p;
  const DribbleTrace free = canDribble(wm, 0.0, p);
  ASSERT_TRUE(free.ok);
  // Outside the cone (45 degrees off, 30 allowed) but standing where the ball will stop.
  addOpponent(wm, 8, free.predictedBall_m + Eigen::Vector2d(0.0, 0.3));
  const DribbleTrace lost = canDribble(wm, 0.0, p);
  EXPECT_TRUE(lost.opponentsInCone.empty() || lost.refusal == Refusal::OpponentInCone);
  EXPECT_FALSE(lost.ok);
}

TEST(FindOpponentToMark, PicksTheUnmarkedOpponentInTheArea) {
  WorldModel wm = scenario({-9.0, 0.0}, {0.0, 3.0});
  addOpponent(wm, 9, {-8.0, 2.0});    // in the area, free
  addOpponent(wm, 7, {-6.0, -1.0});   // in the area, more dangerous, but a teammate is on him
  addOpponent(wm, 10, {-11.5, 0.0});  // the most dangerous, but outside our area
  addTeammate(wm, 4, {-6.3, -1.2});
  const FieldRect area{{-10.0, -5.0}, {-2.0, 5.0}};
  const AgentParams p;
  const MarkTrace m = findOpponentToMark(wm, area, MarkMode::Player, p);
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.opponent.unum, 9);
  ASSERT_EQ(m.candidates.size(), 2u);
  EXPECT_TRUE(m.candidates[1].alreadyMarked);
  // Mark player: MarkSecureDistance from him towards the ball.
  EXPECT_NEAR((m.markPoint_m - Eigen::Vector2d(-8.0, 2.0)).norm(), p.mark.markSecureDistance_m,
              1e-9);
  EXPECT_GT(m.markPoint_m.x(), -8.0);
  // Mark ball: towards our goal instead.
  const MarkTrace mb = findOpponentToMark(wm, area, MarkMode::Ball, p);
  EXPECT_LT(mb.markPoint_m.x(), -8.0);
  // A teammate's say that he marks 9 leaves nobody.
  wm.markedBy[5] = 9;
  addTeammate(wm, 5, {0.0, 0.0});
  EXPECT_EQ(findOpponentToMark(wm, area, MarkMode::Player, p).refusal, Refusal::NoCandidate);
}

// ---- The exact prunes against the unpruned scans ----

// A world with the ball in their half, a keeper (unum 1) and ten field opponents, some of them
// on the ball's lines to the goal and to the teammates, everybody moving.
WorldModel seededWorld(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  const Eigen::Vector2d ball{in(-6.0, 12.0), in(-7.0, 7.0)};
  WorldModel wm = scenario(ball + Eigen::Vector2d(in(-1.0, 0.0), in(-0.5, 0.5)), ball);
  addOpponent(wm, 1, {in(12.5, 14.8), in(-1.5, 1.5)});
  for (int k = 2; k <= 11; ++k) {
    const Eigen::Vector2d aim = u(rng) < 0.5 ? Eigen::Vector2d(15.0, in(-1.0, 1.0))
                                             : Eigen::Vector2d(in(-12.0, 14.0), in(-9.0, 9.0));
    const double along = in(0.05, 0.9);
    addOpponent(wm, k, ball + along * (aim - ball) + Eigen::Vector2d(in(-0.6, 0.6), in(-0.6, 0.6)));
  }
  for (int k = 2; k <= 8; ++k) {
    addTeammate(wm, k, ball + Eigen::Vector2d(in(-14.0, 14.0), in(-14.0, 14.0)));
  }
  for (auto& o : wm.opponents) o.vel_mps = {in(-1.0, 1.0), in(-1.0, 1.0)};
  return wm;
}

TEST(DecidePrunes, BlockVisitFindsTheForwardScansLeastMargin) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> level(0, 12), len(1, 70);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    const int n = len(rng);
    // Coarse margins, so that ties (the lowest index wins) are common; bounds at or below them.
    std::vector<std::optional<double>> margin(static_cast<std::size_t>(n));
    std::vector<double> bound(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      if (u(rng) > 0.1) margin[static_cast<std::size_t>(i)] = 0.25 * level(rng) - 1.0;
      const double m = margin[static_cast<std::size_t>(i)].value_or(2.0);
      bound[static_cast<std::size_t>(i)] = u(rng) < 0.4 ? m : m - 0.25 * level(rng);
    }
    const double start = trial % 3 == 0 ? std::numeric_limits<double>::infinity() : 0.5;
    LeastMargin scan{start};
    for (int i = 0; i < n; ++i) {
      const auto& m = margin[static_cast<std::size_t>(i)];
      if (m && *m < scan.value) scan = {*m, i};
    }
    LeastMargin least{start};
    BoundScratch scratch;
    visitBlocksByBound(
        n, least,
        [&](int first, int last) {
          double b = bound[static_cast<std::size_t>(first)];
          for (int i = first; i <= last; ++i) b = std::min(b, bound[static_cast<std::size_t>(i)]);
          return u(rng) < 0.5 ? b : b - 0.25;
        },
        [](int, int) {},
        [&](int i) { return std::optional<double>(bound[static_cast<std::size_t>(i)]); },
        [&](int i) {
          const auto& m = margin[static_cast<std::size_t>(i)];
          if (m && least.improves(*m, i)) least = {*m, i};
        },
        scratch.blocks, scratch.points);
    ASSERT_EQ(least.value, scan.value) << "trial " << trial;
    ASSERT_EQ(least.index, scan.index) << "trial " << trial;
  }
}

TEST(DecidePrunes, SegmentBoundIsBelowEveryPointOfTheSegment) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> c(-10.0, 10.0), v(-1.2, 1.2), f(0.0, 1.0);
  const AgentParams p;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector2d from{c(rng), c(rng)}, vel{v(rng), v(rng)}, a{c(rng), c(rng)};
    const Eigen::Vector2d b = a + Eigen::Vector2d(c(rng), c(rng)) * f(rng);
    const double reach = 0.35 + f(rng);
    const double seg = playerTimeLowerBoundToSegment(from, vel, a, b, reach, p.body);
    const double len = (b - a).norm();
    const Eigen::Vector2d dir = len > 0 ? Eigen::Vector2d((b - a) / len) : Eigen::Vector2d::UnitX();
    for (int i = 0; i <= 8; ++i) {
      const Eigen::Vector2d at = a + (len * i / 8) * dir;  // as the makers place their points
      ASSERT_LE(seg, playerTimeLowerBound(from, vel, at, reach, p.body)) << k;
      ASSERT_LE(seg, playerTimeTo(from, vel, at, reach, p.body)) << k;
    }
  }
}

// Every opponent of every pass candidate against a forward scan of every path point with the
// exact drive time; t2 and the receiver's margin against the least over every opponent.
TEST(DecidePrunes, PassOpponentChecksEqualTheUnprunedScan) {
  std::mt19937_64 rng(21);
  const AgentParams p;
  int checked = 0, intercepted = 0;
  for (int w = 0; w < 120; ++w) {
    const WorldModel wm = seededWorld(rng);
    const PassTrace pass = evaluatePasses(
        wm,
        [](const PlayerBelief& m) {
          return PassRequest{static_cast<PassType>(m.id.unum % 3), 0.02 * (m.id.unum % 4)};
        },
        p);
    for (const auto& c : pass.candidates) {
      if (!c.shot.ok) continue;
      const PassTypeParams& type = p.pass.of(c.type);
      double t2 = std::numeric_limits<double>::infinity(), nearest = t2;
      for (const auto& o : wm.opponents) {
        t2 = std::min(
            t2, playerTimeTo(o.pos_m, o.vel_mps, wm.ballPos(), p.players.opponentReach_m, p.body));
        nearest = std::min(nearest, playerTimeTo(o.pos_m, o.vel_mps, c.target_m,
                                                 p.players.opponentReach_m + type.E1_m, p.body));
      }
      ASSERT_EQ(c.t2_s, t2);
      const Eigen::Vector2d from = wm.ballPos(), d = c.target_m - from;
      const BallState launch =
          launchedBall(from, std::atan2(d.y(), d.x()), c.shot.elevation_rad, c.shot.power, p);
      const ball::Trajectory ball(launch, p.ballModel);
      const double len = d.norm();
      const int n = std::max(1, static_cast<int>(std::ceil(len / p.pass.pathStep_m)));
      ASSERT_EQ(c.opponents.size(), wm.opponents.size());
      for (std::size_t j = 0; j < wm.opponents.size(); ++j) {
        const PlayerBelief& o = wm.opponents[j];
        double least = std::numeric_limits<double>::infinity(), t = 0.0, t1 = 0.0, lastBall = 0.0;
        Eigen::Vector2d at = Eigen::Vector2d::Zero();
        for (int i = 1; i <= n; ++i) {
          const double s = len * i / n;
          const auto tb = ball.timeToCover(s);
          if (!tb) break;
          const double ballTime = c.t1_s + p.body.kickDelay_s + *tb + type.E2_s;
          lastBall = ballTime;
          if (ball.at(*tb).pos_m.z() > p.players.maxInterceptHeight_m) continue;
          const Eigen::Vector2d pt = from + s * (d / len);
          const double reach =
              p.players.opponentReach_m + type.E1_m + s * std::tan(c.maxPassError_rad);
          const double ti =
              p.players.reaction_s + playerTimeTo(o.pos_m, o.vel_mps, pt, reach, p.body);
          if (ti - ballTime < least) least = ti - ballTime, t = ti, t1 = ballTime, at = pt;
        }
        ASSERT_EQ(c.opponents[j].t_s, t);
        ASSERT_EQ(c.opponents[j].t1_s, t1);
        ASSERT_EQ(c.opponents[j].p_m, at);
        ASSERT_EQ(c.opponents[j].intercepts, least <= 0.0);
        intercepted += least <= 0.0;
        ++checked;
        ASSERT_EQ(c.ballTime_s, lastBall - c.t1_s);
        ASSERT_EQ(c.receiverMargin_s, nearest + p.players.reaction_s - (c.t1_s + c.ballTime_s));
      }
    }
  }
  EXPECT_GT(checked, 1000);  // the scenes hold many checks of both verdicts
  EXPECT_GT(intercepted, 100);
  EXPECT_LT(intercepted, checked);
}

// The goalie timing of every shot target against a forward scan of every path point.
TEST(DecidePrunes, GoalieTimingEqualsTheUnprunedScan) {
  std::mt19937_64 rng(33);
  const AgentParams p;
  int timed = 0;
  for (int w = 0; w < 120; ++w) {
    const WorldModel wm = seededWorld(rng);
    const PlayerBelief& g = *wm.opponentGoalie();
    const ShootTrace shot = shootToGoal(wm, p);
    for (const auto& t : shot.targets) {
      if (t.goalie.unum != 1) continue;
      const Eigen::Vector2d from = wm.ballPos(), d = t.shot.target_m - from;
      const ball::Trajectory path(launchedBall(from, std::atan2(d.y(), d.x()), t.shot.elevation_rad,
                                               p.body.maxKickForce, p),
                                  p.ballModel);
      const double dist = t.shot.distance_m;
      const auto tb = path.timeToCover(dist);
      ASSERT_TRUE(tb);
      double dt = kNoGoalieTime_s - (*tb + p.body.kickDelay_s + t.Tr_s);
      double tg = kNoGoalieTime_s, tbAt = *tb + p.body.kickDelay_s;
      const int steps = std::max(1, static_cast<int>(std::ceil(dist / 0.25)));
      for (int i = 1; i <= steps; ++i) {
        const double s = dist * i / steps;
        const auto tbi = path.timeToCover(s);
        if (!tbi) continue;
        const Eigen::Vector2d xy = from + s * d.normalized();
        const double z = path.at(*tbi).pos_m.z();
        // The keeper's reach of a ball at height z (shoot_to_goal.cpp goalieReachAt).
        const bool inArea = wm.field.halfLength() - xy.x() <= p.body.catchAreaDepth_m &&
                            std::abs(xy.y()) <= p.body.catchAreaHalfWidth_m;
        if (!inArea && z > p.players.maxInterceptHeight_m) continue;
        const double r = inArea ? p.players.goalieReach_m : p.players.opponentReach_m;
        const double dz = z - p.body.radius_m;
        if (std::abs(dz) >= r) continue;
        const double ti = p.players.reaction_s +
                          playerTimeTo(g.pos_m, g.vel_mps, xy, std::sqrt(r * r - dz * dz), p.body);
        const double dti = ti - (*tbi + p.body.kickDelay_s + t.Tr_s);
        if (dti < dt) dt = dti, tg = ti, tbAt = *tbi + p.body.kickDelay_s;
      }
      ASSERT_EQ(t.dt_s, dt);
      ASSERT_EQ(t.Tg_s, tg);
      ASSERT_EQ(t.Tb_s, tbAt);
      ++timed;
    }
  }
  EXPECT_GT(timed, 2000);
}

// Full-power shots (the ground targets of shoot to goal) against every elevation's own ball.
TEST(DecidePrunes, FullPowerShotEqualsEveryElevationsOwnBall) {
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> y(-0.9, 0.9);
  const AgentParams p;
  int lofted = 0;
  for (int w = 0; w < 300; ++w) {
    const WorldModel wm = seededWorld(rng);
    const Eigen::Vector2d target{wm.field.halfLength(), y(rng)};
    const auto got = canShootToPosition(wm, {target, p.shoot.shotArrivalSpeed_mps, true}, p);
    // The former loop: the first elevation whose full-power ball is above every opponent on
    // the line (within his reach of it) where it passes him.
    const Eigen::Vector2d from = wm.ballPos(), d = target - from;
    const double len = d.norm();
    std::optional<double> first;
    for (double e = 0.0; e <= p.body.maxKickDegree_rad + 1e-9; e += 5.0 * kDeg) {
      const ball::Trajectory ball(
          launchedBall(from, std::atan2(d.y(), d.x()), e, p.body.maxKickForce, p), p.ballModel);
      bool clears = true;
      for (const auto& o : wm.opponents) {
        const Eigen::Vector2d r = o.pos_m - from;
        const double along = r.dot(d / len);
        if (along <= 0.0 || along >= len) continue;
        if (std::abs(d.x() / len * r.y() - d.y() / len * r.x()) > p.players.opponentReach_m)
          continue;
        const auto t = ball.timeToCover(along);
        if (!t) break;
        if (ball.at(*t).pos_m.z() <= p.players.maxInterceptHeight_m) clears = false;
        if (!clears) break;
      }
      if (clears) {
        first = e;
        break;
      }
    }
    ASSERT_EQ(got.refusal == Refusal::TooSteep, !first) << w;
    if (!first) continue;
    ASSERT_EQ(got.minElevation_rad, *first) << w;
    lofted += *first > 0.0;
  }
  EXPECT_GT(lofted, 30);
}

}  // namespace
}  // namespace scorpius::agent
