#pragma once
// DM "pass" (paper §III, Fig. 7a). For a receiver and a pass type (chosen by the fuzzy pass-type
// engine of part 2, which also gives the Max Allowed Pass Error):
//   1. can we shoot to the receiver (canShootToPosition with the type's arrival speed)?
//   2. t1 (our time behind the ball, with the type's behind error) < t2 (nearest opponent's
//      time to the ball)?
//   3. for every opponent i, at the critical point p(i) of the ball path: t1(i) < t(i), where
//      t(i) is its time to p(i) with its reach enlarged by E1 (and by the lateral slack of the
//      allowed pass error), t1(i) the ball's time to p(i) delayed by E2; a ball higher than
//      maxInterceptHeight at p(i) passes over;
//   4. the receiver keeps the ball for the type's Secure Time before any opponent arrives.

#include <functional>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

struct PassRequest {
  PassType type = PassType::Secure;
  double maxPassError_rad = 0.0;  // paper "Max Allowed Pass Error"
};

[[nodiscard]] PassCandidateTrace canPass(const WorldModel& wm, const PlayerBelief& receiver,
                                         const PassRequest& request, const AgentParams& p);

// All teammates in range as candidates, each with the request `choose` gives for it; chosen is
// the accepted candidate with the least risk (the most forward one on a tie).
using PassChooser = std::function<PassRequest(const PlayerBelief& receiver)>;
[[nodiscard]] PassTrace evaluatePasses(const WorldModel& wm, const PassChooser& choose,
                                       const AgentParams& p);

}  // namespace scorpius::agent
