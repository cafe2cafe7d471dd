// Shoot to goal with aerial targets (docs/team.md): the goal quantised in lateral position
// and height, the goalie's reach a sphere round his centre, checked along the ball's flight.

#include <gtest/gtest.h>

#include <cmath>

#include "agent/decide/shoot_to_goal.h"
#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"
#include "tests/agent_world/scenario_world.h"

namespace scorpius::agent {
namespace {

// The ball's height when a full-power kick at elevation e has covered the way to target.
double heightOver(const Eigen::Vector2d& ball, const Eigen::Vector2d& target, double e,
                  const AgentParams& p) {
  const Eigen::Vector2d d = target - ball;
  const BallState s = launchedBall(ball, std::atan2(d.y(), d.x()), e, p.body.maxKickForce, p);
  const auto t = ball::timeToCover(s, d.norm(), p.ballModel);
  return t ? ball::predict(s, *t, p.ballModel).pos_m.z() : -1.0;
}

TEST(ShootHeights, AerialTargetsReachTheirHeightOverTheGoalLine) {
  const AgentParams p;
  const WorldModel wm = scenario({7.7, 1.0}, {8.0, 1.0});  // empty goal, 7 m out
  const ShootTrace shot = shootToGoal(wm, p);
  ASSERT_EQ(shot.targets.size(), 21u);
  // Levels: the ground, then 0.45 m up to goalHeight 0.8 - crossbarMargin 0.15 (agent.json).
  EXPECT_EQ(shot.targets[3].height_m, 0.0);
  EXPECT_NEAR(shot.targets[7 + 3].height_m, 0.45, 1e-12);
  EXPECT_NEAR(shot.targets[14 + 3].height_m, 0.65, 1e-12);
  for (std::size_t i = 7; i < shot.targets.size(); ++i) {
    const auto& t = shot.targets[i];
    ASSERT_TRUE(t.ok) << i;
    EXPECT_GT(t.shot.elevation_rad, 0.0);
    EXPECT_LE(t.shot.elevation_rad, p.body.maxKickDegree_rad);
    // The ball model flies the chosen elevation to the wanted height (0.5 degree scan,
    // interpolated: within 2 cm at 7 m).
    EXPECT_NEAR(heightOver(wm.ballPos(), t.shot.target_m, t.shot.elevation_rad, p), t.height_m,
                0.02)
        << i;
  }
  // With no keeper a ground ball is as good and cannot miss over the bar: it is chosen.
  EXPECT_LT(shot.chosen, 7);
}

TEST(ShootHeights, ALobOverAKeeperDrawnOutBeatsHimAndTheSameLobAgainstAGuardingKeeperDoesNot) {
  const AgentParams p;
  WorldModel out = scenario({6.7, 0.0}, {7.0, 0.0});
  addOpponent(out, 1, {10.5, 0.0});  // came out to meet the attack, 3.5 m in front of the ball
  const ShootTrace lob = shootToGoal(out, p);
  ASSERT_TRUE(lob.ok);
  const auto& best = lob.targets[static_cast<std::size_t>(lob.chosen)];
  EXPECT_GT(best.dt_s, 0.0);
  EXPECT_GT(best.height_m, 0.0);  // an aerial target: a ground ball runs into him
  EXPECT_NEAR(best.dt_s, best.Tg_s - (best.Tb_s + best.Tr_s), 1e-12);
  // It passes over him: higher than a sphere stops where he stands.
  EXPECT_GT(heightOver(out.ballPos(), {10.5, best.shot.target_m.y() * 3.5 / 8.0},
                       best.shot.elevation_rad, p),
            p.players.maxInterceptHeight_m);
  // The keeper at his guard spot (0.3 m out, centred) reaches every target, high or low,
  // somewhere on its flight: a sphere of 1.06 m round his centre covers the mouth.
  WorldModel guarded = scenario({7.7, 0.0}, {8.0, 0.0});
  addOpponent(guarded, 1, {14.7, 0.0});
  const ShootTrace covered = shootToGoal(guarded, p);
  EXPECT_FALSE(covered.ok);
  for (const auto& t : covered.targets) {
    EXPECT_LT(t.dt_s, 0.0);
    EXPECT_NE(t.refusal, Refusal::Accepted);
  }
}

TEST(ShootHeights, AGroundTargetLiftedOverTheKeeperThatWouldClearTheBarIsRefused) {
  const AgentParams p;
  WorldModel wm = scenario({7.7, 0.0}, {8.0, 0.0});
  addOpponent(wm, 1, {14.7, 0.0});
  const ShootTrace shot = shootToGoal(wm, p);
  // The middle ground target has the keeper on its path: shoot-to-position lifts it over him
  // (15 degrees), and at full power that ball is still rising when it reaches the goal.
  const auto& middle = shot.targets[3];
  EXPECT_GT(middle.shot.minElevation_rad, 0.0);
  EXPECT_GT(heightOver(wm.ballPos(), middle.shot.target_m, middle.shot.elevation_rad, p),
            wm.field.goalHeight_m);
  EXPECT_FALSE(middle.shot.ok);
  EXPECT_EQ(middle.refusal, Refusal::TooSteep);
}

TEST(ShootHeights, ElevationForAnUnreachableHeightIsRefused) {
  const AgentParams p;
  // From 0.5 m out, even at MaxKickDegree (45) the ball is about 0.5 m up at the line.
  EXPECT_FALSE(elevationForHeight({14.5, 0.0}, {15.0, 0.0}, 3.0, p).has_value());
  const auto e = elevationForHeight({5.0, 0.0}, {15.0, 0.0}, 0.6, p);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(heightOver({5.0, 0.0}, {15.0, 0.0}, *e, p), 0.6, 0.02);
}

}  // namespace
}  // namespace scorpius::agent
