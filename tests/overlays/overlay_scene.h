#pragma once
// A hand-built moment with a known decision state, shared by the overlay tests and the
// benchmark: 22 sphere agents, left #10 at (2.6, 1.0) with the ball at (2.9, 1.0) choosing a secure
// pass to #7 (four candidates, two refused), a refused dribble (right #7 in the cone), five shoot
// targets (the chosen one with dt +0.41 s), the predicted ball path, marking, strategies of both
// teams (left Attack, right Careful), ownership 1 for the left and 0 for the right, and a say
// message.

#include <vector>

#include "overlays/roboviz_scene.h"
#include "soccer/decision_trace.h"
#include "soccer/frame.h"

namespace scorpius::overlays::testing {

Frame overlayFrame();
std::vector<DecisionTrace> overlayTraces();
// Where the ball went after the frame (for the actual-path line).
std::vector<Eigen::Vector3d> overlayActualPath();

}  // namespace scorpius::overlays::testing
