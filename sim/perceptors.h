#pragma once
// The perceptor stage of step(): time, GS, hear, AgentState and See for every agent with a body,
// in the server's formats (simspark-protocols.md sections 4.3-4.6, 5.3 and 5.5.7). Vision uses
// the static, world-aligned camera of the sphere body turned by pan and tilt; it also reports
// other players, which the 0.7.3 sphere body could not (docs/simulation.md).

#include <array>
#include <string_view>
#include <vector>

#include "sim/sim_state.h"

namespace scorpius::sim {

struct Landmark {
  std::string_view name;
  Eigen::Vector3d pos_m;
};
// Corner flags and goal-post tops of params.field (section 4.4 table).
std::array<Landmark, 8> landmarks(const SimParams& params);

// Builds this cycle's percepts (after the referee), one per agent with a body, by slot.
std::vector<AgentPercept> buildPercepts(const SimParams& params, SimState& state);
// The same percepts written over `out`, reusing its storage and `storage`'s (step_events.h).
void buildPercepts(const SimParams& params, SimState& state, std::vector<AgentPercept>& out,
                   PerceptStorage& storage);

// Camera-relative polar coordinates of a world point seen from `agent` (no noise), degrees.
protocol::Polar polarOf(const AgentBody& agent, const Eigen::Vector3d& point_m);
bool inViewCone(const SimParams& params, const protocol::Polar& pol);

}  // namespace scorpius::sim
