#include "sim/sim_params.h"

#include <cmath>
#include <optional>

namespace scorpius::sim {
namespace {

struct Checker {
  std::optional<Error> error;
  void positive(const char* name, double v) {
    if (!error && !(v > 0 && std::isfinite(v))) {
      error =
          Error{std::string("SimParams.") + name + ": must be > 0 (is " + std::to_string(v) + ")"};
    }
  }
  void nonNegative(const char* name, double v) {
    if (!error && !(v >= 0 && std::isfinite(v))) {
      error =
          Error{std::string("SimParams.") + name + ": must be >= 0 (is " + std::to_string(v) + ")"};
    }
  }
  void ordered(const char* name, double lo, double hi) {
    if (!error && !(lo <= hi)) error = Error{std::string("SimParams.") + name + ": min > max"};
  }
};

void checkProfile(Checker& c, const ServerProfile& p) {
  c.positive("profile.effectorRadius_m", p.effectorRadius_m);
  c.nonNegative("profile.kick.margin_m", p.kick.margin_m);
  c.nonNegative("profile.kick.forcePerPower_N", p.kick.forcePerPower_N);
  c.positive("profile.kick.steps", p.kick.steps);
  c.ordered("profile.kick.power", p.kick.minPower, p.kick.maxPower);
  c.ordered("profile.kick.elevation", p.kick.minElevation_deg, p.kick.maxElevation_deg);
  c.nonNegative("profile.kick.powerSigma", p.kick.powerSigma);
  c.positive("profile.drive.maxPower", p.drive.maxPower);
  c.nonNegative("profile.drive.damping_per_s", p.drive.damping_per_s);
  c.nonNegative("profile.catch.margin_m", p.catching.margin_m);
  c.ordered("profile.pantilt.pan", p.panTilt.panMin_deg, p.panTilt.panMax_deg);
  c.ordered("profile.pantilt.tilt", p.panTilt.tiltMin_deg, p.panTilt.tiltMax_deg);
  c.positive("profile.vision.intervalCycles", p.vision.intervalCycles);
  c.positive("profile.vision.halfAngleH_deg", p.vision.halfAngleH_deg);
  c.positive("profile.vision.halfAngleV_deg", p.vision.halfAngleV_deg);
  c.positive("profile.agentStateIntervalCycles", p.agentStateIntervalCycles);
  c.positive("profile.hear.maxLength", p.hear.maxLength);
  c.nonNegative("profile.referee.kickOffWait_s", p.referee.kickOffWait_s);
}

}  // namespace

SimParams defaultSimParams() {
  return SimParams{};
}

Status validate(const SimParams& p) {
  Checker c;
  c.positive("world.cycle_s", p.world.cycle_s);
  c.nonNegative("world.gravity_mps2", p.world.gravity_mps2);
  c.positive("ball.radius_m", p.ball.radius_m);
  c.positive("ball.mass_kg", p.ball.mass_kg);
  c.nonNegative("ball.linearDrag_Nspm", p.ball.linearDrag_Nspm);
  c.nonNegative("ball.angularDrag_Nmsprad", p.ball.angularDrag_Nmsprad);
  c.nonNegative("ball.bounce", p.ball.bounce);
  c.positive("agent.radius_m", p.agent.radius_m);
  c.positive("agent.mass_kg", p.agent.mass_kg);
  c.positive("field.length_m", p.field.length_m);
  c.positive("field.width_m", p.field.width_m);
  c.positive("field.goalWidth_m", p.field.goalWidth_m);
  c.positive("field.goalDepth_m", p.field.goalDepth_m);
  c.positive("field.goalHeight_m", p.field.goalHeight_m);
  c.positive("rules.halfTime_s", p.rules.halfTime_s);
  c.positive("rules.maxPlayersPerTeam", p.rules.maxPlayersPerTeam);
  c.positive("maxMessageBytes", p.maxMessageBytes);
  checkProfile(c, p.profile);
  if (c.error) return *c.error;
  return Ok{};
}

}  // namespace scorpius::sim
