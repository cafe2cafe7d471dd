// Skills on constructed world states: the CABSL state machine of KickTo, the pan-tilt search,
// the say slots and the effector text they turn into.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agent/decide/time_models.h"
#include "agent/skills/ball_skills.h"
#include "agent/skills/basic_skills.h"
#include "agent/skills/find_ball_skill.h"
#include "agent/skills/intercept.h"
#include "agent/skills/kick_to_skill.h"
#include "agent/skills/say_skill.h"
#include "agent/world/say_codec.h"
#include "protocol/agent_effectors.h"
#include "soccer/ball_model.h"
#include "tests/agent_world/scenario_world.h"

namespace scorpius::agent {
namespace {

std::string wire(const Action& a) {
  return protocol::writeEffectors(toEffectors(a, true));
}

TEST(KickToSkill, OnTheWrongSideItWalksRoundTheBallFirst) {
  WorldModel wm = scenario({1.0, 0.0}, {0.0, 0.0});  // in front of the ball, target at +x
  wm.me.z_m = 0.22;
  const AgentParams p;
  KickToSkill s{"Shoot"};
  Action a;
  std::vector<SkillTrace> path;
  s.run(wm, {{15.0, 0.0}, 100.0, 0.0}, p, a, path);
  EXPECT_EQ(s.state(), KickToSkill::State::GoAround);
  ASSERT_TRUE(a.drive.has_value());
  EXPECT_FALSE(a.kick.has_value());  // never kick backwards
  // The waypoint lies on the circle round the ball, to the side, not through it.
  EXPECT_GT(std::abs(a.drive->y()), std::abs(a.drive->x()) * 0.3);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0].skill, "Shoot");
  EXPECT_EQ(path[0].state, "GoAround");
}

TEST(KickToSkill, BehindTheBallAndAlignedItKicksForward) {
  const AgentParams p;
  WorldModel wm = scenario({-p.shoot.behindDistance_m, 0.0}, {0.0, 0.0});
  wm.me.z_m = 0.22;
  KickToSkill s;
  Action a;
  std::vector<SkillTrace> path;
  s.run(wm, {{15.0, 0.0}, 100.0, 0.0}, p, a, path);
  EXPECT_EQ(s.state(), KickToSkill::State::WaitKick);
  ASSERT_TRUE(a.kick.has_value());
  EXPECT_EQ(a.kick->power, 100.0);
  EXPECT_EQ(wire(a), "(drive 0 0 0)(kick 0 100)(syn)");
  for (int i = 0; i < 4; ++i) {
    Action next;
    s.run(wm, {{15.0, 0.0}, 100.0, 0.0}, p, next, path);
    EXPECT_FALSE(next.kick.has_value());
  }
  EXPECT_EQ(s.state(), KickToSkill::State::Done);
}

// 4 degrees off the kick line, 0.24 m from the ball: a shot whose order allows 5 degrees (the
// room to the posts) kicks at once; with the least tolerance (1.5 degrees) it walks in.
TEST(KickToSkill, KicksAsSoonAsTheBearingIsInsideTheOrdersTolerance) {
  const AgentParams p;
  const double off = 4.0 * std::numbers::pi / 180.0;
  const double d = p.shoot.behindDistance_m;
  WorldModel wm = scenario({-d * std::cos(off), d * std::sin(off)}, {0.0, 0.0});
  wm.me.z_m = 0.22;
  const double wide = 5.0 * std::numbers::pi / 180.0;
  KickToSkill loose;
  Action a;
  std::vector<SkillTrace> path;
  loose.run(wm, {{15.0, 0.0}, 100.0, 0.0, wide}, p, a, path);
  EXPECT_EQ(loose.state(), KickToSkill::State::WaitKick);
  EXPECT_TRUE(a.kick.has_value());
  KickToSkill tight;
  Action b;
  tight.run(wm, {{15.0, 0.0}, 100.0, 0.0, 0.0}, p, b, path);
  EXPECT_EQ(tight.state(), KickToSkill::State::GoBehind);
  EXPECT_FALSE(b.kick.has_value());
  ASSERT_TRUE(b.drive.has_value());
  // It steers back onto the line (towards -y) while moving in (+x), without stopping.
  EXPECT_LT(b.drive->y(), 0.0);
  EXPECT_GT(b.drive->x(), 0.0);
}

TEST(KickToSkill, ShotToleranceIsTheRoomToTheNearerPost) {
  const AgentParams p;
  WorldModel wm = scenario({9.5, 0.0}, {10.0, 0.0});
  ShootTrace shot;
  shot.ok = true;
  shot.chosen = 0;
  ShootTargetTrace t;
  t.shot.target_m = {wm.field.halfLength(), 0.5};
  shot.targets.push_back(t);
  const auto o = shootOrder(wm, shot, p);
  ASSERT_TRUE(o.has_value());
  // 2.1 m goal: 1.05 - 0.042 - 0.5 = 0.508 m of room over the distance; 60 % of that angle.
  ASSERT_DOUBLE_EQ(wm.field.goalWidth_m, 2.1);
  const double dist = std::hypot(wm.field.halfLength() - 10.0, 0.5);
  EXPECT_NEAR(o->tolerance_rad, 0.6 * std::atan2(0.508, dist), 1e-9);
  EXPECT_GT(kickTolerance(*o, p), p.shoot.alignTolerance_rad);
}

