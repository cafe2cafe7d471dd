// Effector stage (effectors.h).

#include "sim/effectors.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scorpius::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double sideSign(const AgentBody& a) {
  return a.id.side == Side::Right ? -1.0 : 1.0;
}

bool beamAllowed(PlayMode m) {  // beameffector.cpp (section 4.5)
  return m == PlayMode::BeforeKickOff || m == PlayMode::GoalLeft || m == PlayMode::GoalRight;
}

void doScene(const SimParams& p, SimState& s, AgentSlot slot) {
  AgentBody& a = s.agents[slot];
  if (a.hasBody) return;
  a.hasBody = true;
  // Parked off the field, apart from each other, until init and beam place them.
  a.pos_m = {-p.field.halfLength() + 0.6 * static_cast<double>(slot % 48),
             -p.field.halfWidth() - 1.5, p.agent.radius_m};
  a.vel_mps.setZero();
  a.drive_N.setZero();  // starts at zero, unlike 0.7.3 (section 5.5.2)
}

int freeUnum(const SimParams& p, const SimState& s, Side side, int wanted) {
  auto taken = [&](int u) {
    return std::any_of(s.agents.begin(), s.agents.end(), [&](const AgentBody& o) {
      return o.connected && o.id.side == side && o.id.unum == u;
    });
  };
  if (wanted > 0) return wanted <= p.rules.maxPlayersPerTeam && !taken(wanted) ? wanted : -1;
  for (int u = 1; u <= p.rules.maxPlayersPerTeam; ++u) {
    if (!taken(u)) return u;
  }
  return -1;
}

void doInit(const SimParams& p, SimState& s, AgentSlot slot, const protocol::InitCommand& c,
            std::vector<SimEvent>& events) {
  AgentBody& a = s.agents[slot];
  auto& names = s.referee.teamNames;
  Side side = Side::Unknown;
  if (a.id.unum == 0 && !c.teamName.empty()) {
    if (names[0].empty() || names[0] == c.teamName) {
      side = Side::Left;
    } else if (names[1].empty() || names[1] == c.teamName) {
      side = Side::Right;
    }
  }
  const int unum = side == Side::Unknown ? -1 : freeUnum(p, s, side, c.unum);
  if (unum < 0) {
    ++s.warnings.refusedInit;
    events.push_back({EventKind::AgentRefused, s.cycle, s.referee.playMode, side, slot});
    return;
  }
  names[side == Side::Left ? 0 : 1] = c.teamName;
  a.id = {side, static_cast<std::uint8_t>(unum)};
  a.teamName = c.teamName;
  a.reportIdentity = true;
  const double sign = side == Side::Left ? -1.0 : 1.0;
  a.pos_m = {sign * 1.2 * unum, -p.field.halfWidth() - 0.5, p.agent.radius_m};
  a.vel_mps.setZero();
  const double cal = p.profile.vision.noise ? p.profile.vision.calibration_m : 0.0;
  for (int i = 0; i < 3; ++i) a.visionCalibration_m[i] = s.rng.uniform(-cal, cal);
  events.push_back({EventKind::AgentJoined, s.cycle, s.referee.playMode, side, slot});
}

void doBeam(const SimParams& p, SimState& s, AgentSlot slot, const protocol::BeamCommand& c) {
  AgentBody& a = s.agents[slot];
  if (a.id.unum == 0 || !beamAllowed(s.referee.playMode)) return;
  if (std::abs(c.x_m) > p.field.halfLength() || std::abs(c.y_m) > p.field.halfWidth()) {
    ++s.warnings.badBeam;
    return;
  }
  const double sign = sideSign(a);
  const double n = p.rules.beamNoiseXY_m;
  a.pos_m = {sign * c.x_m + s.rng.uniform(-n, n), sign * c.y_m + s.rng.uniform(-n, n),
             p.agent.radius_m};
  const double rot = c.rot_deg + s.rng.uniform(-1, 1) * p.rules.beamNoiseAngle_deg;
  a.heading_rad =
      std::remainder(rot * kDeg + (sign < 0 ? std::numbers::pi : 0.0), 2 * std::numbers::pi);
  a.vel_mps.setZero();
}

