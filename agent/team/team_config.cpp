#include "agent/team/team_config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

namespace scorpius::agent {
namespace {

constexpr double kBallRadius_m = 0.042;           // ball.rsg
constexpr double kCalibratedKickImpulse = 0.232;  // N x steps of the embedded profile (agent.json)
constexpr double kRadPerDeg = kPi / 180.0;

// One number of the profile; the error names the file and the key path.
Result<double> number(const nlohmann::json& root, std::string_view source, const char* group,
                      const char* key) {
  const auto g = root.find(group);
  if (g != root.end() && g->is_object()) {
    const auto v = g->find(key);
    if (v != g->end() && v->is_number()) return v->get<double>();
  }
  return Error{std::string(source) + ": " + group + "." + key + " missing or not a number"};
}

}  // namespace

Result<BodyParams> bodyForServerProfile(std::string_view profileJson, std::string_view source,
                                        const BodyParams& base) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(profileJson);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{std::string(source) + ": " + e.what()};
  }
  if (!root.is_object()) return Error{std::string(source) + ": not a JSON object"};
  struct Key {
    const char* group;
    const char* key;
    double value = 0.0;
  };
  Key keys[] = {{"kick", "forcePerPower_N"},
                {"kick", "steps"},
                {"kick", "margin_m"},
                {"kick", "maxPower"},
                {"kick", "maxElevation_deg"},
                {"drive", "accelPerPower_mps2"},
                {"drive", "damping_per_s"},
                {"drive", "maxPower"},
                {"catch", "margin_m"},
                {"catch", "areaDepth_m"},
                {"catch", "areaHalfWidth_m"},
                {"pantilt", "maxDeltaPan_deg"},
                {"pantilt", "maxDeltaTilt_deg"},
                {"body", "radius_m"}};
  for (Key& k : keys) {
    auto v = number(root, source, k.group, k.key);
    if (!v) return v.error();
    k.value = v.value();
  }
  const auto effector = root.find("effectorRadius_m");
  if (effector == root.end() || !effector->is_number()) {
    return Error{std::string(source) + ": effectorRadius_m missing or not a number"};
  }
  const double reachBase = effector->get<double>() + kBallRadius_m;
  const auto [force, steps, kickMargin, kickMax, kickElev, accel, damping, driveMax, catchMargin,
              areaDepth, areaHalfWidth, pan, tilt, radius] = keys;
  if (!(damping.value > 0.0) || !(force.value * steps.value > 0.0)) {
    return Error{std::string(source) + ": drive.damping_per_s and the kick impulse must be > 0"};
  }
  BodyParams b = base;
  const double kickScale = force.value * steps.value / kCalibratedKickImpulse;
  b.kickSpeedPerPowerGround_mps = base.kickSpeedPerPowerGround_mps * kickScale;
  b.kickSpeedPerPowerAir_mps = base.kickSpeedPerPowerAir_mps * kickScale;
  b.maxKickForce = kickMax.value;
  b.maxKickDegree_rad = std::min(base.maxKickDegree_rad, kickElev.value * kRadPerDeg);
  b.kickReach_m = reachBase + kickMargin.value;
  b.maxSpeed_mps = accel.value * driveMax.value / damping.value;
  b.driveTimeConstant_s = 1.0 / damping.value;
  b.maxDrivePower = driveMax.value;
  b.catchReach_m = reachBase + catchMargin.value;
  b.catchAreaDepth_m = areaDepth.value;
  b.catchAreaHalfWidth_m = areaHalfWidth.value;
  b.maxPanAngle_rad = pan.value * kRadPerDeg;
  b.maxTiltAngle_rad = tilt.value * kRadPerDeg;
  b.radius_m = radius.value;
  return b;
}

Result<BodyParams> loadBodyForServerProfile(const std::string& path, const BodyParams& base) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"server profile " + path + ": cannot open"};
  std::ostringstream text;
  text << in.rdbuf();
  return bodyForServerProfile(text.str(), "server profile " + path, base);
}

AgentParams withServerBody(AgentParams params, const BodyParams& body) {
  // The embedded profile gives agent.json's own reach up to rounding (0.22 + 0.042 + 0.8);
  // below this the goalie belief stays bit for bit agent.json's, and so do its matches.
  constexpr double kSameReach_m = 1e-9;
  const double shift = body.catchReach_m - params.body.catchReach_m;
  if (std::abs(shift) > kSameReach_m) params.players.goalieReach_m += shift;
  params.body = body;
  return params;
}

std::string_view teamKindName(TeamKind k) {
  return k == TeamKind::Scorpius ? "scorpius" : "baseline";
}

Result<TeamKind> parseTeamKind(std::string_view text) {
  if (text == "scorpius") return TeamKind::Scorpius;
  if (text == "baseline") return TeamKind::Baseline;
  return Error{"team kind '" + std::string(text) + "': expected scorpius or baseline"};
}

TeamConfig scorpiusTeam(std::string name, std::string assetDir) {
  TeamConfig c;
  c.name = std::move(name);
  c.kind = TeamKind::Scorpius;
  c.assetDir = std::move(assetDir);
  return c;
}

TeamConfig baselineTeam(std::string name, std::string assetDir) {
  TeamConfig c = scorpiusTeam(std::move(name), std::move(assetDir));
  c.kind = TeamKind::Baseline;
  c.switches = PlaySwitches{
      .strategy = false, .passType = false, .dribble = true, .marking = false, .say = false};
  return c;
}

}  // namespace scorpius::agent
