// Phase 2 action selection (paper Fig. 10) on constructed world states: the real phase-1
// decision makers with the shipped parameters (assets/params/agent.json) decide, and the
// ordered checks must pick the first that applies and record every check they tried.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "agent/decide/phase1.h"
#include "agent/play/action_selection.h"
#include "agent/play/goalie.h"
#include "agent/play/set_play.h"
#include "tests/agent_team/selection_world.h"

namespace scorpius::agent {
namespace {

struct Selected {
  Phase1Result phase1;
  Selection selection;
  std::vector<CheckTrace> checks;
};

// The baseline's lists (attackEnabled false): the full team's attacking checks say
// "switched off" and never apply; attack_play_test.cpp covers them switched on.
Selected select(const WorldModel& wm, bool hasBall, bool nearest = true, bool indirect = false,
                bool theirBall = true) {
  const AgentParams p = shippedParams();
  Phase1Inputs in;
  in.markArea = {{-15, -10}, {15, 10}};
  Selected r;
  r.phase1 = runPhase1(wm, in, p);
  SelectionInputs si{.wm = wm, .phase1 = r.phase1};
  si.hasBall = hasBall;
  si.nearestToBall = nearest;
  si.indirectRestart = indirect;
  si.theirBall = theirBall;
  r.selection = selectAction(si, r.checks);
  return r;
}

std::vector<std::string> names(const std::vector<CheckTrace>& checks) {
  std::vector<std::string> n;
  n.reserve(checks.size());
  for (const auto& c : checks) n.push_back(c.name + (c.applies ? "+" : "-"));
  return n;
}

using Names = std::vector<std::string>;

TEST(ActionSelection, FreeShotIsTakenFirst) {
  // 3.4 m in front of an empty goal: every target beats the (absent) goalie.
  const Selected r = select(onTheBall({11.3, 0.0}, {11.6, 0.0}), true);
  ASSERT_TRUE(r.phase1.shoot.ok);
  EXPECT_EQ(r.selection.action, PlayAction::Shoot);
  EXPECT_EQ(names(r.checks), (Names{"Shoot+"}));
  EXPECT_NE(r.checks[0].reason.find("dt "), std::string::npos) << r.checks[0].reason;
}

// Our kick-off or free kick is indirect (simspark-protocols.md 6.2): even with a free shot the
// taker passes, and without a receiver he clears rather than dribbles (no second touch).
TEST(ActionSelection, AnIndirectRestartIsPassedNeverShotOrDribbled) {
  WorldModel wm = onTheBall({11.3, 0.0}, {11.6, 0.0});
  wm.playMode = PlayMode::FreeKickLeft;
  add(wm.teammates, Side::Left, 10, {11.6, 4.0});
  const Selected r = select(wm, true, true, true);
  ASSERT_TRUE(r.phase1.shoot.ok);  // the shot itself would be free
  EXPECT_EQ(r.selection.action, PlayAction::Pass);
  EXPECT_EQ(names(r.checks), (Names{"Shoot-", "PassToShooter-", "Pass+"}));
  EXPECT_NE(r.checks[0].reason.find("indirect"), std::string::npos) << r.checks[0].reason;

  const Selected alone = select(onTheBall({0.0, 0.0}, {0.3, 0.0}), true, true, true);
  ASSERT_TRUE(alone.phase1.dribble.ok);
  EXPECT_EQ(alone.selection.action, PlayAction::Clear);
  EXPECT_EQ(names(alone.checks),
            (Names{"Shoot-", "PassToShooter-", "Pass-", "ShootAnyway-", "Dribble-", "Clear+"}));
}

TEST(ActionSelection, BlockedShotFallsToAFreePass) {
  // 9.7 m out with their goalie on the line: he reaches every target first (dt <= 0), but a
  // teammate stands free 5 m to the side.
  WorldModel wm = onTheBall({5.0, 0.0}, {5.3, 0.0});
  add(wm.opponents, Side::Right, 1, {14.6, 0.0});
  add(wm.teammates, Side::Left, 10, {5.3, 5.0});
  const Selected r = select(wm, true);
  ASSERT_FALSE(r.phase1.shoot.ok);
  ASSERT_GE(r.phase1.pass.chosen, 0);
  EXPECT_EQ(r.selection.action, PlayAction::Pass);
  EXPECT_EQ(names(r.checks), (Names{"Shoot-", "PassToShooter-", "Pass+"}));
  EXPECT_NE(r.checks[0].reason.find("GoalieFaster"), std::string::npos) << r.checks[0].reason;
}

TEST(ActionSelection, NoShotNoPassDribblesIntoFreeSpace) {
  WorldModel wm = onTheBall({0.0, 0.0}, {0.3, 0.0});
  add(wm.opponents, Side::Right, 1, {14.6, 0.0});
  const Selected r = select(wm, true);
  ASSERT_FALSE(r.phase1.shoot.ok);
  ASSERT_TRUE(r.phase1.dribble.ok);
  EXPECT_EQ(r.selection.action, PlayAction::Dribble);
  EXPECT_EQ(names(r.checks),
            (Names{"Shoot-", "PassToShooter-", "Pass-", "ShootAnyway-", "Dribble+"}));
}

TEST(ActionSelection, HemmedInClears) {
  // Three opponents a metre ahead close the dribble cone; no teammate to pass to.
  WorldModel wm = onTheBall({0.0, 0.0}, {0.3, 0.0});
  add(wm.opponents, Side::Right, 1, {14.6, 0.0});
  add(wm.opponents, Side::Right, 5, {1.3, 0.0});
  add(wm.opponents, Side::Right, 6, {1.2, 0.5});
  add(wm.opponents, Side::Right, 7, {1.2, -0.5});
  const Selected r = select(wm, true);
  EXPECT_EQ(r.phase1.dribble.refusal, Refusal::OpponentInCone);
  EXPECT_EQ(r.selection.action, PlayAction::Clear);
  EXPECT_EQ(names(r.checks),
            (Names{"Shoot-", "PassToShooter-", "Pass-", "ShootAnyway-", "Dribble-", "Clear+"}));
}

TEST(ActionSelection, WithoutTheBallNearestIntercepts) {
  WorldModel wm = onTheBall({0.0, 0.0}, {4.0, 0.0});
  const Selected nearRun = select(wm, false, true);
  EXPECT_EQ(nearRun.selection.action, PlayAction::Intercept);
  EXPECT_EQ(names(nearRun.checks), (Names{"Intercept+"}));
  // Not nearest, nobody to mark in the area: the strategic position.
  const Selected far = select(wm, false, false);
  EXPECT_EQ(far.selection.action, PlayAction::Position);
  EXPECT_EQ(names(far.checks), (Names{"Intercept-", "Run-", "Mark-", "Position+"}));
}

TEST(ActionSelection, WithoutTheBallMarksAnUnmarkedOpponent) {
  WorldModel wm = onTheBall({-5.0, 0.0}, {5.0, 0.0});
  add(wm.opponents, Side::Right, 9, {-8.0, 1.0});
  const Selected r = select(wm, false, false);
  ASSERT_TRUE(r.phase1.mark.ok);
  EXPECT_EQ(r.selection.action, PlayAction::Mark);
  EXPECT_EQ(names(r.checks), (Names{"Intercept-", "Run-", "Mark+"}));
  // Unless they own the ball (ours or loose) nobody marks: the others hold their positions.
  const Selected notTheirs = select(wm, false, false, false, false);
  EXPECT_EQ(notTheirs.selection.action, PlayAction::Position);
  EXPECT_EQ(names(notTheirs.checks), (Names{"Intercept-", "Run-", "Mark-", "Position+"}));
  EXPECT_NE(notTheirs.checks[2].reason.find("not theirs"), std::string::npos)
      << notTheirs.checks[2].reason;
}

TEST(Goalie, CatchesAMovingBallAndGuardsOtherwise) {
  const AgentParams p = shippedParams();
  WorldModel wm = onTheBall({-14.5, 0.0}, {-14.0, 0.3}, 1);
  wm.ball.state.vel_mps = {-3.0, 0.0, 0.0};
  std::vector<CheckTrace> checks;
  std::string reason;
  EXPECT_EQ(selectGoalieAction({wm, p, true}, checks, reason), GoalieAction::Catch);
  // Far ball: guard, on the line towards the ball and inside the posts.
  wm = onTheBall({-14.5, 0.0}, {0.0, 8.0}, 1);
  checks.clear();
  EXPECT_EQ(selectGoalieAction({wm, p, false}, checks, reason), GoalieAction::Guard);
  EXPECT_EQ(checks.size(), 3u);
  const Eigen::Vector2d g = guardPoint(wm);
  EXPECT_NEAR(g.x(), -14.7, 1e-9);
  EXPECT_GT(g.y(), 0.0);
  EXPECT_LE(g.y(), wm.field.goalWidth_m / 2.0);
}

TEST(SetPlay, RestartsBelongToTheNamedSide) {
  EXPECT_EQ(setPlayOf(PlayMode::KickInLeft, Side::Left), SetPlay::OurRestart);
  EXPECT_EQ(setPlayOf(PlayMode::KickInLeft, Side::Right), SetPlay::TheirRestart);
  EXPECT_EQ(setPlayOf(PlayMode::GoalKickRight, Side::Right), SetPlay::OurRestart);
  EXPECT_EQ(setPlayOf(PlayMode::CornerKickLeft, Side::Right), SetPlay::TheirRestart);
  EXPECT_EQ(setPlayOf(PlayMode::GoalLeft, Side::Right), SetPlay::Beam);
  // Kick-off spots stay in our half and out of the 2 m centre circle.
  const Eigen::Vector2d k = kickOffPosition({1.0, 0.0}, FieldGeometry{});
  EXPECT_LE(k.x(), -2.0);
}

}  // namespace
}  // namespace scorpius::agent