void doDrive(const SimParams& p, SimState& s, AgentSlot slot, const protocol::DriveCommand& c) {
  AgentBody& a = s.agents[slot];
  const auto& d = p.profile.drive;
  Eigen::Vector3d v(c.x, c.y, c.z);
  if (v.norm() > d.maxPower) v *= d.maxPower / v.norm();
  for (int i = 0; i < 3; ++i) v[i] *= s.rng.gaussian(1.0, d.sigma);
  const double sign = sideSign(a);
  v.x() *= sign;
  v.y() *= sign;
  a.drive_N = p.agent.mass_kg * d.accelPerPower_mps2 * v;
}

void doKick(const SimParams& p, SimState& s, AgentSlot slot, const protocol::KickCommand& c,
            std::vector<SimEvent>& events) {
  const AgentBody& a = s.agents[slot];
  BallBody& b = s.ball;
  if (!canKick(p, a, b)) return;
  if (b.kick.stepsLeft > 0 && b.kick.kicker == slot) return;  // kickeffector.cpp
  const auto& k = p.profile.kick;
  const double power =
      std::clamp(c.power, k.minPower, k.maxPower) + s.rng.gaussian(0.0, k.powerSigma);
  const double elev = std::clamp(c.elevation_deg, k.minElevation_deg, k.maxElevation_deg);
  const double range = k.maxElevation_deg - k.minElevation_deg;
  const double f =
      range > 0 ? 1.0 - 2.0 * std::abs((elev - k.minElevation_deg) / range - 0.5) : 0.0;
  const double sigmaElev =
      k.elevationSigmaEnd_deg + f * (k.elevationSigmaMid_deg - k.elevationSigmaEnd_deg);
  const double phi = (elev + s.rng.gaussian(0.0, sigmaElev)) * kDeg;
  const Eigen::Vector3d rel = b.pos_m - a.pos_m;
  const double theta = std::atan2(rel.y(), rel.x()) + s.rng.gaussian(0.0, k.directionSigma_rad);
  const double force = k.forcePerPower_N * power;
  b.kick.force_N = force * Eigen::Vector3d(std::cos(phi) * std::cos(theta),
                                           std::cos(phi) * std::sin(theta), std::sin(phi));
  const double tf = k.torqueFactor / (2 * std::numbers::pi);
  b.kick.torque_Nm = {-tf * b.kick.force_N.y(), tf * b.kick.force_N.x(), 0.0};
  b.kick.stepsLeft = k.steps;
  b.kick.kicker = slot;
  events.push_back({EventKind::Kick, s.cycle, s.referee.playMode, a.id.side, slot});
}

void doPanTilt(const SimParams& p, SimState& s, AgentSlot slot, const protocol::PanTiltCommand& c) {
  AgentBody& a = s.agents[slot];
  const auto& t = p.profile.panTilt;
  const double dPan = std::clamp(c.pan_deg, -t.maxDeltaPan_deg, t.maxDeltaPan_deg) +
                      s.rng.gaussian(0.0, t.sigma_deg);
  const double dTilt = std::clamp(c.tilt_deg, -t.maxDeltaTilt_deg, t.maxDeltaTilt_deg) +
                       s.rng.gaussian(0.0, t.sigma_deg);
  const double pan = std::remainder(a.pan_rad / kDeg + dPan, 360.0);
  a.pan_rad = std::clamp(pan, t.panMin_deg, t.panMax_deg) * kDeg;
  a.tilt_rad = std::clamp(a.tilt_rad / kDeg + dTilt, t.tiltMin_deg, t.tiltMax_deg) * kDeg;
}

