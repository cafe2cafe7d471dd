#pragma once
// Play modes of rcssserver3d 0.7.x (soccertypes.h); the index is what monitors receive and the
// name is what agents receive in GS (simspark-protocols.md section 6.1).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "soccer/side.h"

namespace scorpius {

enum class PlayMode : std::uint8_t {
  BeforeKickOff,
  KickOffLeft,
  KickOffRight,
  PlayOn,
  KickInLeft,
  KickInRight,
  CornerKickLeft,
  CornerKickRight,
  GoalKickLeft,
  GoalKickRight,
  OffsideLeft,
  OffsideRight,
  GameOver,
  GoalLeft,
  GoalRight,
  FreeKickLeft,
  FreeKickRight,
  DirectFreeKickLeft,
  DirectFreeKickRight,
  PassLeft,
  PassRight,
};

inline constexpr std::size_t kPlayModeCount = 21;

// The one name table used by readers and writers; the order is the wire index.
inline constexpr std::array<std::string_view, kPlayModeCount> kPlayModeNames = {
    "BeforeKickOff",
    "KickOff_Left",
    "KickOff_Right",
    "PlayOn",
    "KickIn_Left",
    "KickIn_Right",
    "corner_kick_left",
    "corner_kick_right",
    "goal_kick_left",
    "goal_kick_right",
    "offside_left",
    "offside_right",
    "GameOver",
    "Goal_Left",
    "Goal_Right",
    "free_kick_left",
    "free_kick_right",
    "direct_free_kick_left",
    "direct_free_kick_right",
    "pass_left",
    "pass_right",
};

constexpr std::string_view playModeName(PlayMode m) {
  return kPlayModeNames[static_cast<std::size_t>(m)];
}

constexpr std::optional<PlayMode> playModeFromIndex(long index) {
  if (index < 0 || index >= static_cast<long>(kPlayModeCount)) return std::nullopt;
  return static_cast<PlayMode>(index);
}

constexpr std::optional<PlayMode> playModeFromName(std::string_view name) {
  for (std::size_t i = 0; i < kPlayModeCount; ++i) {
    if (kPlayModeNames[i] == name) return static_cast<PlayMode>(i);
  }
  return std::nullopt;
}

// The team that takes the restart of play mode m (an offside of one team is a free kick for the
// other); Unknown for the modes nobody restarts: BeforeKickOff, PlayOn, a goal, GameOver.
constexpr Side restartTaker(PlayMode m) {
  switch (m) {
    case PlayMode::KickOffLeft:
    case PlayMode::KickInLeft:
    case PlayMode::CornerKickLeft:
    case PlayMode::GoalKickLeft:
    case PlayMode::FreeKickLeft:
    case PlayMode::DirectFreeKickLeft:
    case PlayMode::OffsideRight:
    case PlayMode::PassLeft:
      return Side::Left;
    case PlayMode::KickOffRight:
    case PlayMode::KickInRight:
    case PlayMode::CornerKickRight:
    case PlayMode::GoalKickRight:
    case PlayMode::FreeKickRight:
    case PlayMode::DirectFreeKickRight:
    case PlayMode::OffsideLeft:
    case PlayMode::PassRight:
      return Side::Right;
    default:
      return Side::Unknown;
  }
}

}  // namespace scorpius