// A ball rolling across in front of us is met on its path, where we get no later than it; one
// rolling away faster than we run is not, so the fallback (its slow point) is returned.
TEST(Intercept, MeetsTheRollingBallOnItsPredictedPath) {
  const AgentParams p;
  WorldModel wm = scenario({0.0, 3.0}, {-4.0, 0.0});
  wm.ball.state.vel_mps = {4.0, 0.0, 0.0};
  const Interception i = interceptBall(wm, p, {99.0, 99.0});
  ASSERT_TRUE(i.reachable);
  EXPECT_NEAR(i.point_m.y(), 0.0, 1e-6);
  EXPECT_GT(i.point_m.x(), -4.0);
  EXPECT_GT(i.time_s, 0.0);
  const BallState at = ball::predict(wm.ball.state, i.time_s, p.ballModel);
  EXPECT_NEAR((at.pos_m.head<2>() - i.point_m).norm(), 0.0, 1e-9);
  EXPECT_LE((i.point_m - wm.me.pos_m).norm() - p.body.kickReach_m,
            travelDistance(i.time_s, p.body) + 1e-9);

  WorldModel away = scenario({-6.0, 0.0}, {0.0, 0.0});
  away.ball.state.vel_mps = {12.0, 0.0, 0.0};
  const Interception j = interceptBall(away, p, {99.0, 99.0}, 1.0);
  EXPECT_FALSE(j.reachable);
  EXPECT_EQ(j.point_m, Eigen::Vector2d(99.0, 99.0));
}

TEST(FindBall, TracksTheBallAndSearchesTowardsWhereItWasLastSeen) {
  WorldModel wm = scenario({0.0, 0.0}, {0.0, 3.0});  // ball at +90 deg
  wm.serverTime_s = 10.0;
  wm.ball.lastSeen_s = 10.0;
  const AgentParams p;
  Action a;
  std::vector<SkillTrace> path;
  EXPECT_EQ(findBall(wm, p, a, path), FindBallState::Track);
  EXPECT_NEAR(a.panTilt_rad->x(), std::numbers::pi / 2, 1e-9);
  wm.serverTime_s = 12.0;  // not seen for 2 s, last seen to our right this time
  wm.ball.state.pos_m.y() = -3.0;
  Action b;
  EXPECT_EQ(findBall(wm, p, b, path), FindBallState::Search);
  EXPECT_NEAR(b.panTilt_rad->x(), -p.body.maxPanAngle_rad, 1e-12);  // paper: MaxPanAngle
  EXPECT_EQ(wire(b), "(pantilt -90 0)(syn)");
}

TEST(SaySkill, SpeaksInItsSlotAndTheGoalieAlertsAboutOpponentsNearOurGoal) {
  WorldModel wm = scenario({-14.0, 0.0}, {-8.0, 1.0});
  wm.self.unum = 1;
  wm.serverTime_s = 20.0;
  wm.ball.lastSeen_s = 20.0;
  addOpponent(wm, 9, {-11.0, 2.0});
  wm.opponents[0].lastSeen_s = 20.0;
  const AgentParams p;
  wm.cycle = 11 * 5 + 1;  // not unum 1's slot
  EXPECT_FALSE(chooseSay(wm, 0, p).has_value());
  wm.cycle = 11 * 5;
  const auto alert = chooseSay(wm, 0, p);
  ASSERT_TRUE(alert.has_value());
  const auto decoded = decodeSay(*alert, wm.gameTime_s);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->kind, SayMessage::Kind::Opponents);
  ASSERT_EQ(decoded->opponents.size(), 1u);
  EXPECT_EQ(decoded->opponents[0].unum, 9);
}

TEST(BasicSkills, CatchOnlyForTheGoalieWithTheBallInHisArea) {
  WorldModel wm = scenario({-14.0, 0.0}, {-13.3, 0.2});
  wm.me.z_m = 0.22;
  const AgentParams p;
  wm.self.unum = 1;
  EXPECT_TRUE(canCatch(wm, p));
  wm.self.unum = 4;
  EXPECT_FALSE(canCatch(wm, p));
  wm.self.unum = 1;
  wm.ball.state.pos_m.x() = -12.0;  // out of reach and out of the 1.8 m area
  EXPECT_FALSE(canCatch(wm, p));
  Action a;
  catchBall(a, wm);
  beam(a, wm, {-14.0, 0.0}, 0.0);  // PlayOn: the server would refuse a beam
  EXPECT_EQ(wire(a), "(catch)(syn)");
}

TEST(BallSkills, ClearsAwayFromTheOpponents) {
  WorldModel wm = scenario({-10.3, 0.0}, {-10.0, 0.0});
  addOpponent(wm, 9, {-7.0, 0.2});    // straight ahead
  addOpponent(wm, 10, {-8.0, -3.0});  // ahead to the right
  const KickToOrder o = clearOrder(wm, AgentParams{});
  EXPECT_GT(o.target_m.y() - wm.ballPos().y(), 1.0);  // to the left, where there is room
  EXPECT_GT(o.target_m.x(), wm.ballPos().x());        // and forwards
}

}  // namespace
}  // namespace scorpius::agent
