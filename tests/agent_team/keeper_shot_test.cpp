// ShootPastKeeper (agent/play/keeper_shot.h) on constructed world states with the shipped
// parameters: their keeper, moved as he really plays (guard spot on the line from his goal's
// centre to the ball, first-order drive), catches whatever passes within his catch reach of
// 1.062 m (simspark-protocols.md §5.5.5: 0.22 + 0.042 + margin 0.8, a 3-D centre distance).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "agent/decide/phase1.h"
#include "agent/decide/shoot_to_goal.h"
#include "agent/decide/time_models.h"
#include "agent/play/action_selection.h"
#include "agent/play/goalie.h"
#include "agent/play/keeper_shot.h"
#include "tests/agent_team/selection_world.h"

namespace scorpius::agent {
namespace {

// Our #9 0.24 m behind a ball straight in front of their goal, their keeper where given.
WorldModel inFront(const Eigen::Vector2d& ball, const Eigen::Vector2d& keeper) {
  const Eigen::Vector2d toGoal = (Eigen::Vector2d(15.0, 0.0) - ball).normalized();
  WorldModel wm = onTheBall(ball - 0.24 * toGoal, ball);
  add(wm.opponents, Side::Right, 1, keeper);
  return wm;
}

// The full-power kick from the ball at target (their goal line) reaching height_m there.
double clearanceOf(const WorldModel& wm, const Eigen::Vector2d& target, double height_m,
                   const AgentParams& p) {
  const Eigen::Vector2d ball = wm.ballPos();
  const Eigen::Vector2d d = target - ball;
  const auto elev = height_m > 0.0 ? elevationForHeight(ball, target, height_m, p) : 0.0;
  EXPECT_TRUE(elev.has_value());
  const ball::Trajectory path(
      launchedBall(ball, std::atan2(d.y(), d.x()), elev.value_or(0.0), p.body.maxKickForce, p),
      p.ballModel);
  return keeperClearance(wm, wm.opponents[0], path, d.norm(), 0.0, p, KeeperShotParams{});
}

TEST(KeeperShot, TheKeeperOnHisGuardSpotReachesEveryGroundShot) {
  const AgentParams p = shippedParams();
  const WorldModel wm = inFront({10.0, 0.0}, {14.7, 0.0});
  const double half = wm.field.goalWidth_m / 2.0 - 0.045;  // ball centre inside the posts
  for (int i = 0; i <= 10; ++i) {
    const double y = -half + 2.0 * half * i / 10.0;
    EXPECT_LT(clearanceOf(wm, {15.0, y}, 0.0, p), 0.0) << "target y " << y;
  }
}

TEST(KeeperShot, AHighCornerComesNearestButACentredKeeperStillGetsIt) {
  const AgentParams p = shippedParams();
  // Held still, a ball centre at y 1.0, z 0.75 over the line passes about 1.13 m from his
  // centre at (14.7, 0, 0.22), beyond the 1.062 m reach. But he walks to the guard spot of the
  // ball in flight, towards its side, so from 9 m straight in front the top corner only just
  // fails, and from nearer it fails by more (he needs less time, the ball passes nearer).
  const double from9 = clearanceOf(inFront({9.0, 0.0}, {14.7, 0.0}), {15.0, 1.0}, 0.75, p);
  EXPECT_LT(from9, 0.0);
  EXPECT_GT(from9, -0.05);
  EXPECT_LT(clearanceOf(inFront({12.0, 0.0}, {14.7, 0.0}), {15.0, 1.0}, 0.75, p), from9);
  // High beats low, the corner beats the middle.
  const WorldModel wm = inFront({9.0, 0.0}, {14.7, 0.0});
  EXPECT_GT(from9, clearanceOf(wm, {15.0, 1.0}, 0.0, p) + 0.1);
  EXPECT_GT(from9, clearanceOf(wm, {15.0, 0.8}, 0.75, p) + 0.1);
  EXPECT_GT(from9, clearanceOf(wm, {15.0, 1.0}, 0.45, p) + 0.05);
  EXPECT_FALSE(findKeeperShot(wm, p, KeeperShotParams{}).ok);
}

TEST(KeeperShot, AKeeperCaughtOnTheFarPostIsBeatenOnTheOtherSide) {
  const AgentParams p = shippedParams();
  const KeeperShotParams k;
  // The ball has just come across to (12.5, -1.5); he still stands on the post where he
  // guarded the wing, and must cross 0.9 m to his new guard spot.
  const WorldModel late = inFront({12.5, -1.5}, {14.7, 0.8});
  const KeeperShot s = findKeeperShot(late, p, k);
  ASSERT_TRUE(s.ok) << s.reason;
  EXPECT_LT(s.target_m.y(), 0.0);  // the side he left
  EXPECT_GT(s.clearance_m, k.margin_m);
  EXPECT_NE(s.reason.find("beyond his reach"), std::string::npos) << s.reason;
  // Settled on his guard spot for that ball, the best target clears him by less.
  const Eigen::Vector2d guard = -guardPointFor(late.field, -late.ballPos());
  const KeeperShot settled = findKeeperShot(inFront({12.5, -1.5}, guard), p, k);
  EXPECT_LT(settled.clearance_m, s.clearance_m - 0.3);
  // The order is that target at full power and its elevation.
  const KickToOrder o = keeperShotOrder(s, p);
  EXPECT_EQ(o.target_m, s.target_m);
  EXPECT_DOUBLE_EQ(o.power, p.body.maxKickForce);
  EXPECT_DOUBLE_EQ(o.elevation_rad, s.elevation_rad);
}

TEST(KeeperShot, AFieldPlayerOnTheLowPathBlocksTheTarget) {
  const AgentParams p = shippedParams();
  WorldModel wm = inFront({12.5, -1.5}, {14.7, 0.8});
  const KeeperShot open = findKeeperShot(wm, p, KeeperShotParams{});
  ASSERT_TRUE(open.ok);
  // A defender half way along that very shot: the ground target there is gone.
  add(wm.opponents, Side::Right, 4, 0.5 * (wm.ballPos() + open.target_m));
  const KeeperShot blocked = findKeeperShot(wm, p, KeeperShotParams{});
  EXPECT_TRUE(!blocked.ok || blocked.target_m != open.target_m ||
              blocked.height_m != open.height_m);
}

TEST(KeeperShot, FarFromTheirGoalNothingIsTried) {
  const AgentParams p = shippedParams();
  const KeeperShot s = findKeeperShot(inFront({0.0, 0.0}, {14.7, 0.0}), p, KeeperShotParams{});
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.tried, 0);
  EXPECT_EQ(s.reason, "too far from their goal");
}

TEST(KeeperShot, ShootPastKeeperComesAfterShootOnlyForTheFullTeam) {
  const AgentParams p = shippedParams();
  // Ball 3 m out in front; their keeper 1 m off his line on the left post: the shoot DM's
  // keeper, who may run anywhere, gets every target; the real one walks back to his guard spot.
  const WorldModel wm = inFront({12.0, 0.0}, {14.0, 0.8});
  Phase1Inputs in;
  in.markArea = {{-15, -10}, {15, 10}};
  const Phase1Result r = runPhase1(wm, in, p);
  const KeeperShot s = findKeeperShot(wm, p, KeeperShotParams{});
  ASSERT_TRUE(s.ok);
  SelectionInputs si{.wm = wm, .phase1 = r};
  si.hasBall = true;
  si.nearestToBall = true;
  si.keeperShot = s.ok;
  si.keeperShotReason = s.reason;
  std::vector<CheckTrace> off;
  (void)selectAction(si, off);  // the baseline: the check is tried and refused
  ASSERT_GE(off.size(), 2u);
  EXPECT_EQ(off[1].name, "ShootPastKeeper");
  EXPECT_FALSE(off[1].applies);
  EXPECT_NE(off[1].reason.find("switched off"), std::string::npos);
  ASSERT_FALSE(r.shoot.ok);  // the DM's keeper may run anywhere: he would get every target
  si.attackEnabled = true;
  std::vector<CheckTrace> on;
  EXPECT_EQ(selectAction(si, on).action, PlayAction::Shoot);
  ASSERT_EQ(on.size(), 2u);
  EXPECT_TRUE(on[1].applies);
  EXPECT_EQ(on[1].reason, s.reason);
}

}  // namespace
}  // namespace scorpius::agent
