#include "agent/play/set_play.h"

#include <algorithm>

namespace scorpius::agent {

SetPlay setPlayOf(PlayMode mode, Side ours) {
  switch (mode) {
    case PlayMode::BeforeKickOff:
    case PlayMode::GoalLeft:
    case PlayMode::GoalRight:
      return SetPlay::Beam;
    case PlayMode::PlayOn:
      return SetPlay::PlayOn;
    case PlayMode::GameOver:
      return SetPlay::Idle;
    default:
      return restartTaker(mode) == ours ? SetPlay::OurRestart : SetPlay::TheirRestart;
  }
}

bool isIndirectRestart(PlayMode mode) {
  return mode == PlayMode::KickOffLeft || mode == PlayMode::KickOffRight ||
         mode == PlayMode::FreeKickLeft || mode == PlayMode::FreeKickRight;
}

Eigen::Vector2d kickOffPosition(const Eigen::Vector2d& home_m, const FieldGeometry& field,
                                double margin_m) {
  const double maxX = -(field.centreCircleRadius_m + margin_m);
  const double x = std::clamp(home_m.x(), -field.halfLength() + margin_m, maxX);
  const double y =
      std::clamp(home_m.y(), -field.halfWidth() + margin_m, field.halfWidth() - margin_m);
  return {x, y};
}

}  // namespace scorpius::agent
