// Perceptor stage (perceptors.h).

#include "sim/perceptors.h"

#include <cmath>
#include <numbers>

namespace scorpius::sim {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

void addNoise(const SimParams& p, SimState& s, protocol::Polar& pol) {
  const auto& v = p.profile.vision;
  if (!v.noise) return;
  pol.dist_m += pol.dist_m * s.rng.gaussian(0.0, v.distSigmaPercent) / 100.0;
  pol.horizontal_deg += s.rng.gaussian(0.0, v.hSigma_deg);
  pol.vertical_deg += s.rng.gaussian(0.0, v.vSigma_deg);
}

// Camera-relative polar coordinates of a point seen from an eye at `eye` (no noise), degrees.
protocol::Polar polarFrom(const Eigen::Vector3d& eye, double pan, double tilt,
                          const Eigen::Vector3d& point) {
  const Eigen::Vector3d d = point - eye;
  const double horizontal2 = d.x() * d.x() + d.y() * d.y();
  const double horizontal = std::sqrt(horizontal2);
  protocol::Polar pol;
  pol.dist_m = std::sqrt(horizontal2 + d.z() * d.z());
  double h = std::atan2(d.y(), d.x()) - pan;  // pan is within [-pi, pi]: one wrap suffices
  if (h > std::numbers::pi) h -= 2 * std::numbers::pi;
  if (h < -std::numbers::pi) h += 2 * std::numbers::pi;
  pol.horizontal_deg = h * kDeg;
  pol.vertical_deg = (std::atan2(d.z(), horizontal) - tilt) * kDeg;
  return pol;
}

// One agent's camera for one cycle: the eye and the pan's cosine and sine, computed once for
// every point it looks at (they were computed per point before: the same values).
struct Camera {
  Camera(const SimParams& p, const AgentBody& a)
      : eye(a.pos_m - a.visionCalibration_m),  // rel = point - pos + calibration
        pan(a.pan_rad),
        tilt(a.tilt_rad),
        cosPan(std::cos(a.pan_rad)),
        sinPan(std::sin(a.pan_rad)),
        halfSpace(p.profile.vision.halfAngleH_deg <= 90.0) {}
  Eigen::Vector3d eye;
  double pan, tilt, cosPan, sinPan;
  bool halfSpace;  // the cone is at most a half-space: what lies behind is rejected early
};

// The observation of a point when it is inside the cone, with noise; nullopt otherwise.
std::optional<protocol::Polar> observe(const SimParams& p, SimState& s, const Camera& c,
                                       const Eigen::Vector3d& point) {
  if (c.halfSpace &&
      (point.x() - c.eye.x()) * c.cosPan + (point.y() - c.eye.y()) * c.sinPan < 0.0) {
    return std::nullopt;
  }
  protocol::Polar pol = polarFrom(c.eye, c.pan, c.tilt, point);
  if (!inViewCone(p, pol)) return std::nullopt;
  addNoise(p, s, pol);
  return pol;
}

protocol::Vision see(const SimParams& p, SimState& s, AgentSlot slot,
                     const std::array<Landmark, 8>& marks) {
  const AgentBody& a = s.agents[slot];
  const Camera camera(p, a);
  protocol::Vision v;
  v.landmarks.reserve(8);
  if (p.profile.vision.seePlayers) v.players.reserve(s.agents.size());
  for (const Landmark& l : marks) {
    if (auto pol = observe(p, s, camera, l.pos_m)) {
      v.landmarks.push_back({std::string(l.name), *pol});
    }
  }
  v.ball = observe(p, s, camera, s.ball.pos_m);
  if (p.profile.vision.seePlayers) {
    for (AgentSlot o = 0; o < s.agents.size(); ++o) {
      const AgentBody& other = s.agents[o];
      if (o == slot || !other.connected || !other.hasBody || other.id.unum == 0) continue;
      if (auto pol = observe(p, s, camera, other.pos_m)) {
        v.players.push_back({other.teamName, other.id.unum, {{"", *pol}}});
      }
    }
  }
  if (p.profile.vision.senseMyPos) {
    const double sign = a.id.side == Side::Right ? -1.0 : 1.0;  // mirrored (section 5.5.7)
    v.myPos_m = std::array<double, 3>{sign * a.pos_m.x(), sign * a.pos_m.y(), a.pos_m.z()};
  }
  return v;
}

void hear(const SimParams& p, SimState& s, AgentSlot slot, protocol::Percept& out) {
  AgentBody& a = s.agents[slot];
  const auto& h = p.profile.hear;
  for (const SaidMessage& m : s.said) {
    const AgentBody& speaker = s.agents[m.speaker];
    protocol::HeardMessage heard{speaker.teamName, gameTime_s(p, s), m.speaker == slot, 0.0,
                                 m.message};
    if (!heard.self) {
      const Eigen::Vector3d d = speaker.pos_m - a.pos_m;
      if (d.norm() > h.range_m) continue;
      int& capacity = speaker.id.side == a.id.side ? a.hearMateCapacity : a.hearOppCapacity;
      if (capacity < h.capacityDecay) continue;
      capacity -= h.capacityDecay;
      heard.direction_deg =
          std::remainder(std::atan2(d.y(), d.x()) - a.pan_rad, 2 * std::numbers::pi) * kDeg;
    }
    out.heard.push_back(std::move(heard));
  }
  a.hearMateCapacity = std::min(h.capacityMax, a.hearMateCapacity + h.capacityInc);
  a.hearOppCapacity = std::min(h.capacityMax, a.hearOppCapacity + h.capacityInc);
}

protocol::GameStatePercept gameState(const SimParams& p, SimState& s, AgentBody& a) {
  protocol::GameStatePercept gs;
  if (a.reportIdentity) {
    gs.unum = a.id.unum;
    gs.team = a.id.side;
    a.reportIdentity = false;
  }
  gs.scoreLeft = s.referee.scoreLeft;
  gs.scoreRight = s.referee.scoreRight;
  gs.gameTime_s = gameTime_s(p, s);
  gs.playMode = s.referee.playMode;
  return gs;
}

}  // namespace

