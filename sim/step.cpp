// step(): the simulation pipeline, and the small SimState helpers (sim_state.h).

#include <cstring>

#include "sim/effectors.h"
#include "sim/perceptors.h"
#include "sim/physics_world.h"
#include "sim/referee.h"
#include "sim/sim_state.h"

namespace scorpius::sim {

SimState makeSimState(const SimParams& params, std::uint64_t seed) {
  SimState s;
  s.rng = Rng(seed);
  s.ball.pos_m = {0, 0, params.ball.radius_m};
  return s;
}

AgentSlot addAgent(SimState& state) {
  state.agents.emplace_back();
  return state.agents.size() - 1;
}

void removeAgent(SimState& state, AgentSlot slot) {
  if (slot >= state.agents.size()) return;
  AgentBody& a = state.agents[slot];
  a.connected = false;
  a.hasBody = false;
  if (state.referee.lastTouch == slot) state.referee.lastTouch.reset();
  if (state.referee.indirectKicker == slot) state.referee.indirectKicker.reset();
}

double serverTime_s(const SimParams& p, const SimState& s) {
  return static_cast<double>(s.cycle) * p.world.cycle_s;
}
double gameTime_s(const SimParams& p, const SimState& s) {
  return static_cast<double>(s.referee.gameCycles) * p.world.cycle_s;
}

StepEvents step(const SimParams& params, SimState& state, std::span<const AgentCommand> commands) {
  StepEvents out;
  PerceptStorage storage;
  step(params, state, commands, out, storage);
  return out;
}

void step(const SimParams& params, SimState& state, std::span<const AgentCommand> commands,
          StepEvents& out, PerceptStorage& storage) {
  out.events.clear();
  applyEffectors(params, state, commands, out.events);
  const auto touched = state.physics.world(params).step(params, state);
  updateReferee(params, state, touched, out.events);
  ++state.cycle;
  buildPercepts(params, state, out.percepts, storage);
}

namespace {

struct Hasher {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  }
  template <typename T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  void vec(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) value(v[i]);
  }
};

}  // namespace

std::uint64_t stateHash(const SimState& s) {
  Hasher h;
  h.value(s.cycle);
  h.vec(s.ball.pos_m);
  h.vec(s.ball.vel_mps);
  h.vec(s.ball.angVel_radps);
  for (int i = 0; i < 4; ++i) h.value(s.ball.quat_wxyz[i]);
  for (const auto& a : s.agents) {
    h.value(a.connected);
    h.value(a.hasBody);
    h.value(a.id.side);
    h.value(a.id.unum);
    h.vec(a.pos_m);
    h.vec(a.vel_mps);
    h.vec(a.drive_N);
    h.value(a.pan_rad);
    h.value(a.tilt_rad);
    h.value(a.battery);
  }
  const auto& r = s.referee;
  h.value(r.playMode);
  h.value(r.gameCycles);
  h.value(r.scoreLeft);
  h.value(r.scoreRight);
  h.value(r.half);
  h.value(r.indirectKicker.value_or(~AgentSlot{0}));
  h.value(r.kickerLeftBall);
  for (std::uint64_t w : s.rng.words()) h.value(w);
  return h.h;
}

}  // namespace scorpius::sim
