#pragma once
// ServerProfile: the effector and perceptor scales of one server, loaded from
// assets/profiles/<name>.json. The embedded server runs with one; an agent reads the profile of
// the server it joins (the JSON keys are documented in docs/simulation.md). Degrees appear only
// where the wire uses degrees; every other unit is in the name.

#include <string>
#include <string_view>

#include "soccer/result.h"

namespace scorpius::sim {

struct KickProfile {                    // kickeffector.cpp; simspark-protocols.md section 5.5.3
  double margin_m = 0.07;               // kickable margin beyond both radii (custom RSG)
  double forcePerPower_N = 0.0232;      // embedded: about 16 m/s at power 100 (docs/simulation.md)
  double torqueFactor = 0.1;            // topspin torque = factor * F / 2pi (custom RSG)
  int steps = 10;                       // physics steps the force is applied (custom RSG)
  double minPower = 1, maxPower = 100;  // power clamp (kickeffector.cpp)
  double powerSigma = 0.4;              // N(0, 0.4) added to the power (custom RSG)
  double directionSigma_rad = 0.02;     // bearing noise (custom RSG)
  double minElevation_deg = 0, maxElevation_deg = 50;               // elevation clamp
  double elevationSigmaEnd_deg = 0.9, elevationSigmaMid_deg = 4.5;  // sigma at ends / middle
};

struct DriveProfile {                    // driveeffector.cpp; measured model of section 5.5.4
  double accelPerPower_mps2 = 0.0513;    // dv/dt per power unit (measured on 0.7.3)
  double damping_per_s = 1.505;          // dv/dt = a*P - d*v (measured on 0.7.3)
  double maxPower = 100;                 // the 3-D command vector is scaled down to this length
  double sigma = 0.005;                  // per-component multiplicative noise N(1, sigma)
  double batteryPerPowerStep = 9.72e-7;  // 4.2 N per power / 4 320 000 per step (custom RSG)
  double maxHeightAboveRadius_m = 0.01;  // drive pushes while centre z <= radius + this
};

struct CatchProfile {            // catcheffector.cpp; section 5.5.5
  double margin_m = 0.8;         // catchable margin beyond both radii (custom RSG)
  double areaDepth_m = 1.8;      // the ball must lie within this distance of the own goal line
  double areaHalfWidth_m = 3.0;  // ... and |y| <= this
};

struct PanTiltProfile {  // pantilteffector.cpp, RestrictedVisionPerceptor; section 5.5.6
  double maxDeltaPan_deg = 90, maxDeltaTilt_deg = 10;  // per-command clamp
  double sigma_deg = 0.25;                             // N(0, 0.25 deg) on each delta
  double panMin_deg = -180, panMax_deg = 180;          // custom RSG ranges
  double tiltMin_deg = -10, tiltMax_deg = 10;
};

struct VisionProfile {                              // restrictedvisionperceptor.cpp; section 5.5.7
  int intervalCycles = 3;                           // DESIGN.md section 3: vision every 3 cycles
  double halfAngleH_deg = 90, halfAngleV_deg = 90;  // static mode: |theta| <= H, |phi| <= V
  bool noise = true;                                // the class default; the custom RSG had it off
  double distSigmaPercent = 0.0965;                 // distance noise, percent of the distance
  double hSigma_deg = 0.1480, vSigma_deg = 0.1225;
  double calibration_m = 0.005;  // uniform +-, per axis, drawn once per agent
  double minDistance_m = 0.1;    // closer objects are dropped
  bool senseMyPos = true;        // (mypos x y z), own-side frame
  bool seePlayers = true;        // the 0.7.3 sphere body saw no other agents
};

struct HearProfile {    // soccerruleaspect.cpp, agentstate.cpp; section 4.6
  double range_m = 50;  // mAudioCutDist
  int maxLength = 20;   // mSayMsgSize
  int capacityMax = 2, capacityInc = 1, capacityDecay = 2;  // per listener and team, per cycle
};

struct RefereeProfile {
  bool autoKickOff = true;   // stock 0.7.3: false (a monitor must send kickOff)
  double kickOffWait_s = 2;  // BeforeKickOff -> KickOff after this much server time
};

struct BodyProfile {            // the sphere body of assets/scenes/sphere-agent.rsg (section 5.3)
  double radius_m = 0.22;       // SphereCollider and Sphere radius (SPADES AgentRadius)
  double mass_kg = 75;          // setSphereTotal (SPADES AgentMass)
  double linearDrag_Nspm = 12;  // DragController of the custom body
  double angularDrag_Nmsprad = 12;
  std::string materialLeft = "matLeft", materialRight = "matRight";  // team materials (3.7)
  std::string scene = "scenes/sphere-agent.rsg";  // relative to assets/; (scene /abs/path)
};

struct ServerProfile {
  std::string name = "embedded";
  std::string description;
  double effectorRadius_m = 0.22;  // radius the effectors use; 0.7.3 reads 1.0 (section 5.5.2)
  KickProfile kick;
  DriveProfile drive;
  CatchProfile catching;
  PanTiltProfile panTilt;
  VisionProfile vision;
  int agentStateIntervalCycles = 10;  // AgentState every 10 cycles (fixtures README 4.3)
  HearProfile hear;
  RefereeProfile referee;
  BodyProfile body;
  // Informational for agents: the server freezes resting bodies with ODE auto-disable
  // (section 5.5.2). The embedded server never does, whatever this says.
  bool freezesRestingBodies = false;
};

// Reads a profile; errors name the file and the key ("embedded.json: kick.steps: ...").
Result<ServerProfile> parseServerProfile(std::string_view json, std::string_view source);
Result<ServerProfile> loadServerProfile(const std::string& path);

}  // namespace scorpius::sim
