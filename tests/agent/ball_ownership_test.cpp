// Nearest player to the ball (paper IV.A) and ball ownership 1 / 0 / -1 (paper IV.B) on
// hand-made situations.

#include "agent/strategy/ball_ownership.h"

#include <gtest/gtest.h>

#include <vector>

namespace scorpius::agent {
namespace {

PlayerSnapshot player(Side side, std::uint8_t unum, double x, double y, double vx = 0.0) {
  return {PlayerId{side, unum}, {x, y}, {vx, 0.0}};
}

BallSnapshot still(double x, double y) {
  return {{x, y}, {0.0, 0.0}, {x, y}, 0.0};
}

TEST(BallOwnership, SlowBallBelongsToTheNearestPlayersTeam) {
  const std::vector<PlayerSnapshot> players{player(Side::Left, 1, 0.0, 0.0),
                                            player(Side::Right, 7, 3.0, 0.0)};
  const BallSnapshot ball = still(1.0, 0.0);
  EXPECT_EQ(ballOwnership(players, ball, Side::Left), BallOwnership::Ours);
  EXPECT_EQ(ballOwnership(players, ball, Side::Right), BallOwnership::Theirs);
  EXPECT_EQ(static_cast<int>(ballOwnership(players, still(2.5, 0.0), Side::Left)), 0);
  EXPECT_EQ(static_cast<int>(ballOwnership(players, still(2.5, 0.0), Side::Right)), 1);
}

TEST(BallOwnership, FastBallIsUndetermined) {
  const std::vector<PlayerSnapshot> players{player(Side::Left, 1, 0.0, 0.0)};
  BallSnapshot ball = still(0.1, 0.0);
  ball.vel_mps = {3.0, 0.0};
  EXPECT_EQ(static_cast<int>(ballOwnership(players, ball, Side::Left)), -1);
  // Exactly MaxBallControllableSpeed still counts as controllable ("less than or equal").
  ball.vel_mps = {0.6, 0.8};
  EXPECT_EQ(ballOwnership(players, ball, Side::Left), BallOwnership::Ours);
  ball.vel_mps = {0.6, 0.81};
  EXPECT_EQ(ballOwnership(players, ball, Side::Left), BallOwnership::Unknown);
}

TEST(BallOwnership, NoPlayersIsUndetermined) {
  EXPECT_EQ(ballOwnership({}, still(0.0, 0.0), Side::Left), BallOwnership::Unknown);
  EXPECT_FALSE(nearestPlayerToBall({}, still(0.0, 0.0)).has_value());
}

TEST(NearestPlayer, UsesThePredictedControllablePoint) {
  const std::vector<PlayerSnapshot> players{player(Side::Left, 4, 0.0, 0.0),
                                            player(Side::Right, 9, 3.0, 1.0)};
  BallSnapshot ball{{0.2, 0.0}, {4.0, 0.0}, {5.0, 0.0}, 0.0};
  const auto nearest = nearestPlayerToBall(players, ball);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_EQ(nearest->id, (PlayerId{Side::Right, 9}));
  EXPECT_EQ(nearest->index, 1U);
  EXPECT_NEAR(nearest->distance_m, std::sqrt(5.0), 1e-12);
}

TEST(NearestPlayer, ExtrapolatesPlayersByTheirVelocity) {
  // Left 2 runs at 2 m/s towards the point (4, 0); the ball gets there in 1 s.
  const std::vector<PlayerSnapshot> players{player(Side::Left, 2, 0.0, 0.0, 2.0),
                                            player(Side::Right, 5, 6.5, 0.0)};
  BallSnapshot ball{{0.0, 0.0}, {3.0, 0.0}, {4.0, 0.0}, 1.0};
  EXPECT_EQ(nearestPlayerToBall(players, ball)->id.unum, 2);
  // Standing still, he would be 4 m away against 2.5 m.
  ball.timeToControllable_s = 0.0;
  EXPECT_EQ(nearestPlayerToBall(players, ball)->id.unum, 5);
  // The extrapolation is capped at maxPlayerLookahead_s (0.5 s: predicted at 1 m, 3 m away).
  ball.timeToControllable_s = 1.0;
  OwnershipParams capped;
  capped.maxPlayerLookahead_s = 0.5;
  EXPECT_EQ(nearestPlayerToBall(players, ball, capped)->id.unum, 5);
}

TEST(NearestPlayer, TiesGoToTheFirstAndNaNPlayersAreSkipped) {
  const std::vector<PlayerSnapshot> players{player(Side::Left, 3, std::nan(""), 0.0),
                                            player(Side::Right, 8, 1.0, 0.0),
                                            player(Side::Left, 6, -1.0, 0.0)};
  const auto nearest = nearestPlayerToBall(players, still(0.0, 0.0));
  ASSERT_TRUE(nearest.has_value());
  EXPECT_EQ(nearest->id, (PlayerId{Side::Right, 8}));
}

}  // namespace
}  // namespace scorpius::agent
