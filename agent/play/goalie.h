#pragma once
// The goalie's own ordered checks (unum 1, role goalie): Catch a moving ball inside our catch
// area, else Clear when the ball is in our penalty area and he is our nearest player, else
// Guard: stand on the goal line between the ball and the goal centre. He takes our goal kicks.

#include <array>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

enum class GoalieAction : std::uint8_t { Catch, Clear, Guard };

struct GoalieInputs {
  const WorldModel& wm;
  const AgentParams& params;
  bool nearestToBall = false;  // our team's nearest to the controllable ball point
  bool ourGoalKick = false;    // the goalie takes our goal kicks whoever is nearest
};

struct GoalieVerdict {
  bool applies = false;
  std::string reason;
};

struct GoalieCheck {
  std::string_view name;
  GoalieAction action;
  GoalieVerdict (*run)(const GoalieInputs&);
};

GoalieVerdict checkCatch(const GoalieInputs& in);
GoalieVerdict checkGoalieClear(const GoalieInputs& in);
GoalieVerdict checkGuard(const GoalieInputs& in);

inline constexpr std::array<GoalieCheck, 3> kGoalie{{
    {"Catch", GoalieAction::Catch, &checkCatch},
    {"Clear", GoalieAction::Clear, &checkGoalieClear},
    {"Guard", GoalieAction::Guard, &checkGuard},
}};

// Runs kGoalie in order, appending one CheckTrace per check tried; Guard always applies.
GoalieAction selectGoalieAction(const GoalieInputs& in, std::vector<CheckTrace>& checks,
                                std::string& reason);

// On the line 0.3 m in front of our goal line, at the y where the ball-to-goal-centre line
// crosses it, kept inside the posts (own-side frame).
[[nodiscard]] Eigen::Vector2d guardPoint(const WorldModel& wm);
// The same spot for a known ball (own-side frame); the opponents' keeper guards the mirror
// image, -guardPointFor(field, -ball), which the attack reads to time shots after a pass.
[[nodiscard]] Eigen::Vector2d guardPointFor(const FieldGeometry& field,
                                            const Eigen::Vector2d& ball);

}  // namespace scorpius::agent
