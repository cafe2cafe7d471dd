// parseAgentParams / writeAgentParams: the one table that binds the keys of
// assets/params/agent.json to the fields of AgentParams, with each key's meaning.

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/decide/agent_params.h"

namespace scorpius::agent {
namespace {

struct Entry {
  std::string section;
  std::string key;  // with its unit; "_deg" keys are stored in radians
  std::variant<double*, int*> field;
  std::string comment;
};

bool isDegrees(const std::string& key) {
  return key.ends_with("_deg");
}

void addPassType(std::vector<Entry>& t, const std::string& s, PassTypeParams& p) {
  t.push_back({s, "E1_m", &p.E1_m, "paper E1: opponent reach enlarged by this (m)"});
  t.push_back({s, "E2_s", &p.E2_s, "paper E2: ball time to p(i) delayed by this (s)"});
  t.push_back({s, "secureTime_s", &p.secureTime_s, "paper Secure Time t5 for the receiver"});
  t.push_back(
      {s, "behindError_m", &p.behindError_m, "paper factor 3: max error getting behind the ball"});
  t.push_back({s, "arrivalSpeed_mps", &p.arrivalSpeed_mps, "ball speed wanted at the receiver"});
}

void addBallAndBody(std::vector<Entry>& t, AgentParams& a) {
  auto& b = a.ballModel;
  t.push_back({"ballModel", "rollingDecay_per_s", &b.rollingDecay_per_s,
               "rolling decay k, ball-physics.md s3 measured 1.06"});
  t.push_back({"ballModel", "airDecay_per_s", &b.airDecay_per_s, "airborne drag c_lin/m, s1.2"});
  t.push_back({"ballModel", "restitution", &b.restitution, "measured first-bounce e, s3"});
  t.push_back({"ballModel", "minBounceSpeed_mps", &b.minBounceSpeed_mps,
               "slower impacts settle (ball.rsg)"});
  t.push_back({"ballModel", "impactKeep", &b.impactKeep, "5/7: horizontal kept at first contact"});
  t.push_back({"ballModel", "gravity_mps2", &b.gravity_mps2, "spark.rb gravity"});
  t.push_back({"ballModel", "restHeight_m", &b.restHeight_m, "resting ball centre height, s3"});
  t.push_back({"ballModel", "stoppedSpeed_mps", &b.stoppedSpeed_mps, "slower counts as stopped"});
  auto& y = a.body;
  t.push_back({"body", "kickSpeedPerPowerGround_mps", &y.kickSpeedPerPowerGround_mps,
               "rolling ball speed per kick power unit (embedded server profile)"});
  t.push_back({"body", "kickSpeedPerPowerAir_mps", &y.kickSpeedPerPowerAir_mps,
               "airborne ball speed per kick power unit (embedded server profile)"});
  t.push_back({"body", "maxKickForce", &y.maxKickForce, "paper MaxKickForce, kick power units"});
  t.push_back({"body", "maxKickDegree_deg", &y.maxKickDegree_rad,
               "paper MaxKickDegree: highest kick elevation we use"});
  t.push_back({"body", "kickReach_m", &y.kickReach_m, "centre distance within which kicks work"});
  t.push_back({"body", "kickDelay_s", &y.kickDelay_s, "command to first ball motion"});
  t.push_back({"body", "radius_m", &y.radius_m, "sphere agent radius"});
  t.push_back({"body", "maxSpeed_mps", &y.maxSpeed_mps, "paper MaxSpeed: drive terminal speed"});
  t.push_back({"body", "driveTimeConstant_s", &y.driveTimeConstant_s, "drive response tau"});
  t.push_back({"body", "maxDrivePower", &y.maxDrivePower, "drive vector length clamp"});
  t.push_back({"body", "catchReach_m", &y.catchReach_m, "goalie catch centre distance"});
  t.push_back({"body", "catchAreaDepth_m", &y.catchAreaDepth_m, "catch: ball this near our line"});
  t.push_back({"body", "catchAreaHalfWidth_m", &y.catchAreaHalfWidth_m, "catch: ball |y| within"});
  t.push_back({"body", "maxPanAngle_deg", &y.maxPanAngle_rad,
               "paper MaxPanAngle: pan change per command when searching"});
  t.push_back({"body", "maxTiltAngle_deg", &y.maxTiltAngle_rad, "tilt change per command"});
  t.push_back({"body", "viewHalfAngle_deg", &y.viewHalfAngle_rad, "vision cone half-angle"});
}

void addDecisions(std::vector<Entry>& t, AgentParams& a) {
  auto& p = a.players;
  t.push_back({"players", "reaction_s", &p.reaction_s, "opponent reaction time to a kick"});
  t.push_back({"players", "opponentReach_m", &p.opponentReach_m, "opponent takes the ball here"});
  t.push_back({"players", "goalieReach_m", &p.goalieReach_m, "goalie catches within this"});
  t.push_back({"players", "maxInterceptHeight_m", &p.maxInterceptHeight_m,
               "a ball higher than this passes over a sphere"});
  auto& s = a.shoot;
  t.push_back({"shoot", "goalTargets", &s.goalTargets, "paper n: quantised goal positions"});
  t.push_back({"shoot", "postMargin_m", &s.postMargin_m, "targets kept inside the posts"});
  t.push_back({"shoot", "minDt_s", &s.minDt_s, "accept a target when dt exceeds this"});
  t.push_back({"shoot", "behindDistance_m", &s.behindDistance_m, "stand this far behind"});
  t.push_back({"shoot", "alignTolerance_deg", &s.alignTolerance_rad,
               "least kick bearing tolerance; each order widens it to its room (shot: to the "
               "posts, pass: its allowed error)"});
  t.push_back({"shoot", "shotArrivalSpeed_mps", &s.shotArrivalSpeed_mps,
               "least ball speed at the goal line"});
  t.push_back({"shoot", "heightTargets", &s.heightTargets,
               "heights per lateral target: ground plus aerial ones under the crossbar"});
  t.push_back({"shoot", "lowestAerial_m", &s.lowestAerial_m, "lowest aerial target height"});
  t.push_back({"shoot", "crossbarMargin_m", &s.crossbarMargin_m,
               "aerial targets kept this far under the crossbar"});
  addPassType(t, "pass.secure", a.pass.secure);
  addPassType(t, "pass.normal", a.pass.normal);
  addPassType(t, "pass.risky", a.pass.risky);
  t.push_back({"pass", "pathStep_m", &a.pass.pathStep_m, "spacing of the points p(i)"});
  t.push_back({"pass", "maxPassDistance_m", &a.pass.maxPassDistance_m, "farthest receiver"});
  auto& d = a.dribble;
  t.push_back({"dribble", "secureDribbleAngle_deg", &d.secureDribbleAngle_rad,
               "paper SecureDribbleAngle: dribble cone half-angle"});
  t.push_back({"dribble", "secureDribbleDistance_m", &d.secureDribbleDistance_m,
               "paper SecureDribbleDistance"});
  t.push_back({"dribble", "maxBallControllableSpeed_mps", &d.maxBallControllableSpeed_mps,
               "paper MaxBallControllableSpeed"});
  t.push_back({"dribble", "dribbleKickPower", &d.dribbleKickPower, "kick power of a dribble"});
  t.push_back(
      {"mark", "markSecureDistance_m", &a.mark.markSecureDistance_m, "paper MarkSecureDistance"});
  t.push_back({"mark", "markedRadius_m", &a.mark.markedRadius_m, "teammate this close = marked"});
  t.push_back({"clear", "clearPower", &a.clear.clearPower, "kick power of a clearance"});
  t.push_back({"clear", "clearElevation_deg", &a.clear.clearElevation_rad, "clearance lift"});
  t.push_back({"clear", "directions", &a.clear.directions, "candidate clearance directions"});
}

void addWorldAndSay(std::vector<Entry>& t, AgentParams& a) {
  auto& w = a.world;
  t.push_back({"world", "ballAlpha", &w.ballAlpha, "alpha of the ball alpha-beta filter"});
  t.push_back({"world", "ballBeta", &w.ballBeta, "beta of the ball alpha-beta filter"});
  t.push_back({"world", "playerAlpha", &w.playerAlpha, "alpha of the player filters"});
  t.push_back({"world", "playerBeta", &w.playerBeta, "beta of the player filters"});
  t.push_back({"world", "selfAlpha", &w.selfAlpha, "alpha of our own position filter"});
  t.push_back({"world", "selfBeta", &w.selfBeta, "beta of our own position filter"});
  t.push_back({"world", "confidenceHalfLife_s", &w.confidenceHalfLife_s,
               "confidence halves every this long unseen"});
  t.push_back({"world", "forgetAfter_s", &w.forgetAfter_s, "older beliefs are dropped"});
  t.push_back({"world", "heardConfidence", &w.heardConfidence, "confidence of heard beliefs"});
  t.push_back({"world", "maxBallSpeed_mps", &w.maxBallSpeed_mps, "faster = measurement noise"});
  t.push_back({"world", "maxPlayerSpeed_mps", &w.maxPlayerSpeed_mps, "faster = noise"});
  t.push_back({"say", "saySlots", &a.say.saySlots, "cycles between one player's messages"});
  t.push_back({"say", "alertDistance_m", &a.say.alertDistance_m, "goalie alert radius"});
  t.push_back({"say", "maxAlertOpponents", &a.say.maxAlertOpponents, "opponents per alert"});
}

void addPlay(std::vector<Entry>& t, AgentParams& a) {
  auto& p = a.play;
  t.push_back({"play", "withBallDistance_m", &p.withBallDistance_m,
               "nearest and this close to the ball: play it (paper Fig. 10)"});
  t.push_back({"play", "beamTolerance_m", &p.beamTolerance_m, "beam again only when farther"});
  t.push_back({"play", "baselinePassError_m", &p.baselinePassError_m,
               "the baseline's one pass type error (pass_type.fll Medium)"});
  t.push_back(
      {"play", "commitCycles", &p.commitCycles, "a started kick keeps its order this long"});
  t.push_back(
      {"play", "commitBallShift_m", &p.commitBallShift_m, "or until the ball moves this far off"});
  t.push_back({"play", "indirectHold_s", &p.indirectHold_s,
               "an indirect restart's taker keeps off the ball this long"});
  auto& k = a.attack;
  t.push_back({"attack", "controlTime_s", &k.controlTime_s,
               "PassToShooter: after the ball arrives, until the receiver can kick"});
  t.push_back({"attack", "moveShare", &k.moveShare,
               "share of MaxSpeed a player starting from rest averages"});
  t.push_back({"attack", "runFromX_m", &k.runFromX_m,
               "ball beyond this x (own frame): attackers take their finishing spots"});
  t.push_back({"attack", "spotDepth_m", &k.spotDepth_m, "finishing spot: from their goal line"});
  t.push_back({"attack", "spotOffsetY_m", &k.spotOffsetY_m, "and from the goal's centre line"});
  t.push_back({"attack", "shootAnyway_m", &k.shootAnyway_m,
               "GoodToGoal, no shot or pass, their keeper leaves the mouth open: shoot at his "
               "slowest target from this near their goal, before a dribble (0: off)"});
}

std::vector<Entry> table(AgentParams& a) {
  std::vector<Entry> t;
  addBallAndBody(t, a);
  addDecisions(t, a);
  addWorldAndSay(t, a);
  addPlay(t, a);
  return t;
}

Error keyError(std::string_view source, const std::string& key, const std::string& what) {
  return Error{std::string(source) + ": " + key + ": " + what};
}

const nlohmann::json* lookup(const nlohmann::json& root, const std::string& section) {
  const nlohmann::json* node = &root;
  std::stringstream path(section);
  std::string part;
  while (std::getline(path, part, '.')) {
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
  }
  return node;
}

Status assign(const Entry& e, const nlohmann::json& item, std::string_view source) {
  const std::string name = e.section + "." + e.key;
  if (!item.is_object() || !item.contains("value") || !item["value"].is_number()) {
    return keyError(source, name, "expected {\"value\": number, \"comment\": text}");
  }
  const double v = item["value"].get<double>();
  if (!std::isfinite(v)) return keyError(source, name, "value is not finite");
  if (auto* d = std::get_if<double*>(&e.field)) {
    **d = isDegrees(e.key) ? v * std::numbers::pi / 180.0 : v;
  } else if (v != std::floor(v)) {
    return keyError(source, name, "expected an integer, found " + item["value"].dump());
  } else {
    *std::get<int*>(e.field) = static_cast<int>(v);
  }
  return Ok{};
}

// Unknown keys are errors: a misspelt key would otherwise leave its default in force unseen.
Status checkNoUnknownKeys(const nlohmann::json& root, const std::vector<Entry>& entries,
                          std::string_view source) {
  std::set<std::string> known;
  for (const auto& e : entries) known.insert(e.section + "." + e.key);
  std::vector<std::pair<std::string, const nlohmann::json*>> stack{{"", &root}};
  while (!stack.empty()) {
    auto [prefix, node] = stack.back();
    stack.pop_back();
    for (const auto& [k, v] : node->items()) {
      std::string name = prefix;
      if (!name.empty()) name += '.';
      name += k;
      if (k == "comment" || known.count(name)) continue;
      if (!v.is_object()) return keyError(source, name, "unknown key");
      stack.push_back({name, &v});
    }
  }
  return Ok{};
}

}  // namespace

Result<AgentParams> parseAgentParams(std::string_view json, std::string_view source) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(json);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{std::string(source) + ": byte " + std::to_string(e.byte) + ": not valid JSON"};
  }
  if (!root.is_object()) return Error{std::string(source) + ": expected a JSON object"};
  AgentParams params;
  const auto entries = table(params);
  for (const auto& e : entries) {
    const nlohmann::json* section = lookup(root, e.section);
    if (!section || !section->contains(e.key)) {
      return keyError(source, e.section + "." + e.key, "missing");
    }
    if (auto st = assign(e, (*section)[e.key], source); !st) return st.error();
  }
  if (auto st = checkNoUnknownKeys(root, entries, source); !st) return st.error();
  return params;
}

