#include "agent/play/set_play.h"

#include <algorithm>

namespace scorpius::agent {
namespace {

// The side a restart mode gives the ball to; Unknown for modes that are not restarts.
Side takerOf(PlayMode m) {
  switch (m) {
    case PlayMode::KickOffLeft:
    case PlayMode::KickInLeft:
    case PlayMode::CornerKickLeft:
    case PlayMode::GoalKickLeft:
    case PlayMode::FreeKickLeft:
    case PlayMode::DirectFreeKickLeft:
    case PlayMode::OffsideRight:  // an offside of the right team is a free kick for the left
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

}  // namespace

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
      return takerOf(mode) == ours ? SetPlay::OurRestart : SetPlay::TheirRestart;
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
