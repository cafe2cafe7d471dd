// Referee scenarios (simspark-protocols.md section 6): each play mode reached by a scripted
// scenario and left correctly.

#include "sim/referee.h"
#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

using protocol::KickCommand;
using testing::paramsWith;
using testing::placeAgent;
using testing::playOn;
using testing::stepIdle;
using testing::stepWith;

bool hasEvent(const StepEvents& ev, EventKind kind) {
  for (const auto& e : ev.events) {
    if (e.kind == kind) return true;
  }
  return false;
}

TEST(Referee, AutomaticKickOffThenFirstTouchGivesPlayOn) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  const AgentSlot a = placeAgent(p, s, Side::Left, 9, -0.25, 0);
  int cycles = 0;
  while (s.referee.playMode == PlayMode::BeforeKickOff && cycles < 500) {
    stepIdle(p, s);
    ++cycles;
  }
  EXPECT_EQ(s.referee.playMode, PlayMode::KickOffLeft);
  EXPECT_NEAR(cycles * p.world.cycle_s, p.profile.referee.kickOffWait_s, 0.021);
  EXPECT_EQ(s.referee.gameCycles, 0);  // frozen before the kick-off
  stepWith(p, s, a, KickCommand{0, 10});
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
  EXPECT_EQ(s.referee.lastTouch, a);
}

TEST(Referee, StockProfileWaitsForAMonitorKickOff) {
  const SimParams p = paramsWith("rcssserver3d-0.7.3-sphere");
  SimState s = makeSimState(p, 1);
  placeAgent(p, s, Side::Left, 9, -3, 0);
  for (int i = 0; i < 2000; ++i) stepIdle(p, s);  // 40 s
  EXPECT_EQ(s.referee.playMode, PlayMode::BeforeKickOff);
  EXPECT_EQ(s.ball.pos_m.head<2>().norm(), 0.0);  // held at the centre
}

TEST(Referee, GoalCountsOnlyWhenTheWholeBallIsOverTheLine) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  playOn(s);
  const double line = p.field.halfLength();
  placeBall(p, s, {line + p.ball.radius_m - 0.005, 0.3, p.ball.radius_m});
  stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
  placeBall(p, s, {line + p.ball.radius_m + 0.01, 0.3, p.ball.radius_m}, {0.5, 0, 0});
  const auto ev = stepIdle(p, s);
  EXPECT_TRUE(hasEvent(ev, EventKind::Goal));
  EXPECT_EQ(s.referee.playMode, PlayMode::GoalLeft);
  EXPECT_EQ(s.referee.scoreLeft, 1);
  // Goal pause of 3 s, then the other team kicks off from the centre.
  int cycles = 0;
  while (s.referee.playMode == PlayMode::GoalLeft && cycles < 1000) {
    stepIdle(p, s);
    ++cycles;
  }
  EXPECT_EQ(s.referee.playMode, PlayMode::KickOffRight);
  EXPECT_NEAR(cycles * p.world.cycle_s, p.rules.goalPause_s, 0.021);
  EXPECT_LT(s.ball.pos_m.head<2>().norm(), 1e-6);
}

TEST(Referee, KickedBallRollsIntoTheGoal) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 2);
  playOn(s);
  // The right team attacks the goal at -x; a kick goes along agent -> ball, so the shooter
  // stands on the +x side of the ball.
  const AgentSlot a = placeAgent(p, s, Side::Right, 9, -9.78, 0);
  placeBall(p, s, {-10, 0, p.ball.radius_m});
  stepWith(p, s, a, KickCommand{0, 100});
  for (int i = 0; i < 200 && s.referee.playMode == PlayMode::PlayOn; ++i) stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::GoalRight);
  EXPECT_EQ(s.referee.scoreRight, 1);
}

TEST(Referee, SideLineGivesKickInToTheOtherTeamAndOpponentsKeepAway) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  playOn(s);
  const AgentSlot l = placeAgent(p, s, Side::Left, 5, 2.0, 9.0);
  const AgentSlot r = placeAgent(p, s, Side::Right, 6, 4.5, 8.5);
  s.referee.lastTouch = l;
  s.referee.lastTouchSide = Side::Left;
  placeBall(p, s, {4.0, 10.1, p.ball.radius_m}, {0, 1, 0});
  const auto ev = stepIdle(p, s);
  EXPECT_TRUE(hasEvent(ev, EventKind::BallOut));
  EXPECT_EQ(s.referee.playMode, PlayMode::KickInRight);
  EXPECT_NEAR(s.ball.pos_m.y(), p.field.halfWidth(), 1e-6);
  stepIdle(p, s);
  const double gap = (s.agents[l].pos_m.head<2>() - s.ball.pos_m.head<2>()).norm();
  EXPECT_GE(gap, p.rules.freeKickDistance_m);  // the left player was moved away
  // The right player takes it after the pause.
  for (int i = 0; i < 60; ++i) stepIdle(p, s);
  s.agents[r].pos_m = {s.ball.pos_m.x(), s.ball.pos_m.y() - 0.25, p.agent.radius_m};
  stepWith(p, s, r, KickCommand{0, 20});
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
}

