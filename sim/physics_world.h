#pragma once
// PhysicsWorld: the ODE side of the simulation (ground, goals with posts, crossbar and net, the
// ball, one sphere per agent with a body). It holds no state of its own between steps that the
// plain SimState does not also hold: each step copies the state in, steps ODE once with
// dWorldStep (no randomised constraint order, unlike dWorldQuickStep) and copies it back.
// Contacts are sorted by body ids before the solver sees them, so the order ODE's spaces keep
// their geoms in cannot change the result.

#include <memory>
#include <vector>

#include "sim/sim_state.h"

namespace scorpius::sim {

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const SimParams& params);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // One physics step of params.world.cycle_s: drags, drive and kick forces, contacts.
  // Returns the slots whose sphere touched the ball in this step, ascending.
  std::vector<AgentSlot> step(const SimParams& params, SimState& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scorpius::sim
