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

// The players' list written over: an entry keeps its strings and its part list.
void setPlayer(std::vector<protocol::SeenPlayer>& players, std::size_t n, const AgentBody& other,
               const protocol::Polar& pol) {
  if (n == players.size()) players.emplace_back();
  protocol::SeenPlayer& seen = players[n];
  seen.team = other.teamName;
  seen.id = other.id.unum;
  seen.parts.resize(1);
  seen.parts[0].name.clear();
  seen.parts[0].pol = pol;
}

// Fills `v` (its lists reused) in the order the noise is drawn: landmarks, ball, players.
void see(const SimParams& p, SimState& s, AgentSlot slot, const std::array<Landmark, 8>& marks,
         protocol::Vision& v) {
  const AgentBody& a = s.agents[slot];
  const Camera camera(p, a);
  v.landmarks.clear();
  v.landmarks.reserve(8);
  for (const Landmark& l : marks) {
    if (auto pol = observe(p, s, camera, l.pos_m)) {
      v.landmarks.emplace_back();
      v.landmarks.back().name = l.name;
      v.landmarks.back().pol = *pol;
    }
  }
  v.ball = observe(p, s, camera, s.ball.pos_m);
  std::size_t seen = 0;
  if (p.profile.vision.seePlayers) {
    v.players.reserve(s.agents.size());
    for (AgentSlot o = 0; o < s.agents.size(); ++o) {
      const AgentBody& other = s.agents[o];
      if (o == slot || !other.connected || !other.hasBody || other.id.unum == 0) continue;
      if (auto pol = observe(p, s, camera, other.pos_m)) setPlayer(v.players, seen++, other, *pol);
    }
  }
  v.players.resize(seen);
  v.lines.clear();
  v.myPos_m.reset();
  if (p.profile.vision.senseMyPos) {
    const double sign = a.id.side == Side::Right ? -1.0 : 1.0;  // mirrored (section 5.5.7)
    v.myPos_m = std::array<double, 3>{sign * a.pos_m.x(), sign * a.pos_m.y(), a.pos_m.z()};
  }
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
  PerceptStorage storage;
  buildPercepts(p, s, out, storage);
  return out;
}

void buildPercepts(const SimParams& p, SimState& s, std::vector<AgentPercept>& out,
                   PerceptStorage& storage) {
  // Last cycle's visions go back to their slots' storage before the list is written over.
  for (AgentPercept& ap : out) {
    if (!ap.percept.vision) continue;
    if (storage.visions.size() <= ap.agent) storage.visions.resize(ap.agent + 1);
    storage.visions[ap.agent] = std::move(*ap.percept.vision);
    ap.percept.vision.reset();
  }
  const bool vision = s.cycle % p.profile.vision.intervalCycles == 0;
  const bool agentState = s.cycle % p.profile.agentStateIntervalCycles == 0;
  const std::array<Landmark, 8> marks = landmarks(p);
  std::size_t n = 0;
  for (AgentSlot slot = 0; slot < s.agents.size(); ++slot) {
    AgentBody& a = s.agents[slot];
    if (!a.connected || !a.hasBody) continue;
    if (n == out.size()) out.emplace_back();
    AgentPercept& ap = out[n++];
    ap.agent = slot;
    protocol::Percept& pc = ap.percept;
    pc.serverTime_s = serverTime_s(p, s);
    pc.gameState = gameState(p, s, a);
    pc.heard.clear();
    hear(p, s, slot, pc);
    pc.agentState.reset();
    if (agentState) {
      pc.agentState = protocol::AgentStatePercept{static_cast<int>(std::lround(a.pan_rad * kDeg)),
                                                  static_cast<int>(std::lround(a.tilt_rad * kDeg)),
                                                  a.battery, 23.0};
    }
    pc.otherPerceptors = 0;
    if (vision) {
      if (slot < storage.visions.size()) {
        pc.vision.emplace(std::move(storage.visions[slot]));
      } else {
        pc.vision.emplace();
      }
      see(p, s, slot, marks, *pc.vision);
    }
  }
  out.resize(n);
}

}  // namespace scorpius::sim
