#pragma once
// AgentParams: every named constant of the team's part 1 (world model, skills, phase-1
// decision makers) with its default, unit and source. The shipped values live in ONE file,
// assets/params/agent.json, loaded once at start (loadAgentParams) and passed down; nothing
// reads them from a global. Paper names keep their spelling (MaxKickDegree, ...).

#include <numbers>
#include <string>
#include <string_view>

#include "soccer/ball_model.h"
#include "soccer/decision_trace.h"
#include "soccer/result.h"

namespace scorpius::agent {

inline constexpr double kPi = std::numbers::pi;

// The kick and drive of the body we play with. Defaults describe the embedded server's profile
// (assets/profiles/, sim/server_profile.h: 0.0232 N per power unit for 10 steps of 0.02 s on
// the 0.026 kg ball, scaled as simspark-protocols.md §5.5.3 measured for 0.7.3).
struct BodyParams {
  double kickSpeedPerPowerGround_mps = 0.160;  // rolling ball speed after the push, per power
  double kickSpeedPerPowerAir_mps = 0.172;     // airborne speed after the push, per power
  double maxKickForce = 100.0;                 // paper "MaxKickForce", power units (server clamp)
  double maxKickDegree_rad = kPi / 4;          // paper "MaxKickDegree": highest elevation we use
  double kickReach_m = 0.332;                  // sphere 0.22 + ball 0.042 + margin 0.07 (§5.5.2)
  double kickDelay_s =
      0.16;  // command to ball at full speed: 3 cycles (§5.5.3) + half the 0.2 s push
  double radius_m = 0.22;              // sphere radius (§5.3)
  double maxSpeed_mps = 3.41;          // drive terminal speed at power 100 (§5.5.4)
  double driveTimeConstant_s = 0.665;  // first-order drive response (§5.5.4)
  double maxDrivePower = 100.0;        // drive vector length clamp (§5.5.4)
  double catchReach_m = 1.062;         // 0.22 + 0.042 + margin 0.8 (§5.5.5)
  double catchAreaDepth_m = 1.8;       // the ball must be this near our goal line (§5.5.5)
  double catchAreaHalfWidth_m = 3.0;   // ... and this near the centre line of the goal
  double maxPanAngle_rad = kPi / 2;    // paper "MaxPanAngle": 90 deg per command (§5.5.6)
  double maxTiltAngle_rad = kPi / 18;  // 10 deg per command (§5.5.6)
  double viewHalfAngle_rad = kPi / 2;  // static vision cone half-angle (§5.5.7)
};

// Time models of other players (paper §III: "move ... with their MaxSpeed").
struct PlayerTimeParams {
  double reaction_s = 0.1;            // before an opponent reacts to a kick
  double opponentReach_m = 0.35;      // centre distance at which an opponent takes the ball
  double goalieReach_m = 1.06;        // the goalie catches within this (catch reach)
  double maxInterceptHeight_m = 0.5;  // a ball higher than this passes over a sphere
};

struct ShootParams {
  int goalTargets = 7;             // paper: the goal quantised into n positions
  double postMargin_m = 0.15;      // keep targets this far inside the posts
  double minDt_s = 0.0;            // accept a target when dt > this
  double behindDistance_m = 0.24;  // horizontal centre distance behind the ball to kick from
  double alignTolerance_rad =
      kPi / 120;                      // kick when self->ball is this close to the target bearing
  double shotArrivalSpeed_mps = 2.0;  // least speed wanted when the ball crosses the line
  // Heights per lateral target: the ground, then aerial targets evenly from lowestAerial_m up
  // to goalHeight - crossbarMargin_m (ball centre over the goal line); 1 = ground only.
  int heightTargets = 3;
  double lowestAerial_m = 0.45;    // a lower aerial ball is as easy to catch as a ground one
  double crossbarMargin_m = 0.15;  // keep aerial targets this far under the crossbar
};

struct PassTypeParams {
  double E1_m = 0.5;              // paper E1: opponent reach enlarged by this much
  double E2_s = 0.1;              // paper E2: ball time delayed by this much
  double secureTime_s = 0.5;      // paper "Secure Time" (t5 in Fig. 7a)
  double behindError_m = 0.2;     // paper factor 3: max error getting behind the ball
  double arrivalSpeed_mps = 1.0;  // ball speed wanted at the receiver
};

struct PassParams {
  PassTypeParams secure{0.5, 0.2, 0.5, 0.1, 2.0};
  PassTypeParams normal{0.3, 0.1, 0.3, 0.2, 2.5};
  PassTypeParams risky{0.0, 0.0, 0.1, 0.3, 3.0};
  double pathStep_m = 0.5;        // spacing of the points p(i) checked along the ball path
  double maxPassDistance_m = 20;  // receivers farther away are not candidates

