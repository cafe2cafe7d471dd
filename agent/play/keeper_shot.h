#pragma once
// ShootPastKeeper (the full team only, behind the strategy switch): a shot timed against how
// their keeper really plays rather than against the shoot DM's keeper, who may run anywhere.
// Both teams' keeper (goalie.h) stands on his guard spot, on the line from his goal's centre to
// the ball, and rushes the ball only when it is in his penalty area and he is his team's nearest;
// he catches whatever comes within his catch reach (1.062 m, a sphere round his centre) inside
// the catch area. So a shot scores when, over the ball's whole 3-D path to the line, the ball
// never comes within that sphere of where he will be: his position followed in time with the
// first-order drive (simspark-protocols.md §5.5.4), seeing the ball a reaction time late, while
// we get behind the ball (Tr) and while it flies.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/skills/kick_to_skill.h"
#include "agent/world/world_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {

// Fixed numbers of the check (agent/decide owns agent.json's sections, so these stay here).
struct KeeperShotParams {
  double maxDistance_m = 9.0;  // shots from farther out are not considered
  double margin_m = 0.0;       // least clearance beyond his reach: the kick's direction noise
  int lateralTargets = 15;     // from post to post, each this far inside: postMargin_m
  double postMargin_m = 0.045;
  double step_s = 0.02;  // one server cycle
};

struct KeeperShot {
  bool ok = false;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // on their goal line, own frame
  double height_m = 0.0;                               // ball centre over the line; 0: ground
  double elevation_rad = 0.0;
  double clearance_m = -1e9;  // least distance beyond his reach over the path (best target)
  int tried = 0;              // targets that reach the line under the bar inside the posts
  std::string reason;
};

// The least distance beyond his reach (catch reach in the catch area, the body elsewhere)
// between the ball on `path` (launched after wait_s) and their keeper, until the ball has
// covered distance_m; the keeper is moved by the model above. Negative: he gets it.
[[nodiscard]] double keeperClearance(const WorldModel& wm, const PlayerBelief& keeper,
                                     const ball::Trajectory& path, double distance_m, double wait_s,
                                     const AgentParams& p, const KeeperShotParams& k);

// The target with the largest clearance, ok when it exceeds margin_m and no field opponent
// stands on the low part of its path. nullopt-like (ok false) without a ball or a keeper.
[[nodiscard]] KeeperShot findKeeperShot(const WorldModel& wm, const AgentParams& p,
                                        const KeeperShotParams& k);

// The full-power kick at the chosen target and elevation.
[[nodiscard]] KickToOrder keeperShotOrder(const KeeperShot& s, const AgentParams& p);

}  // namespace scorpius::agent