Result<AgentParams> loadAgentParams(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the agent parameter file"};
  std::stringstream text;
  text << in.rdbuf();
  return parseAgentParams(text.str(), path);
}

std::string writeAgentParams(const AgentParams& params) {
  AgentParams copy = params;
  nlohmann::ordered_json root;
  root["comment"] =
      "Agent parameters (docs/team.md). Units are in the key names; _deg keys are read as "
      "degrees and used in radians. Paper names: MaxKickForce, MaxKickDegree, MaxPanAngle, "
      "SecureDribbleAngle, SecureDribbleDistance, MaxBallControllableSpeed, MarkSecureDistance, "
      "E1/E2 and Secure Time per pass type.";
  for (const auto& e : table(copy)) {
    nlohmann::ordered_json* node = &root;
    std::stringstream path(e.section);
    std::string part;
    while (std::getline(path, part, '.')) node = &(*node)[part];
    if (auto* d = std::get_if<double*>(&e.field)) {
      const double v =
          isDegrees(e.key) ? std::round(**d * 180.0 / std::numbers::pi * 1e4) / 1e4 : **d;
      (*node)[e.key] = {{"value", v}, {"comment", e.comment}};
    } else {
      (*node)[e.key] = {{"value", *std::get<int*>(e.field)}, {"comment", e.comment}};
    }
  }
  return root.dump(2) + "\n";
}

}  // namespace scorpius::agent
