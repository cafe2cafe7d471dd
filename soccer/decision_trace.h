#pragma once
// DecisionTrace: what one agent decided in one cycle and why (B-Human's ActivationGraph plus
// magma's ordered checks). Plain data written by agent/, read by overlays/ and protocol/ (the
// trace wire/file format). Every position is in the FIELD frame (the monitor's: origin at the
// centre spot, +x towards the right team's goal), whatever side the agent plays on, so an
// overlay can draw it without knowing the agent's side. Angles are field-frame radians.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "soccer/frame.h"
#include "soccer/side.h"

namespace scorpius {

using Cycle = std::int64_t;  // agent cycles of 0.02 s since the agent connected

enum class PassType : std::uint8_t { Secure, Normal, Risky };  // paper §II.B.1 "Pass"

constexpr std::string_view passTypeName(PassType t) {
  switch (t) {
    case PassType::Secure:
      return "Secure";
    case PassType::Normal:
      return "Normal";
    case PassType::Risky:
      return "Risky";
  }
  return "Secure";
}

// Why a decision maker said no (or Accepted when it said yes). One table for all makers, so
// overlays can dim refused candidates with a legible reason.
enum class Refusal : std::uint8_t {
  Accepted,
  NotEvaluated,
  NoBall,               // the ball's position is unknown or too old
  TooFar,               // the target needs more than MaxKickForce
  TooSteep,             // the minimum elevation exceeds MaxKickDegree
  GoalieFaster,         // shoot to goal: dt <= 0
  OpponentFirstToBall,  // pass: t1 >= t2
  Intercepted,          // pass: some opponent has t(i) <= t1(i)
  ReceiverPressed,      // pass: the receiver's secure time is not met
  ReceiverUnknown,
  OpponentInCone,     // dribble: an opponent within SecureDribbleDistance in the cone
  NotNearestAfterT1,  // dribble: someone else is nearer the ball after t1
  NoCandidate,        // mark: no unmarked opponent in the strategic area
};

constexpr std::string_view refusalName(Refusal r) {
  constexpr std::array<std::string_view, 13> kNames = {
      "Accepted",       "NotEvaluated",        "NoBall",      "TooFar",          "TooSteep",
      "GoalieFaster",   "OpponentFirstToBall", "Intercepted", "ReceiverPressed", "ReceiverUnknown",
      "OpponentInCone", "NotNearestAfterT1",   "NoCandidate"};
  return kNames[static_cast<std::size_t>(r)];
}

// DM "shoot to a position" (paper §III, Fig. 3) for one target.
struct ShootToPositionTrace {
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
  bool ok = false;
  Refusal refusal = Refusal::NotEvaluated;
  double distance_m = 0.0;        // ball to target
  double minElevation_rad = 0.0;  // lowest elevation clearing the opponents on the path
  double elevation_rad = 0.0;     // chosen, in [minElevation, MaxKickDegree]
  double power = 0.0;             // kick power (wire units), <= MaxKickForce when ok
  double launchSpeed_mps = 0.0;
  double arrivalSpeed_mps = 0.0;
};

// DM "shoot to goal" (paper §III, Fig. 4): dt = Tg - (Tb + Tr) per quantised goal target.
struct ShootTargetTrace {
  bool ok = false;  // shot possible and dt > the accepted minimum
  Refusal refusal = Refusal::NotEvaluated;
  ShootToPositionTrace shot;
  // At the path point where the goalie is soonest relative to the ball (the goal line when
  // there is no goalie), so that dt = Tg - (Tb + Tr) holds for the numbers shown.
  double Tg_s = 0.0;  // goalie's time to reach that point (reaction included)
  double Tb_s = 0.0;  // ball's time to that point at full power (kick delay included)
  double Tr_s = 0.0;  // our time to get behind the ball and kick
  double dt_s = 0.0;  // Tg - (Tb + Tr); > 0 means the shot beats the goalie
  PlayerId goalie;    // unum 0 when no goalie is known (empty goal)
  // Ball-centre height wanted over the goal line: 0 for a ground target, else an aerial one
  // (the elevation that gets it there is shot.elevation_rad).
  double height_m = 0.0;
};

struct ShootTrace {
  bool evaluated = false;
  bool ok = false;
  int chosen = -1;  // index into targets, -1 when none
  std::vector<ShootTargetTrace> targets;
};

// One opponent's check on a pass path (paper §III: t(i) vs t1(i) at p(i), errors E1, E2).
struct PassOpponentTrace {
  PlayerId opponent;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();  // the critical point on the ball path
  double t_s = 0.0;   // opponent's time to reach p(i), reach enlarged by E1
  double t1_s = 0.0;  // ball's time to reach p(i), delayed by E2 (includes t1)
  bool intercepts = false;
};

struct PassCandidateTrace {
  PlayerId receiver;
  PassType type = PassType::Secure;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
  bool ok = false;
  Refusal refusal = Refusal::NotEvaluated;
  ShootToPositionTrace shot;
  double maxPassError_rad = 0.0;  // from the fuzzy pass-type engine (part 2); cone half-width
  double t1_s = 0.0;              // our time to get behind the ball (with the type's error)
  double t2_s = 0.0;              // nearest opponent's time to the ball
  double ballTime_s = 0.0;        // kick to arrival at the receiver
  double secureTime_s = 0.0;      // the type's Secure Time (t5 in Fig. 7a)
  double receiverMargin_s = 0.0;  // opponent's time to the receiver minus ball arrival
  double risk = 0.0;              // 0 safe .. 1 certain loss
  std::vector<PassOpponentTrace> opponents;
};

struct PassTrace {
  bool evaluated = false;
  int chosen = -1;  // index into candidates
  std::vector<PassCandidateTrace> candidates;
};

// DM "dribble" (paper §III, Fig. 7b).
struct DribbleTrace {
  bool evaluated = false;
  bool ok = false;
  Refusal refusal = Refusal::NotEvaluated;
  Eigen::Vector2d apex_m = Eigen::Vector2d::Zero();  // the cone's apex (the ball)
  double direction_rad = 0.0;
  double halfAngle_rad = 0.0;     // SecureDribbleAngle
  double secureDistance_m = 0.0;  // SecureDribbleDistance
  std::vector<PlayerId> opponentsInCone;
  double t1_s = 0.0;  // until the dribbled ball is slower than MaxBallControllableSpeed
  Eigen::Vector2d predictedBall_m = Eigen::Vector2d::Zero();
  PlayerId nearestAfterT1;
};

enum class MarkMode : std::uint8_t { Player, Ball };  // paper §II.B.2 "Mark"

struct MarkCandidateTrace {
  PlayerId opponent;
  Eigen::Vector2d pos_m = Eigen::Vector2d::Zero();
  bool alreadyMarked = false;
  double reachTime_s = 0.0;  // our time to the marking point
  double threat = 0.0;       // higher is more dangerous (closer to our goal, nearer the ball)
};

struct MarkTrace {
  bool evaluated = false;
  bool ok = false;
  Refusal refusal = Refusal::NotEvaluated;
  Eigen::Vector2d areaMin_m = Eigen::Vector2d::Zero();  // strategic area rectangle
  Eigen::Vector2d areaMax_m = Eigen::Vector2d::Zero();
  MarkMode mode = MarkMode::Player;
  PlayerId opponent;
  Eigen::Vector2d markPoint_m = Eigen::Vector2d::Zero();
  std::vector<MarkCandidateTrace> candidates;
};

// Phase 2 (filled by the strategy code): fuzzy strategy memberships and the checks it ran.
struct StrategyTrace {
  bool evaluated = false;
  std::array<double, 4> membership{};  // Danger, Careful, Attack, GoodToGoal
  int chosen = -1;                     // index into membership
  double crispOutput = 0.0;
  std::vector<std::string> firedRules;
  Eigen::Vector2d homePosition_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d areaMin_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d areaMax_m = Eigen::Vector2d::Zero();
};

// One named check of an ordered action-selection list (style-by-example.md §7.4).
struct CheckTrace {
  std::string name;
  bool applies = false;
  std::string reason;
};

// The skill that produced this cycle's commands and its CABSL state path.
struct SkillTrace {
  std::string skill;  // e.g. "Shoot"
  std::string state;  // e.g. "GoBehindBall"
  int stateCycles = 0;
};

struct DecisionTrace {
  PlayerId player;
  Cycle cycle = 0;
  double time_s = 0.0;  // game time of the percept the decision answered
  std::string action;   // e.g. "Shoot", "Pass", "Dribble", "Clear", "Mark", "Position"
  std::string reason;   // one line, e.g. "dt 0.41 s at target 3"

  // The agent's beliefs this cycle (field frame).
  Eigen::Vector2d selfPos_m = Eigen::Vector2d::Zero();
  BallState ball;
  double ballConfidence = 0.0;              // 0..1
  std::vector<Eigen::Vector2d> ballPath_m;  // predicted path, one point per pathStep_s
  double pathStep_s = 0.2;

  bool isNearestToBall = false;  // paper §IV.A
  int ballOwnership = -1;        // paper §IV.B: 1 ours, 0 theirs, -1 undetermined

  ShootTrace shoot;
  PassTrace pass;
  DribbleTrace dribble;
  MarkTrace mark;
  StrategyTrace strategy;
  std::vector<CheckTrace> checks;
  std::vector<SkillTrace> skills;  // outermost first
  std::string say;                 // the message said this cycle, empty if none
};

}  // namespace scorpius
