#pragma once
// SimState: everything that changes during a match (like mjData), and step(), the pipeline
// apply effectors -> physics (ODE) -> referee -> perceptors. The ODE world is a cache rebuilt
// from the plain state below, so a copied SimState steps and hashes the same as the original.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"
#include "sim/rng.h"
#include "sim/sim_params.h"
#include "sim/step_events.h"
#include "soccer/play_mode.h"
#include "soccer/side.h"

namespace scorpius::sim {

using Cycle = std::int64_t;
using AgentSlot = std::size_t;  // index into SimState::agents; never reused within a match

struct KickForce {  // a kick being applied over several steps (kickeffector.cpp, ball.cpp)
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
  int stepsLeft = 0;
  AgentSlot kicker = 0;
};

struct BallBody {
  Eigen::Vector3d pos_m{0.0, 0.0, 0.042};
  Eigen::Vector3d vel_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angVel_radps = Eigen::Vector3d::Zero();
  Eigen::Vector4d quat_wxyz{1.0, 0.0, 0.0, 0.0};
  KickForce kick;
};

struct AgentBody {
  bool connected = true;  // false once the agent left; its slot stays
  bool hasBody = false;   // after (scene ...)
  PlayerId id;            // after (init ...)
  std::string teamName;
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_mps = Eigen::Vector3d::Zero();
  double heading_rad = 0;
  Eigen::Vector3d drive_N = Eigen::Vector3d::Zero();  // persists until the next (drive); starts 0
  double pan_rad = 0, tilt_rad = 0;
  double battery = 100;
  Eigen::Vector3d visionCalibration_m = Eigen::Vector3d::Zero();
  int hearMateCapacity = 2, hearOppCapacity = 2;
  bool reportIdentity = false;  // the next GS carries (unum n) (team side)
};

struct SaidMessage {  // one (say) of this cycle, delivered in this cycle's perceptors
  AgentSlot speaker;
  std::string message;
};

struct RefereeState {
  PlayMode playMode = PlayMode::BeforeKickOff;
  Cycle gameCycles = 0;      // game time in cycles; frozen in BeforeKickOff and GameOver
  Cycle modeStartCycle = 0;  // server cycle of the last play-mode change
  int half = 1;
  int scoreLeft = 0, scoreRight = 0;
  std::string teamNames[2];  // [0] left (first team to init), [1] right
  Side firstHalfKickOff = Side::Left;
  Side nextKickOff = Side::Left;
  std::optional<AgentSlot> lastTouch;
  Side lastTouchSide = Side::Unknown;
  Cycle stuckSince = -1;  // first cycle the ball was pinned by both teams; -1 when free
  Eigen::Vector2d stuckAnchor_m = Eigen::Vector2d::Zero();  // ball position at stuckSince
  // Who took the last indirect restart (kick-off, free kick) while no one else has touched the
  // ball since; kickerLeftBall once a step passed without the kicker touching it.
  std::optional<AgentSlot> indirectKicker;
  bool kickerLeftBall = false;
};

struct WarningCounts {  // untrusted input, counted per kind (style-by-example 7.5)
  std::uint64_t malformedMessage = 0, unknownEffector = 0, oversizedMessage = 0;
  std::uint64_t badSay = 0, badBeam = 0, refusedInit = 0, commandWithoutBody = 0;
  std::uint64_t syncTimeout = 0, flood = 0, refusedConnection = 0;
};

class PhysicsWorld;  // sim/physics_world.h

// Owns the ODE world; copying yields an empty cache that the next step rebuilds.
class PhysicsCache {
 public:
  PhysicsCache();
  ~PhysicsCache();
  PhysicsCache(const PhysicsCache&);
  PhysicsCache& operator=(const PhysicsCache&);
  PhysicsCache(PhysicsCache&&) noexcept;
  PhysicsCache& operator=(PhysicsCache&&) noexcept;
  PhysicsWorld& world(const SimParams& params);

 private:
  std::unique_ptr<PhysicsWorld> world_;
};

struct SimState {
  Cycle cycle = 0;  // server cycles since start; server time = cycle * cycle_s
  BallBody ball;
  std::vector<AgentBody> agents;
  RefereeState referee;
  Rng rng{1};
  WarningCounts warnings;
  std::vector<SaidMessage> said;
  PhysicsCache physics;
};

struct AgentCommand {  // what one agent sent for this cycle
  AgentSlot agent = 0;
  std::vector<protocol::Effector> effectors;
};

// A fresh match with the given seed.
SimState makeSimState(const SimParams& params, std::uint64_t seed);
// A new connection: the slot exists at once, the body only after (scene ...).
AgentSlot addAgent(SimState& state);
void removeAgent(SimState& state, AgentSlot slot);

StepEvents step(const SimParams& params, SimState& state, std::span<const AgentCommand> commands);
// The same step written over `out` (its storage reused, with `storage`'s): the same events and
// percepts as the form above gives.
void step(const SimParams& params, SimState& state, std::span<const AgentCommand> commands,
          StepEvents& out, PerceptStorage& storage);

// Server and game time as the wire prints them.
double serverTime_s(const SimParams& params, const SimState& state);
double gameTime_s(const SimParams& params, const SimState& state);
// FNV-1a over the plain state, bit for bit (doubles by their bytes): the determinism check.
std::uint64_t stateHash(const SimState& state);

}  // namespace scorpius::sim
