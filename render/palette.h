#pragma once
// The scene's fixed colours. Team colours are rcssserver3d's materials (matLeft, matRight in
// naosoccersim.rb's materials); the rest are chosen for contrast (docs/rendering.md).

#include "render/draw_list.h"
#include "soccer/side.h"

namespace scorpius::render::palette {

inline constexpr Rgba kLeftTeam{0.0f, 0.75f, 1.0f, 1.0f};    // matLeft
inline constexpr Rgba kRightTeam{1.0f, 0.0f, 0.75f, 1.0f};   // matRight
inline constexpr Rgba kUnknownTeam{0.6f, 0.6f, 0.6f, 1.0f};  // no side assigned yet
inline constexpr Rgba kSky{0.10f, 0.12f, 0.15f, 1.0f};
inline constexpr Rgba kGrassLight{0.20f, 0.52f, 0.20f, 1.0f};
inline constexpr Rgba kGrassDark{0.18f, 0.47f, 0.18f, 1.0f};
inline constexpr Rgba kGrassOutside{0.15f, 0.40f, 0.15f, 1.0f};
inline constexpr Rgba kLine{0.95f, 0.95f, 0.95f, 1.0f};
inline constexpr Rgba kGoalFrame{0.96f, 0.96f, 0.96f, 1.0f};
inline constexpr Rgba kNet{0.92f, 0.92f, 0.92f, 0.22f};
inline constexpr Rgba kNetCord{0.95f, 0.95f, 0.95f, 0.45f};
inline constexpr Rgba kBall{0.98f, 0.98f, 0.96f, 1.0f};
inline constexpr Rgba kRobotWhite{0.86f, 0.86f, 0.88f, 1.0f};
inline constexpr Rgba kRobotDark{0.25f, 0.25f, 0.28f, 1.0f};
inline constexpr Rgba kJoint{0.95f, 0.80f, 0.10f, 1.0f};
inline constexpr Rgba kHudPanel{0.0f, 0.0f, 0.0f, 0.62f};
inline constexpr Rgba kHudText{1.0f, 1.0f, 1.0f, 1.0f};

constexpr Rgba teamColour(Side side) {
  return side == Side::Left ? kLeftTeam : (side == Side::Right ? kRightTeam : kUnknownTeam);
}

}  // namespace scorpius::render::palette
