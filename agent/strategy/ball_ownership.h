#pragma once
// Who is nearest to the ball (paper section IV.A) and which team owns it (section IV.B), as
// pure functions over plain snapshots. The predicted controllable point comes from the ball
// model (soccer/, another issue): the caller passes it in.

#include <cstdint>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "soccer/side.h"

namespace scorpius::agent {

// Paper section IV.B, with its exact values: 1 ours, 0 theirs, -1 cannot be determined.
enum class BallOwnership : std::int8_t { Unknown = -1, Theirs = 0, Ours = 1 };

struct PlayerSnapshot {
  PlayerId id;                                        // side and uniform number
  Eigen::Vector2d pos_m = Eigen::Vector2d::Zero();    // field frame
  Eigen::Vector2d vel_mps = Eigen::Vector2d::Zero();  // field frame
};

struct BallSnapshot {
  Eigen::Vector2d pos_m = Eigen::Vector2d::Zero();  // field frame
  Eigen::Vector2d vel_mps = Eigen::Vector2d::Zero();
  // Where the ball's speed first drops to MaxBallControllableSpeed (paper section IV.A),
  // predicted by the ball model; equal to pos_m when the ball is already that slow.
  Eigen::Vector2d controllablePoint_m = Eigen::Vector2d::Zero();
  double timeToControllable_s = 0.0;  // when it gets there (0 if already slow)
};

struct OwnershipParams {
  // paper section III/IV "MaxBallControllableSpeed"; value designed here (docs/formations.md):
  // a sphere agent can stop and turn a ball rolling at up to 1 m/s.
  double maxBallControllableSpeed_mps = 1.0;
  // Players are extrapolated with their velocity for at most this long towards the
  // controllable point (paper's dribble DM predicts players after t1 in the same way).
  double maxPlayerLookahead_s = 1.0;
};

struct NearestPlayer {
  std::size_t index = 0;  // into the span given
  PlayerId id;
  double distance_m = 0.0;  // from the player's predicted position to the point
};

// Paper IV.A: the player closest to the ball's controllable point. Each player's position is
// extrapolated by vel * min(timeToControllable_s, maxPlayerLookahead_s). Ties go to the
// earlier player in `players` (deterministic). Empty span: nullopt.
std::optional<NearestPlayer> nearestPlayerToBall(std::span<const PlayerSnapshot> players,
                                                 const BallSnapshot& ball,
                                                 const OwnershipParams& params = {});

// Paper IV.B: if the ball is faster than MaxBallControllableSpeed: Unknown (-1); otherwise
// Ours (1) if the nearest player is on `ourSide`, else Theirs (0). No players: Unknown.
BallOwnership ballOwnership(std::span<const PlayerSnapshot> players, const BallSnapshot& ball,
                            Side ourSide, const OwnershipParams& params = {});

}  // namespace scorpius::agent
