#pragma once
// Phase 2 action selection (paper §IV, Fig. 10) as two ordered lists of named, pure checks
// (style-by-example.md §7.4). With the ball: Shoot if a goal target has dt > 0, else Pass
// (PassToShooter first for the full team: a receiver who will have a shot, attack_play.h;
// then the phase-1 pass DM, whose candidates carry the fuzzy pass type), else ShootAnyway
// (full team, near their goal, a keeper who leaves the mouth open), else Dribble if the
// dribble DM found the cone safe, else Clear.
// Without the ball: Intercept if we are our team's nearest player to the ball (§IV.A), else Run
// (the full team's attackers to their finishing spots, attack_play.h), else Mark (only while
// the other team owns the ball, paper IV.B: ours or loose, the others stay free), else go
// to the strategic Position. selectAction runs the list in order, records every check it tried and
// stops at the first that applies.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "agent/decide/phase1.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

enum class PlayAction : std::uint8_t {
  Shoot,
  Pass,
  Dribble,
  Clear,
  Intercept,
  Mark,
  Position,
  Run
};

[[nodiscard]] std::string_view playActionName(PlayAction a);

// What the checks read; all verdicts of phase 1 are already in `phase1`.
struct SelectionInputs {
  const WorldModel& wm;
  const Phase1Result& phase1;
  bool hasBall = false;        // we are the one to play the ball this cycle
  bool nearestToBall = false;  // our team's nearest player to the controllable ball point
  bool dribbleEnabled = true;  // ablation switches (TeamConfig)
  bool markingEnabled = true;
  bool indirectRestart = false;  // our kick-off or free kick: pass (or clear), never shoot
                                 // or dribble (no direct goal, no second touch)
  // The full team's attacking pass (attack_play.h); off for the baseline.
  bool attackEnabled = false;
  int shotPassCandidate = -1;  // PassTrace candidate whose receiver would have a shot
  std::string_view shotPassReason{};
  bool hasRunSpot = false;       // an attacker's finishing spot applies (attack_play.h)
  int blockedShotTarget = -1;    // GoodToGoal: the keeper's slowest target (ShootAnyway)
  bool keeperCoversGoal = true;  // their keeper's reach spans the mouth (attack_play.h)
  bool theirBall = true;         // ball ownership (paper IV.B) is theirs: only then we mark
};

struct Verdict {
  bool applies = false;
  std::string reason;  // one line, with the numbers that decided it
};

struct Check {
  std::string_view name;
  PlayAction action;
  Verdict (*run)(const SelectionInputs&);
};

Verdict checkShoot(const SelectionInputs& in);
Verdict checkPassToShooter(const SelectionInputs& in);
Verdict checkPass(const SelectionInputs& in);
Verdict checkDribble(const SelectionInputs& in);
Verdict checkShootAnyway(const SelectionInputs& in);
Verdict checkClear(const SelectionInputs& in);
Verdict checkIntercept(const SelectionInputs& in);
Verdict checkRun(const SelectionInputs& in);
Verdict checkMark(const SelectionInputs& in);
Verdict checkPosition(const SelectionInputs& in);

// Fig. 10, in priority order.
inline constexpr std::array<Check, 6> kWithBall{{
    {"Shoot", PlayAction::Shoot, &checkShoot},
    {"PassToShooter", PlayAction::Pass, &checkPassToShooter},
    {"Pass", PlayAction::Pass, &checkPass},
    {"ShootAnyway", PlayAction::Shoot, &checkShootAnyway},
    {"Dribble", PlayAction::Dribble, &checkDribble},
    {"Clear", PlayAction::Clear, &checkClear},
}};
inline constexpr std::array<Check, 4> kWithoutBall{{
    {"Intercept", PlayAction::Intercept, &checkIntercept},
    {"Run", PlayAction::Run, &checkRun},
    {"Mark", PlayAction::Mark, &checkMark},
    {"Position", PlayAction::Position, &checkPosition},
}};

struct Selection {
  PlayAction action = PlayAction::Position;
  std::string reason;
};

// Runs kWithBall when in.hasBall, else kWithoutBall; appends one CheckTrace per check tried.
// The last check of each list always applies, so a selection is always made.
Selection selectAction(const SelectionInputs& in, std::vector<CheckTrace>& checks);

}  // namespace scorpius::agent
