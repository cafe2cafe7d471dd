#pragma once
// Phase 1 of the paper's decision making (§III) in one call: every decision maker run on the
// same world model, their verdicts kept in the own-side frame for the skills, and a writer that
// puts them into the cycle's DecisionTrace in the field frame for the overlays.

#include "agent/decide/agent_params.h"
#include "agent/decide/can_pass.h"
#include "agent/strategy/field_rect.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

struct Phase1Inputs {
  FieldRect markArea;  // our strategic area (part 2's formation), own frame
  MarkMode markMode = MarkMode::Player;
  PassChooser choosePass;             // pass type per receiver; Secure for all when empty
  double dribbleDirection_rad = 0.0;  // own frame; 0 = towards their goal
};

struct Phase1Result {  // own-side frame
  ShootTrace shoot;
  PassTrace pass;
  DribbleTrace dribble;
  MarkTrace mark;
};

[[nodiscard]] Phase1Result runPhase1(const WorldModel& wm, const Phase1Inputs& in,
                                     const AgentParams& p);

// How far ahead a trace's predicted ball path reaches.
inline constexpr double kBallPathHorizon_s = 3.0;

// Player, time, beliefs (with the predicted ball path, one point per trace.pathStep_s over
// horizon_s; none for a negative horizon_s) and the phase-1 verdicts, all turned into the
// field frame.
void writePhase1Trace(DecisionTrace& trace, const WorldModel& wm, const Phase1Result& r,
                      const AgentParams& p, double horizon_s = kBallPathHorizon_s);

}  // namespace scorpius::agent
