#pragma once
// Constructed world states for the decision-maker scenario tests: a left-side player with a
// known ball and players placed by hand (own-side frame = field frame for the left team).

#include <Eigen/Core>

#include "agent/world/world_model.h"

namespace scorpius::agent {

inline WorldModel scenario(Eigen::Vector2d self, Eigen::Vector2d ball) {
  WorldModel wm;
  wm.self = {Side::Left, 9};
  wm.teamName = "Us";
  wm.playMode = PlayMode::PlayOn;
  wm.me.pos_m = self;
  wm.ball.state.pos_m = {ball.x(), ball.y(), 0.0403};
  wm.ball.source = BeliefSource::Seen;
  wm.ball.confidence = 1.0;
  return wm;
}

inline void addOpponent(WorldModel& wm, int unum, Eigen::Vector2d pos) {
  PlayerBelief b;
  b.id = {Side::Right, static_cast<std::uint8_t>(unum)};
  b.pos_m = pos;
  b.confidence = 1.0;
  b.source = BeliefSource::Seen;
  wm.opponents.push_back(b);
}

inline void addTeammate(WorldModel& wm, int unum, Eigen::Vector2d pos) {
  PlayerBelief b;
  b.id = {Side::Left, static_cast<std::uint8_t>(unum)};
  b.pos_m = pos;
  b.confidence = 1.0;
  b.source = BeliefSource::Seen;
  wm.teammates.push_back(b);
}

}  // namespace scorpius::agent
