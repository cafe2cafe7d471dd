#pragma once
// SimParams: every constant of the embedded server, built once and then const (like mjModel).
// Each value names its unit and its source; values we designed point to docs/simulation.md.

#include <cstdint>
#include <string>

#include "sim/server_profile.h"
#include "soccer/field_geometry.h"
#include "soccer/result.h"

namespace scorpius::sim {

struct WorldParams {
  double cycle_s = 0.02;       // one physics step per cycle: spark.rb SetSimStep(0.02)
  double gravity_mps2 = 9.81;  // spark.rb
  double worldCfm = 1e-5;      // spark.rb
};

struct BallParams {  // data/rsg/agent/ball.rsg, naosoccersim.rb (ball-physics.md section 1)
  double radius_m = 0.042;
  double mass_kg = 0.026;                // solid sphere
  double linearDrag_Nspm = 0.01;         // DragController: F = -0.01 v
  double angularDrag_Nmsprad = 0.00005;  // DragController: T = -0.00005 w
  double bounce = 0.8;                   // ContactJointHandler
  double bounceMinVel_mps = 0.8;
  double softErp = 0.5, softCfm = 0.05;
};

struct AgentParams {            // SPADES-era sphere body (simspark-protocols.md sections 5.3, 7.2)
  double radius_m = 0.22;       // AgentRadius; the custom 0.7.3 body settled at z = 0.22
  double mass_kg = 75.0;        // AgentMass
  double groundSoftErp = 0.2;   // soccer.rsg ground ERP
  double groundSoftCfm = 1e-5;  // designed: soccer.rsg's 0.01 would sink 75 kg by 0.7 m
};

struct GoalParams {  // designed (docs/simulation.md): posts outside the 2.1 m mouth
  double postRadius_m = 0.05;
  double netThickness_m = 0.02;
  double netBounce = 0.1;  // the net absorbs most of the ball's speed
  // Coulomb friction of the ball on posts, bar and nets (designed; the ground keeps ODE's
  // infinite friction): finite, so a ball wedged between a post and the ground can slide free.
  double ballFriction = 0.5;
};

struct RuleParams {  // naosoccersim.rb (simspark-protocols.md section 6.4)
  double halfTime_s = 300;
  double goalPause_s = 3;
  double kickInPause_s = 1;
  double dropBall_s = 15;
  double freeKickDistance_m = 2.0;
  double freeKickMoveDist_m = 2.5;
  double beamNoiseXY_m = 0.05;
  double beamNoiseAngle_deg = 10;
  int maxPlayersPerTeam = 11;
  // Designed (docs/simulation.md section 5): spheres of both teams pinning a ball that has not
  // moved more than stuckBallMove_m for stuckBall_s are moved stuckClear_m away from it.
  double stuckBall_s = 5.0;
  double stuckBallMove_m = 0.5;
  double stuckClear_m = 1.0;
  // Kick-off and free-kick double touch and no direct goal from them (section 6.2).
  bool indirectRestartRules = true;
  double doubleTouchClear_m = 0.05;  // designed: the ball must get this far from the kicker
};

struct SimParams {
  WorldParams world;
  BallParams ball;
  AgentParams agent;
  GoalParams goal;
  FieldGeometry field;
  RuleParams rules;
  ServerProfile profile;
  int maxMessageBytes = 4096;  // designed: a sphere agent's reply is well under 200 bytes
};

// The embedded server with the embedded profile's built-in defaults.
SimParams defaultSimParams();
// Names the first bad field: "SimParams.ball.mass_kg: must be > 0 (is -1)".
Status validate(const SimParams& params);

}  // namespace scorpius::sim
