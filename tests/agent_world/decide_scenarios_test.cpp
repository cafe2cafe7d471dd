// Phase-1 decision makers on constructed world states (paper section III).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agent/decide/can_dribble.h"
#include "agent/decide/can_pass.h"
#include "agent/decide/can_shoot_to_position.h"
#include "agent/decide/find_opponent_to_mark.h"
#include "agent/decide/shoot_to_goal.h"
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

}  // namespace
}  // namespace scorpius::agent
