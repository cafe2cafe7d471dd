#include "agent/strategy/ball_ownership.h"

#include <algorithm>
#include <cmath>

namespace scorpius::agent {

std::optional<NearestPlayer> nearestPlayerToBall(std::span<const PlayerSnapshot> players,
                                                 const BallSnapshot& ball,
                                                 const OwnershipParams& params) {
  const double lookahead_s =
      std::clamp(ball.timeToControllable_s, 0.0, params.maxPlayerLookahead_s);
  std::optional<NearestPlayer> best;
  for (std::size_t i = 0; i < players.size(); ++i) {
    const PlayerSnapshot& p = players[i];
    const Eigen::Vector2d predicted = p.pos_m + p.vel_mps * lookahead_s;
    const double d = (predicted - ball.controllablePoint_m).norm();
    if (!std::isfinite(d)) continue;  // a player with unknown position cannot be nearest
    if (!best || d < best->distance_m) best = NearestPlayer{i, p.id, d};
  }
  return best;
}

BallOwnership ballOwnership(std::span<const PlayerSnapshot> players, const BallSnapshot& ball,
                            Side ourSide, const OwnershipParams& params) {
  const double speed = ball.vel_mps.norm();
  if (!(speed <= params.maxBallControllableSpeed_mps)) return BallOwnership::Unknown;
  // The ball is already controllable: its controllable point is where it is now.
  BallSnapshot slow = ball;
  slow.controllablePoint_m = ball.pos_m;
  slow.timeToControllable_s = 0.0;
  const std::optional<NearestPlayer> nearest = nearestPlayerToBall(players, slow, params);
  if (!nearest) return BallOwnership::Unknown;
  return nearest->id.side == ourSide ? BallOwnership::Ours : BallOwnership::Theirs;
}

}  // namespace scorpius::agent
