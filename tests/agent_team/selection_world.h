#pragma once
// Constructed world states for the action-selection tests of tests/agent_team/: a left player
// (own-side frame = field frame) on a seen ball, players placed by hand, the shipped parameters.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"

namespace scorpius::agent {

inline AgentParams shippedParams() {
  auto p = loadAgentParams(std::string(SCORPIUS_ASSET_DIR) + "/params/agent.json");
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : AgentParams{};
}

inline WorldModel onTheBall(Eigen::Vector2d self, Eigen::Vector2d ball, int unum = 9) {
  WorldModel wm;
  wm.self = {Side::Left, static_cast<std::uint8_t>(unum)};
  wm.playMode = PlayMode::PlayOn;
  wm.me.pos_m = self;
  wm.ball.state.pos_m = {ball.x(), ball.y(), 0.042};
  wm.ball.source = BeliefSource::Seen;
  wm.ball.confidence = 1.0;
  wm.ball.relative_m = {ball.x() - self.x(), ball.y() - self.y(), 0.042 - wm.me.z_m};
  return wm;
}

inline void add(std::vector<PlayerBelief>& list, Side side, int unum, Eigen::Vector2d pos) {
  PlayerBelief b;
  b.id = {side, static_cast<std::uint8_t>(unum)};
  b.pos_m = pos;
  b.confidence = 1.0;
  b.source = BeliefSource::Seen;
  list.push_back(b);
}

}  // namespace scorpius::agent
