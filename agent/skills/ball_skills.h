#pragma once
// The paper's actions with the ball (§II.B.1) as orders for KickToSkill: shoot (the chosen goal
// target at full power), pass (the receiver with the DM's power and elevation), dribble (a
// short push in the dribble direction), clear ball (full power, lifted, towards the direction
// that leaves the most room to the opponents, forward half only).

#include "agent/decide/agent_params.h"
#include "agent/skills/kick_to_skill.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

// nullopt when the DM found no target.
// The shot's bearing tolerance comes from the room between its target and the nearer post.
[[nodiscard]] std::optional<KickToOrder> shootOrder(const WorldModel& wm, const ShootTrace& shoot,
                                                    const AgentParams& p);
[[nodiscard]] std::optional<KickToOrder> passOrder(const PassTrace& pass);
[[nodiscard]] KickToOrder dribbleOrder(const WorldModel& wm, double direction_rad,
                                       const AgentParams& p);
[[nodiscard]] KickToOrder clearOrder(const WorldModel& wm, const AgentParams& p);

}  // namespace scorpius::agent