  [[nodiscard]] const PassTypeParams& of(PassType t) const {
    return t == PassType::Secure ? secure : (t == PassType::Normal ? normal : risky);
  }
};

struct DribbleParams {
  double secureDribbleAngle_rad = kPi / 6;    // paper "SecureDribbleAngle": cone half-angle
  double secureDribbleDistance_m = 2.0;       // paper "SecureDribbleDistance"
  double maxBallControllableSpeed_mps = 0.8;  // paper "MaxBallControllableSpeed"
  double dribbleKickPower = 12.0;             // a short push: about 1.9 m/s
};

struct MarkParams {
  double markSecureDistance_m = 1.0;  // paper "MarkSecureDistance"
  double markedRadius_m = 1.2;        // an opponent with a teammate this close counts as marked
};

struct ClearParams {
  double clearPower = 100.0;            // clear with full power
  double clearElevation_rad = kPi / 9;  // lift it over nearby players
  int directions = 9;                   // candidate directions over the forward half
};

struct WorldParams {
  double ballAlpha = 0.6;  // alpha-beta gains of the ball filter
  double ballBeta = 0.3;
  double playerAlpha = 0.5;  // ... of the player filters
  double playerBeta = 0.2;
  double selfAlpha = 0.7;  // ... of our own position (landmark fixes)
  double selfBeta = 0.3;
  double confidenceHalfLife_s = 1.0;  // confidence halves every this long unseen
  double forgetAfter_s = 6.0;         // beliefs older than this are dropped
  double heardConfidence = 0.6;       // confidence of a belief filled from a hear message
  double maxBallSpeed_mps = 25.0;     // faster estimates are measurement noise
  double maxPlayerSpeed_mps = 5.0;
};

struct SayParams {
  int saySlots = 11;             // cycles between two messages of one player (unum slot)
  double alertDistance_m = 9.0;  // goalie alerts about opponents this close to our goal
  int maxAlertOpponents = 3;     // fits 20 characters
};

// How a player plays the ball and keeps his orders (agent/play/player_brain.cpp).
struct PlayParams {
  double withBallDistance_m = 2.0;   // nearest and this close: play the ball (Fig. 10)
  double beamTolerance_m = 0.2;      // beam again only when farther than this from the spot
  double baselinePassError_m = 0.8;  // pass_type.fll "Medium": the Normal type's error
  // A started kick keeps its order this long (or until done, or the ball moves off): the
  // verdicts flip from cycle to cycle and a changing target would never be lined up.
  int commitCycles = 150;
  double commitBallShift_m = 0.5;
  // The taker of an indirect restart keeps off the ball this long after his kick (a pass
  // reaches its receiver well within it).
  double indirectHold_s = 2.0;
};

// The full team's attacking play (agent/play/attack_play.h; the baseline has none of it).
struct AttackParams {
  double controlTime_s = 0.3;  // after the ball arrives, until the receiver can kick
  double moveShare = 0.6;      // of MaxSpeed that a player starting from rest averages
  double runFromX_m = 4.0;     // ball beyond this (own-side frame): attackers take their spots
  double spotDepth_m = 2.5;    // the spot's distance from their goal line
  double spotOffsetY_m = 1.5;  // and from the goal's centre line
  // GoodToGoal, no shot with dt > 0 and no pass, a keeper who leaves the mouth open: shoot at
  // his slowest target from this near their goal rather than dribble or clear (0: off)
  double shootAnyway_m = 12.0;
};

struct AgentParams {
  ball::BallModelParams ballModel;
  BodyParams body;
  PlayerTimeParams players;
  ShootParams shoot;
  PassParams pass;
  DribbleParams dribble;
  MarkParams mark;
  ClearParams clear;
  WorldParams world;
  SayParams say;
  PlayParams play;
  AttackParams attack;
};

// Reads assets/params/agent.json (or any file of that shape): an object of sections, each an
// object of keys holding {"value": number, "comment": text}. Keys ending in _deg are converted
// to the _rad fields. Every key of AgentParams must be present and no other; errors are one
// line naming the file and the key ("agent.json: dribble.secureDribbleAngle_deg: ...").
Result<AgentParams> parseAgentParams(std::string_view json, std::string_view source);
Result<AgentParams> loadAgentParams(const std::string& path);

// The defaults as the file format (the shipped file is checked against this in a test).
std::string writeAgentParams(const AgentParams& params);

}  // namespace scorpius::agent
