#pragma once
// Play modes as the team sees them (kick-offs, kick-ins, corners, goal kicks, free kicks):
// who may touch the ball, and where a player is beamed before a kick-off. The referee keeps
// the defending side out of the free-kick circle itself, so our side only needs to know
// whether the restart is ours.

#include <cstdint>

#include <Eigen/Core>

#include "soccer/field_geometry.h"
#include "soccer/play_mode.h"
#include "soccer/side.h"

namespace scorpius::agent {

enum class SetPlay : std::uint8_t {
  Beam,          // BeforeKickOff, Goal_Left/Right: beam to the kick-off position, stand still
  OurRestart,    // our kick-off, kick-in, corner, goal kick or free kick: our nearest takes it
  TheirRestart,  // theirs: nobody of ours plays the ball, everyone marks or positions
  PlayOn,
  Idle,  // GameOver
};

[[nodiscard]] SetPlay setPlayOf(PlayMode mode, Side ours);

// Kick-offs and free kicks are indirect (simspark-protocols.md 6.2): no goal straight from the
// taker's kick, and the taker may not touch the ball again before another player has.
[[nodiscard]] bool isIndirectRestart(PlayMode mode);

// The kick-off position for a home position (own-side frame): inside our half, out of the
// centre circle, at least `margin_m` from the lines (the server refuses a beam off the field).
[[nodiscard]] Eigen::Vector2d kickOffPosition(const Eigen::Vector2d& home_m,
                                              const FieldGeometry& field, double margin_m = 0.5);

}  // namespace scorpius::agent