TEST(Referee, GoalLineGivesCornerOrGoalKick) {
  const SimParams p = paramsWith("embedded");
  EXPECT_EQ(restartAfterOut(p, {15.3, 4, 0.04}, Side::Right), PlayMode::CornerKickLeft);
  EXPECT_EQ(restartAfterOut(p, {15.3, 4, 0.04}, Side::Left), PlayMode::GoalKickRight);
  EXPECT_EQ(restartAfterOut(p, {-15.3, -4, 0.04}, Side::Left), PlayMode::CornerKickRight);
  EXPECT_EQ(restartAfterOut(p, {-15.3, -4, 0.04}, Side::Right), PlayMode::GoalKickLeft);
  EXPECT_EQ(restartAfterOut(p, {3, -10.2, 0.04}, Side::Right), PlayMode::KickInLeft);
  SimState s = makeSimState(p, 1);
  playOn(s);
  const AgentSlot d = placeAgent(p, s, Side::Right, 2, 12, 3);
  s.referee.lastTouch = d;
  s.referee.lastTouchSide = Side::Right;
  placeBall(p, s, {15.1, 4, p.ball.radius_m}, {1, 0, 0});
  stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::CornerKickLeft);
  EXPECT_NEAR(s.ball.pos_m.x(), 15, 1e-6);
  EXPECT_NEAR(s.ball.pos_m.y(), 10, 1e-6);
  // Nobody takes it: the ball is dropped after RuleDropBallTime.
  for (int i = 0; i < 760; ++i) stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
}

TEST(Referee, HalfTimeThenGameOver) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  placeAgent(p, s, Side::Left, 1, -14, 0);
  playOn(s);
  s.referee.gameCycles = 15000 - 2;  // 299.96 s
  stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
  stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::BeforeKickOff);
  EXPECT_EQ(s.referee.half, 2);
  EXPECT_DOUBLE_EQ(gameTime_s(p, s), 300.0);
  for (int i = 0; i < 200 && s.referee.playMode == PlayMode::BeforeKickOff; ++i) stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::KickOffRight);  // the left team kicked off first
  playOn(s);
  s.referee.gameCycles = 30000 - 1;
  stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::GameOver);
  stepIdle(p, s);
  EXPECT_DOUBLE_EQ(gameTime_s(p, s), 600.0);
}

TEST(Referee, KickOffKeepsOpponentsOutOfTheCircleAndEveryoneInOwnHalf) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  const AgentSlot r = placeAgent(p, s, Side::Right, 3, 1.0, 0.5);
  const AgentSlot l = placeAgent(p, s, Side::Left, 3, 4.0, 3.0);
  std::vector<SimEvent> events;
  setPlayMode(p, s, PlayMode::KickOffLeft, events);
  stepIdle(p, s);
  EXPECT_GE(s.agents[r].pos_m.head<2>().norm(), p.field.centreCircleRadius_m);
  EXPECT_LE(s.agents[l].pos_m.x(), 0.0);
}

TEST(Referee, BallPinnedByBothTeamsIsFreed) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  playOn(s);
  const AgentSlot l = placeAgent(p, s, Side::Left, 2, -0.27, 0);
  const AgentSlot r = placeAgent(p, s, Side::Right, 2, 0.27, 0);
  placeBall(p, s, {0, 0, p.ball.radius_m});
  const std::vector<AgentCommand> push = {{l, {protocol::DriveCommand{100, 0, 0}}},
                                          {r, {protocol::DriveCommand{100, 0, 0}}}};
  step(p, s, push);  // both push towards the ball (the right team's +x is world -x)
  double farthest = 0;
  for (int i = 0; i < 400; ++i) {
    stepIdle(p, s);
    farthest = std::max(farthest, (s.agents[l].pos_m - s.ball.pos_m).head<2>().norm());
    if (i == 200) {
      EXPECT_LT(farthest, 0.4);  // pinned, nobody moved yet
    }
  }
  EXPECT_GT(farthest, p.rules.stuckClear_m - 0.05);
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace scorpius::sim
