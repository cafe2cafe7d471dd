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

// A ball that moves more than its radius in one step near a goal's posts, bar and net is
// stepped in up to this many sub-steps: at 0.02 s a 15 m/s cross moves 0.3 m, more than a post
// and the ball are thick together (0.184 m), and would end inside the post, where the
// opposing contacts and the ground's infinite friction pin it for good.
inline constexpr int kMaxBallSubsteps = 16;

// Sub-steps for this cycle: 1 away from the goal frames or for a ball slower than one radius
// per step, else ceil(travel / radius), at most kMaxBallSubsteps. Effectors still act per
// cycle: a kick's step counter and the drive's battery cost move once.
[[nodiscard]] int ballSubsteps(const SimParams& params, const BallBody& ball);

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const SimParams& params);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // One cycle of params.world.cycle_s (one ODE step, or ballSubsteps of them): drags, drive
  // and kick forces, contacts.
  // Returns the slots whose sphere touched the ball in this step, ascending.
  std::vector<AgentSlot> step(const SimParams& params, SimState& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scorpius::sim
