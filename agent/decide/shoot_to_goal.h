#pragma once
// DM "shoot to goal" (paper §III, Fig. 4): the goal mouth quantised into n lateral targets at
// several heights (the ground and aerial targets up to below the crossbar); for each, "shoot to
// position" at full power and dt = Tg - (Tb + Tr), where Tb is the ball's time to the point of
// its path the goalie reaches soonest relative to the ball, Tg the goalie's time to that point
// and Tr our time to get behind the ball. The goalie's reach is a sphere round its centre
// (catch reach inside the catch area, its body outside), so a high ball needs a smaller
// horizontal distance to be caught: top corners can beat a centred goalie. A positive dt beats
// the goalie.

#include <optional>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

// Tg when no goalie is known: the goal is empty, any reachable target scores.
inline constexpr double kNoGoalieTime_s = 99.0;

[[nodiscard]] ShootTrace shootToGoal(const WorldModel& wm, const AgentParams& p);

// The lowest kick elevation that brings a full-power kick from `ball` towards target_m (own
// frame) over target_m at height_m (ball centre) on its first flight; nullopt when no
// elevation up to MaxKickDegree does. Solved on the ball model's closed-form flight (rising
// part of height-at-the-line against elevation), not scanned. A ball that bounces before the
// line is no aerial target: the former 0.5-degree scan also took a later flight crossing the
// line at that height (long shots, 13-18 m), which the model predicts far worse.
[[nodiscard]] std::optional<double> elevationForHeight(const Eigen::Vector2d& ball,
                                                       const Eigen::Vector2d& target_m,
                                                       double height_m, const AgentParams& p);

}  // namespace scorpius::agent
