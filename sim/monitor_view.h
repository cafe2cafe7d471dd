#pragma once
// What monitors see of the simulation: a soccer::Frame (for in-process rendering) and the
// protocol::MonitorScene the RSG/RDS encoder writes (for TCP 3200 and sparkmonitor.log).

#include "protocol/monitor_encoder.h"
#include "sim/sim_state.h"
#include "soccer/frame.h"

namespace scorpius::sim {

// Agents with a body, in slot order (the server's connection order).
Frame frameOf(const SimParams& params, const SimState& state);
protocol::MonitorScene monitorSceneOf(const SimParams& params, const SimState& state);

}  // namespace scorpius::sim