void doCatch(const SimParams& p, SimState& s, AgentSlot slot, std::vector<SimEvent>& events) {
  const AgentBody& a = s.agents[slot];
  if (!canCatch(p, a, s.ball)) return;
  const double drop = p.profile.effectorRadius_m + p.ball.radius_m + p.profile.kick.margin_m;
  BallBody& b = s.ball;
  b.pos_m = {a.pos_m.x() + sideSign(a) * drop, a.pos_m.y(), p.ball.radius_m};
  b.vel_mps.setZero();
  b.angVel_radps.setZero();
  b.kick = {};
  events.push_back({EventKind::Catch, s.cycle, s.referee.playMode, a.id.side, slot});
}

void applyOne(const SimParams& p, SimState& s, AgentSlot slot, const protocol::Effector& e,
              std::vector<SimEvent>& events) {
  AgentBody& a = s.agents[slot];
  if (std::holds_alternative<protocol::SceneCommand>(e)) return doScene(p, s, slot);
  if (std::holds_alternative<protocol::SynCommand>(e)) return;
  if (!a.hasBody || (a.id.unum == 0 && !std::holds_alternative<protocol::InitCommand>(e))) {
    ++s.warnings.commandWithoutBody;
    return;
  }
  if (const auto* c = std::get_if<protocol::InitCommand>(&e)) return doInit(p, s, slot, *c, events);
  if (const auto* c = std::get_if<protocol::BeamCommand>(&e)) return doBeam(p, s, slot, *c);
  if (const auto* c = std::get_if<protocol::DriveCommand>(&e)) return doDrive(p, s, slot, *c);
  if (const auto* c = std::get_if<protocol::KickCommand>(&e)) return doKick(p, s, slot, *c, events);
  if (const auto* c = std::get_if<protocol::PanTiltCommand>(&e)) return doPanTilt(p, s, slot, *c);
  if (const auto* c = std::get_if<protocol::SayCommand>(&e)) {
    if (!protocol::isValidSayMessage(c->message,
                                     static_cast<std::size_t>(p.profile.hear.maxLength))) {
      ++s.warnings.badSay;
      return;
    }
    s.said.push_back({slot, c->message});
    return;
  }
  if (std::holds_alternative<protocol::CatchCommand>(e)) return doCatch(p, s, slot, events);
  if (std::holds_alternative<protocol::JointCommand>(e)) ++s.warnings.unknownEffector;  // no joints
}

}  // namespace

bool canKick(const SimParams& p, const AgentBody& a, const BallBody& b) {
  const double reach = p.profile.effectorRadius_m + p.ball.radius_m + p.profile.kick.margin_m;
  return a.hasBody && (b.pos_m - a.pos_m).norm() <= reach &&
         a.pos_m.z() <= p.profile.effectorRadius_m + 0.01;
}

bool canCatch(const SimParams& p, const AgentBody& a, const BallBody& b) {
  if (!a.hasBody || a.id.unum != 1) return false;
  const auto& c = p.profile.catching;
  // Distance of the ball from the agent's own goal line, measured into the field.
  const double fromOwnLine = a.id.side == Side::Right ? p.field.halfLength() - b.pos_m.x()
                                                      : b.pos_m.x() + p.field.halfLength();
  if (fromOwnLine > c.areaDepth_m || std::abs(b.pos_m.y()) > c.areaHalfWidth_m) return false;
  const double reach = p.profile.effectorRadius_m + p.ball.radius_m + c.margin_m;
  return (b.pos_m - a.pos_m).norm() <= reach && a.pos_m.z() <= p.profile.effectorRadius_m + 0.01;
}

void applyEffectors(const SimParams& params, SimState& state,
                    std::span<const AgentCommand> commands, std::vector<SimEvent>& events) {
  std::vector<std::size_t> order(commands.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return commands[x].agent < commands[y].agent;
  });
  state.said.clear();
  for (std::size_t i : order) {
    const AgentCommand& c = commands[i];
    if (c.agent >= state.agents.size() || !state.agents[c.agent].connected) continue;
    for (const auto& e : c.effectors) applyOne(params, state, c.agent, e, events);
  }
}

}  // namespace scorpius::sim
