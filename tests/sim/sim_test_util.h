#pragma once
// Helpers shared by the sim tests: profiles from assets/, a bare state stepped without agents'
// messages, and agents placed directly (as the trainer's (agent ...) command does).

#include <gtest/gtest.h>

#include <string>

#include "sim/sim_state.h"

namespace scorpius::sim::testing {

inline ServerProfile profileNamed(const std::string& name) {
  auto p = loadServerProfile(std::string(SCORPIUS_ASSET_DIR) + "/profiles/" + name + ".json");
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : ServerProfile{};
}

inline SimParams paramsWith(const std::string& profile) {
  SimParams p = defaultSimParams();
  p.profile = profileNamed(profile);
  return p;
}

// Adds an agent with a body and an id, standing at (x, y) on the ground.
inline AgentSlot placeAgent(const SimParams& p, SimState& s, Side side, int unum, double x,
                            double y) {
  const AgentSlot slot = addAgent(s);
  AgentBody& a = s.agents[slot];
  a.hasBody = true;
  a.id = {side, static_cast<std::uint8_t>(unum)};
  a.teamName = side == Side::Left ? "LeftTeam" : "RightTeam";
  s.referee.teamNames[side == Side::Left ? 0 : 1] = a.teamName;
  a.pos_m = {x, y, p.agent.radius_m};
  return slot;
}

inline StepEvents stepWith(const SimParams& p, SimState& s, AgentSlot slot, protocol::Effector e) {
  const AgentCommand c{slot, {std::move(e)}};
  return step(p, s, std::span<const AgentCommand>(&c, 1));
}

inline StepEvents stepIdle(const SimParams& p, SimState& s) {
  return step(p, s, std::span<const AgentCommand>());
}

// Puts the game into PlayOn so the referee no longer holds the ball at the centre.
inline void playOn(SimState& s) {
  s.referee.playMode = PlayMode::PlayOn;
  s.referee.modeStartCycle = s.cycle;
}

}  // namespace scorpius::sim::testing
