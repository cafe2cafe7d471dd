#pragma once
// Game state as a monitor keeps it: deltas carry only what changed, so this is accumulated.

#include <string>

#include "soccer/play_mode.h"

namespace scorpius {

struct GameState {
  double time_s = 0.0;  // game time; frozen at 0 in BeforeKickOff
  int half = 1;         // 1 or 2
  int scoreLeft = 0;
  int scoreRight = 0;
  PlayMode playMode = PlayMode::BeforeKickOff;
  std::string teamLeft;  // empty until the server reports it
  std::string teamRight;
};

}  // namespace scorpius
