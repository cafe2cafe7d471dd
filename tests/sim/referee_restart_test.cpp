// Indirect restarts (simspark-protocols.md section 6.2): the kick-off taker touching the ball
// again before anyone else gives the other side a free kick; the free kick is reached, kept
// (opponents at FreeKickDistance), taken and left to PlayOn; a goal straight from a kick-off or
// free kick does not count (PunishIndirectKickGoal) and becomes a goal kick.

#include "sim/referee.h"
#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

using protocol::DriveCommand;
using protocol::KickCommand;
using testing::paramsWith;
using testing::placeAgent;
using testing::stepIdle;
using testing::stepWith;

const SimEvent* findEvent(const StepEvents& ev, EventKind kind) {
  for (const auto& e : ev.events) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

// Steps until `kind` happens (at most `cycles`), driving `slot` with `drive` each cycle.
std::optional<SimEvent> driveUntil(const SimParams& p, SimState& s, AgentSlot slot,
                                   const DriveCommand& drive, EventKind kind, int cycles) {
  for (int i = 0; i < cycles; ++i) {
    const auto ev = stepWith(p, s, slot, drive);
    if (const SimEvent* e = findEvent(ev, kind)) return *e;
  }
  return std::nullopt;
}

TEST(IndirectRestart, KickOffDoubleTouchGivesAFreeKickThatIsKeptTakenAndLeft) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 3);
  const AgentSlot kicker = placeAgent(p, s, Side::Left, 9, -0.26, 0);
  const AgentSlot opp = placeAgent(p, s, Side::Right, 4, 5, 3);
  std::vector<SimEvent> events;
  setPlayMode(p, s, PlayMode::KickOffLeft, events);
  stepWith(p, s, kicker, KickCommand{0, 8});  // about 1.3 m/s along +x
  ASSERT_EQ(s.referee.playMode, PlayMode::PlayOn);
  ASSERT_EQ(s.referee.indirectKicker, kicker);
  // The kicker chases its own ball and touches it again.
  const auto foul = driveUntil(p, s, kicker, {100, 0, 0}, EventKind::DoubleTouch, 200);
  ASSERT_TRUE(foul.has_value());
  EXPECT_EQ(foul->side, Side::Left);
  EXPECT_EQ(foul->agent, kicker);
  EXPECT_EQ(s.referee.playMode, PlayMode::FreeKickRight);
  EXPECT_EQ(s.ball.vel_mps.norm(), 0.0);  // placed at rest where the foul happened
  const Eigen::Vector3d spot = s.ball.pos_m;
  EXPECT_GT(spot.x(), 0.5);
  // Kept: the offending team is moved out of FreeKickDistance; the ball stays put.
  stepWith(p, s, kicker, DriveCommand{0, 0, 0});
  EXPECT_GE((s.agents[kicker].pos_m - spot).head<2>().norm(), p.rules.freeKickDistance_m);
  EXPECT_EQ(s.referee.playMode, PlayMode::FreeKickRight);
  // Taken by the right team after the pause, then PlayOn with the new kicker remembered.
  s.agents[opp].pos_m = spot + Eigen::Vector3d(0.5, 0, p.agent.radius_m - p.ball.radius_m);
  for (int i = 0; i < 60; ++i) stepIdle(p, s);
  EXPECT_EQ(s.referee.playMode, PlayMode::FreeKickRight);  // nobody took it yet
  EXPECT_LT((s.ball.pos_m - spot).norm(), 1e-3);           // the ball waits on its spot
  const auto taken = driveUntil(p, s, opp, {100, 0, 0}, EventKind::PlayModeChange, 100);
  ASSERT_TRUE(taken.has_value()) << "mode " << static_cast<int>(s.referee.playMode) << " opp "
                                 << s.agents[opp].pos_m.transpose() << " ball "
                                 << s.ball.pos_m.transpose() << " spot " << spot.transpose();
  EXPECT_EQ(taken->mode, PlayMode::PlayOn);
  EXPECT_EQ(s.referee.indirectKicker, opp);
}

TEST(IndirectRestart, AnotherPlayersTouchEndsTheRule) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 4);
  const AgentSlot kicker = placeAgent(p, s, Side::Left, 9, -0.26, 0);
  const AgentSlot mate = placeAgent(p, s, Side::Left, 7, -3, 2);
  std::vector<SimEvent> events;
  setPlayMode(p, s, PlayMode::KickOffLeft, events);
  stepWith(p, s, kicker, KickCommand{0, 8});
  for (int i = 0; i < 10; ++i) stepIdle(p, s);
  // The team-mate steps in front of the rolling ball.
  s.agents[mate].pos_m = s.ball.pos_m + Eigen::Vector3d(0.3, 0, p.agent.radius_m - p.ball.radius_m);
  for (int i = 0; i < 20 && s.referee.indirectKicker; ++i) stepIdle(p, s);
  EXPECT_FALSE(s.referee.indirectKicker.has_value());
  s.agents[mate].pos_m = {-3, 5, p.agent.radius_m};
  EXPECT_FALSE(driveUntil(p, s, kicker, {100, 0, 0}, EventKind::DoubleTouch, 150).has_value());
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
}

// A free kick for the left team 2 m before the right goal, shot straight in.
SimState shootFreeKick(const SimParams& p, StepEvents& last) {
  SimState s = makeSimState(p, 5);
  const AgentSlot kicker = placeAgent(p, s, Side::Left, 10, 12.74, 0);
  placeBall(p, s, {13, 0, p.ball.radius_m});
  std::vector<SimEvent> events;
  setPlayMode(p, s, PlayMode::FreeKickLeft, events);
  for (int i = 0; i < 55; ++i) stepIdle(p, s);  // the 1 s pause
  stepWith(p, s, kicker, KickCommand{0, 60});
  for (int i = 0; i < 100 && s.referee.playMode == PlayMode::PlayOn; ++i) last = stepIdle(p, s);
  return s;
}

TEST(IndirectRestart, GoalStraightFromAFreeKickIsAGoalKick) {
  const SimParams p = paramsWith("embedded");
  StepEvents last;
  const SimState s = shootFreeKick(p, last);
  const SimEvent* e = findEvent(last, EventKind::IndirectGoal);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->side, Side::Left);
  EXPECT_EQ(findEvent(last, EventKind::Goal), nullptr);
  EXPECT_EQ(s.referee.scoreLeft, 0);
  EXPECT_EQ(s.referee.playMode, PlayMode::GoalKickRight);
  EXPECT_NEAR(s.ball.pos_m.x(), p.field.halfLength() - p.field.penaltyLength_m, 1e-9);

  // The same shot counts once the rule is switched off: the scenario reaches the goal.
  SimParams off = p;
  off.rules.indirectRestartRules = false;
  const SimState counted = shootFreeKick(off, last);
  EXPECT_EQ(counted.referee.scoreLeft, 1);
  EXPECT_EQ(counted.referee.playMode, PlayMode::GoalLeft);
}

}  // namespace
}  // namespace scorpius::sim
