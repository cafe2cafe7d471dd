#pragma once
// The full team's attacking play (the strategy switch; the baseline has none of it). The
// keeper on his guard spot stops nearly every direct shot (docs/team.md), so goals need him
// moved: two rules that the paper's Attack / GoodToGoal strategies imply but do not spell out,
// each a named check or position with its verdict in the DecisionTrace (and a third,
// ShootAnyway, below).
// * PassToShooter: an accepted pass whose receiver will have a shot with dt > 0 once the ball
//   is at his feet, timed against the keeper on his way to where he will guard that ball and
//   the field opponents closing in. It goes before the safest pass.
// * Finishing spots: with the ball in the attacking third our attackers wait near the posts,
//   each on his own side, so the far one is a receiver the keeper cannot cover while he covers
//   the ball.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/strategy/formation.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

struct ShotPass {
  int candidate = -1;  // index into PassTrace::candidates; -1: no receiver would have a shot
  double dt_s = 0.0;   // the receiver's best shot margin
  std::string reason;  // one line for the check
};

// The world as the receiver of candidate c will see it when he can kick (own-side frame).
[[nodiscard]] WorldModel worldAfterPass(const WorldModel& wm, const PassCandidateTrace& c,
                                        const AgentParams& p, const AttackParams& a);

// The accepted candidate whose receiver's shot would have the largest dt > 0.
[[nodiscard]] ShotPass findShotPass(const WorldModel& wm, const PassTrace& pass,
                                    const AgentParams& p, const AttackParams& a);

// ShootAnyway: in GoodToGoal, when neither a shot with dt > 0, a pass nor a dribble is on,
// a shot at the target the keeper is slowest to (largest dt, refused GoalieFaster only) beats
// a clearance: he may fumble it, and our attackers wait at the posts for what he drops.
// Returns the target index, or -1 when the ball is farther than shootAnyway_m from their goal.
[[nodiscard]] int blockedShotTarget(const WorldModel& wm, const ShootTrace& shoot,
                                    const AttackParams& a);

// Whether their keeper on his guard spot reaches a ball just inside either post: his catch
// reach is at least half the goal width less the ball's radius. Only then do the attackers
// wait at their finishing spots for a cut-back (Run). Against a smaller keeper a direct shot
// is the better chance, and two attackers waiting at his line are two players short in
// midfield: on the paper's keeper (0.324 m) the runs cost about two goals a half
// (docs/results.md, the keeper study).
[[nodiscard]] bool keeperCoversGoal(const FieldGeometry& field, double goalieReach_m);

// An attacker's finishing spot while the ball is beyond runFromX_m, else nullopt (own frame).
[[nodiscard]] std::optional<Eigen::Vector2d> finishingSpot(const FieldGeometry& field,
                                                           const FormationSlot& slot,
                                                           const Eigen::Vector2d& ball,
                                                           const AttackParams& a);

}  // namespace scorpius::agent