std::array<Landmark, 8> landmarks(const SimParams& p) {
  const double hl = p.field.halfLength(), hw = p.field.halfWidth();
  const double gy = p.field.goalWidth_m / 2, gz = p.field.goalHeight_m;
  return {{{"G1L", {-hl, gy, gz}},
           {"G2L", {-hl, -gy, gz}},
           {"G1R", {hl, gy, gz}},
           {"G2R", {hl, -gy, gz}},
           {"F1L", {-hl, hw, 0}},
           {"F2L", {-hl, -hw, 0}},
           {"F1R", {hl, hw, 0}},
           {"F2R", {hl, -hw, 0}}}};
}

protocol::Polar polarOf(const AgentBody& a, const Eigen::Vector3d& point) {
  return polarFrom(a.pos_m, a.pan_rad, a.tilt_rad, point);
}

bool inViewCone(const SimParams& p, const protocol::Polar& pol) {
  const auto& v = p.profile.vision;
  return pol.dist_m >= v.minDistance_m && std::abs(pol.horizontal_deg) <= v.halfAngleH_deg &&
         std::abs(pol.vertical_deg) <= v.halfAngleV_deg;
}

std::vector<AgentPercept> buildPercepts(const SimParams& p, SimState& s) {
  std::vector<AgentPercept> out;
  const bool vision = s.cycle % p.profile.vision.intervalCycles == 0;
  const bool agentState = s.cycle % p.profile.agentStateIntervalCycles == 0;
  const std::array<Landmark, 8> marks = landmarks(p);
  out.reserve(s.agents.size());
  for (AgentSlot slot = 0; slot < s.agents.size(); ++slot) {
    AgentBody& a = s.agents[slot];
    if (!a.connected || !a.hasBody) continue;
    AgentPercept ap{slot, {}};
    ap.percept.serverTime_s = serverTime_s(p, s);
    ap.percept.gameState = gameState(p, s, a);
    hear(p, s, slot, ap.percept);
    if (agentState) {
      ap.percept.agentState = protocol::AgentStatePercept{
          static_cast<int>(std::lround(a.pan_rad * kDeg)),
          static_cast<int>(std::lround(a.tilt_rad * kDeg)), a.battery, 23.0};
    }
    if (vision) ap.percept.vision = see(p, s, slot, marks);
    out.push_back(std::move(ap));
  }
  return out;
}

}  // namespace scorpius::sim
