#pragma once
// StepEvents: what one step produced, as a value in a deterministic order (Box2D-style events):
// referee events in the order they happened, and one perceptor message per agent with a body.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "protocol/agent_perceptors.h"
#include "soccer/play_mode.h"
#include "soccer/side.h"

namespace scorpius::sim {

enum class EventKind : std::uint8_t {
  PlayModeChange,  // mode = the new mode
  Goal,            // side = the scoring team
  Touch,           // agent touched the ball (first contact of a touch)
  Kick,            // agent's kick took effect
  Catch,           // goalie caught the ball
  BallOut,         // the ball left the field; mode = the restart that follows
  AgentJoined,     // init accepted
  AgentRefused,    // init refused (team full, third team, unum taken)
  DoubleTouch,     // side/agent = the kicker who touched again; a free kick for the other side
  IndirectGoal,    // ball in the goal straight from an indirect restart: no goal, goal kick
};

struct SimEvent {
  EventKind kind = EventKind::PlayModeChange;
  std::int64_t cycle = 0;
  PlayMode mode = PlayMode::BeforeKickOff;
  Side side = Side::Unknown;
  std::size_t agent = 0;  // AgentSlot where it applies
};

struct AgentPercept {
  std::size_t agent = 0;  // AgentSlot
  protocol::Percept percept;
};

struct StepEvents {
  std::vector<SimEvent> events;
  std::vector<AgentPercept> percepts;  // by slot, ascending
};

// What step() reuses from cycle to cycle when a caller keeps it (MatchServer does): each slot's
// Vision between its vision cycles, when its percept has none, so that the lists of a percept
// are allocated once per match instead of every cycle. Holds no state of the match.
struct PerceptStorage {
  std::vector<protocol::Vision> visions;  // by slot
};

}  // namespace scorpius::sim
