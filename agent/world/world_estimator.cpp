#include "agent/world/world_estimator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agent/world/localisation.h"
#include "agent/world/say_codec.h"

namespace scorpius::agent {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSelfJump_m = 1.0;  // a larger jump of our fix is a beam or a referee move
constexpr double kBallJump_m = 0.6;  // ... of the ball: a kick, a catch or a drop
constexpr double kPlayerJump_m = 2.0;
constexpr double kRestartAfter_s = 0.5;  // filters restart from a measurement this much newer
constexpr double kPlayerCoast_s = 1.0;   // unseen players' velocities decay with this constant

template <typename V>
void alphaBeta(V& pos, V& vel, const V& measured, double alpha, double beta, double dt_s) {
  const V residual = measured - pos;
  pos += alpha * residual;
  if (dt_s > 1e-6) vel += (beta / dt_s) * residual;
}

template <typename V>
void clampNorm(V& v, double max) {
  const double n = v.norm();
  if (n > max) v *= max / n;
}

PlayerBelief* findBelief(std::vector<PlayerBelief>& list, int unum) {
  for (auto& b : list) {
    if (b.id.unum == unum) return &b;
  }
  return nullptr;
}

const protocol::Polar& playerPolar(const protocol::SeenPlayer& p) {
  for (const auto& part : p.parts) {
    if (part.name == "head") return part.pol;
  }
  return p.parts.front().pol;  // a sphere: one unnamed part
}

}  // namespace

WorldEstimator::WorldEstimator(const AgentParams& params, std::string teamName, int unum)
    : params_(params) {
  wm_.teamName = std::move(teamName);
  wm_.self.unum = static_cast<std::uint8_t>(unum);
  wm_.self.side = Side::Left;  // until the first GS after init says otherwise
}

void WorldEstimator::notePanTilt(double dPan_rad, double dTilt_rad) {
  const double maxPan = params_.body.maxPanAngle_rad, maxTilt = params_.body.maxTiltAngle_rad;
  pending_.push_back({wm_.cycle + 2, std::clamp(dPan_rad, -maxPan, maxPan),
                      std::clamp(dTilt_rad, -maxTilt, maxTilt)});
  wm_.me.pendingPan_rad += pending_.back().dPan_rad;
  wm_.me.pendingTilt_rad += pending_.back().dTilt_rad;
}

void WorldEstimator::update(const protocol::Percept& percept) {
  ++wm_.cycle;
  const double dt = lastUpdate_s_ < 0 ? 0.0 : std::max(0.0, percept.serverTime_s - lastUpdate_s_);
  lastUpdate_s_ = percept.serverTime_s;
  wm_.serverTime_s = percept.serverTime_s;
  if (percept.gameState) updateGameState(*percept.gameState);
  applyPendingPan();
  if (percept.agentState) {
    // AgentState rounds to whole degrees; trust it only when our tracking is clearly off.
    const double reported = percept.agentState->pan_deg * kDeg;
    if (std::abs(wrapAngle(reported - wm_.me.panWorld_rad)) > 1.5 * kDeg) {
      wm_.me.panWorld_rad = reported;
    }
  }
  predictAll(dt);
  if (percept.vision) {
    updateSelf(*percept.vision);
    updateBall(*percept.vision, dt);
    updatePlayers(*percept.vision);
  }
  for (const auto& h : percept.heard) applyHeard(h);
  ageBeliefs();
}

void WorldEstimator::updateGameState(const protocol::GameStatePercept& gs) {
  if (gs.unum) wm_.self.unum = static_cast<std::uint8_t>(*gs.unum);
  if (gs.team != Side::Unknown) wm_.self.side = gs.team;
  wm_.gameTime_s = gs.gameTime_s;
  wm_.playMode = gs.playMode;
  const bool left = wm_.self.side != Side::Right;
  wm_.scoreOwn = left ? gs.scoreLeft : gs.scoreRight;
  wm_.scoreTheirs = left ? gs.scoreRight : gs.scoreLeft;
}

void WorldEstimator::applyPendingPan() {
  auto due = [&](const PendingPan& p) { return p.applyAt <= wm_.cycle; };
  for (const auto& p : pending_) {
    if (!due(p)) continue;
    wm_.me.panWorld_rad = wrapAngle(wm_.me.panWorld_rad + p.dPan_rad);
    wm_.me.pendingPan_rad -= p.dPan_rad;
    wm_.me.pendingTilt_rad -= p.dTilt_rad;
    const double maxTilt = params_.body.maxTiltAngle_rad;
    wm_.me.tilt_rad = std::clamp(wm_.me.tilt_rad + p.dTilt_rad, -maxTilt, maxTilt);
  }
  std::erase_if(pending_, due);
}

void WorldEstimator::predictAll(double dt_s) {
  if (dt_s <= 0.0) return;
  wm_.me.pos_m += wm_.me.vel_mps * dt_s;
  if (wm_.ball.known()) {
    wm_.ball.state = ball::predict(wm_.ball.state, dt_s, params_.ballModel);
    const Eigen::Vector3d meVel(wm_.me.vel_mps.x(), wm_.me.vel_mps.y(), 0.0);
    wm_.ball.relative_m += (wm_.ball.state.vel_mps - meVel) * dt_s;
  }
  const double coast = std::exp(-dt_s / kPlayerCoast_s);
  for (auto* list : {&wm_.teammates, &wm_.opponents}) {
    for (auto& p : *list) {
      p.pos_m += p.vel_mps * dt_s;
      p.vel_mps *= coast;
    }
  }
}

Eigen::Vector3d WorldEstimator::cameraWorld() const {
  const Eigen::Vector2d xy = toField(wm_.self.side, wm_.me.pos_m);
  return {xy.x(), xy.y(), wm_.me.z_m};
}

Eigen::Vector3d WorldEstimator::toOwn3(const Eigen::Vector3d& world) const {
  const Eigen::Vector2d xy = fromField(wm_.self.side, world.head<2>());
  return {xy.x(), xy.y(), world.z()};
}

bool WorldEstimator::inViewCone(const Eigen::Vector2d& own) const {
  const Eigen::Vector2d d = toField(wm_.self.side, own) - cameraWorld().head<2>();
  const double bearing = std::atan2(d.y(), d.x());
  return std::abs(wrapAngle(bearing - wm_.me.panWorld_rad)) <= params_.body.viewHalfAngle_rad;
}

void WorldEstimator::updateSelf(const protocol::Vision& v) {
  SelfBelief& me = wm_.me;
  Eigen::Vector2d measured;
  const auto fix = fixFromLandmarks(v.landmarks, me.panWorld_rad, me.tilt_rad, wm_.field);
  if (fix) {
    if (fix->yawEstimated) me.panWorld_rad = wrapAngle(fix->yaw_rad);
    measured = fromField(wm_.self.side, fix->camera_m.head<2>());
    me.z_m = fix->camera_m.z();
  } else if (v.myPos_m) {
    measured = {(*v.myPos_m)[0], (*v.myPos_m)[1]};  // already in the own-side frame
    me.z_m = (*v.myPos_m)[2];
  } else {
    return;
  }
  me.fixFromLandmarks = fix.has_value();
  me.landmarksUsed = fix ? fix->used : 0;
  const double dt = me.lastFix_s < 0 ? 0.0 : wm_.serverTime_s - me.lastFix_s;
  if (me.lastFix_s < 0 || dt > kRestartAfter_s || (measured - me.pos_m).norm() > kSelfJump_m) {
    me.pos_m = measured;
    me.vel_mps.setZero();
  } else {
    alphaBeta(me.pos_m, me.vel_mps, measured, params_.world.selfAlpha, params_.world.selfBeta, dt);
    clampNorm(me.vel_mps, params_.world.maxPlayerSpeed_mps);
  }
  me.lastFix_s = wm_.serverTime_s;
}

void WorldEstimator::updateBall(const protocol::Vision& v, double /*dt_s*/) {
  BallBelief& b = wm_.ball;
  if (!v.ball) {
    // Not seen where we expected it: the belief is wrong or stale, halve our trust in it.
    if (b.known() && inViewCone(b.state.pos_m.head<2>())) b.confidence *= 0.5;
    return;
  }
  const Eigen::Vector3d rel = polarToWorld(*v.ball, wm_.me.panWorld_rad, wm_.me.tilt_rad);
  const Eigen::Vector3d seen = toOwn3(cameraWorld() + rel);
  b.relative_m = toOwn3(rel);  // a direction: the frame turn only
  b.relativeSeen_s = wm_.serverTime_s;
  const double dt = lastBallUpdate_s_ < 0 ? 1e9 : wm_.serverTime_s - lastBallUpdate_s_;
  const bool restart = !b.known() || b.source != BeliefSource::Seen || dt > kRestartAfter_s ||
                       (seen - b.state.pos_m).norm() > kBallJump_m;
  if (restart) {
    const bool recent = lastBallUpdate_s_ >= 0 && dt > 1e-6 && dt <= kRestartAfter_s;
    b.state.vel_mps =
        recent ? Eigen::Vector3d((seen - lastBallMeasured_) / dt) : Eigen::Vector3d::Zero();
    b.state.pos_m = seen;
  } else {
    alphaBeta(b.state.pos_m, b.state.vel_mps, seen, params_.world.ballAlpha, params_.world.ballBeta,
              dt);
  }
  clampNorm(b.state.vel_mps, params_.world.maxBallSpeed_mps);
  // Vision noise makes a rolling ball look airborne; a ball near the ground rolls.
  const double ground = params_.ballModel.restHeight_m;
  if (b.state.pos_m.z() < ground + 0.08 && std::abs(b.state.vel_mps.z()) < 1.0) {
    b.state.pos_m.z() = ground;
    b.state.vel_mps.z() = 0.0;
  }
  lastBallMeasured_ = seen;
  lastBallUpdate_s_ = wm_.serverTime_s;
  b.lastSeen_s = wm_.serverTime_s;
  b.confidence = 1.0;
  b.source = BeliefSource::Seen;
}

void WorldEstimator::updatePlayers(const protocol::Vision& v) {
  const Eigen::Vector3d camera = cameraWorld();  // the loop changes only the player beliefs
  for (const auto& seen : v.players) {
    if (seen.parts.empty()) continue;
    const bool mate = seen.team == wm_.teamName;
    if (mate && seen.id == wm_.self.unum) continue;  // an agent sees its own body (§4.4)
    const Eigen::Vector3d w =
        camera + polarToWorld(playerPolar(seen), wm_.me.panWorld_rad, wm_.me.tilt_rad);
    const Eigen::Vector2d own = fromField(wm_.self.side, w.head<2>());
    auto& list = mate ? wm_.teammates : wm_.opponents;
    PlayerBelief* b = findBelief(list, seen.id);
    if (!b) {
      list.push_back({});
      b = &list.back();
      b->id = {mate ? wm_.self.side : opposite(wm_.self.side), static_cast<std::uint8_t>(seen.id)};
    }
    const double dt = b->lastSeen_s < 0 ? 1e9 : wm_.serverTime_s - b->lastSeen_s;
    if (b->source != BeliefSource::Seen || dt > kRestartAfter_s ||
        (own - b->pos_m).norm() > kPlayerJump_m) {
      b->pos_m = own;
      b->vel_mps.setZero();
    } else {
      alphaBeta(b->pos_m, b->vel_mps, own, params_.world.playerAlpha, params_.world.playerBeta, dt);
      clampNorm(b->vel_mps, params_.world.maxPlayerSpeed_mps);
    }
    b->lastSeen_s = wm_.serverTime_s;
    b->confidence = 1.0;
    b->source = BeliefSource::Seen;
  }
}

void WorldEstimator::applyHeard(const protocol::HeardMessage& h) {
  if (h.self || (!h.team.empty() && h.team != wm_.teamName)) return;
  const auto msg = decodeSay(h.message, h.gameTime_s);
  if (!msg || msg->sender == wm_.self.unum) return;
  const double observed = wm_.serverTime_s - std::max(0.0, wm_.gameTime_s - msg->observed_s);
  const double conf = params_.world.heardConfidence;
  auto fill = [&](std::vector<PlayerBelief>& list, Side side, int unum,
                  const Eigen::Vector2d& pos) {
    PlayerBelief* b = findBelief(list, unum);
    if (!b) {
      list.push_back({});
      b = &list.back();
      b->id = {side, static_cast<std::uint8_t>(unum)};
    } else if (b->lastSeen_s >= observed) {
      return;  // what we have is newer
    }
    b->pos_m = pos;
    b->vel_mps.setZero();
    b->lastSeen_s = observed;
    b->confidence = conf;
    b->source = BeliefSource::Heard;
  };
  if (msg->kind == SayMessage::Kind::Opponents) {
    for (const auto& o : msg->opponents)
      fill(wm_.opponents, opposite(wm_.self.side), o.unum, o.pos_m);
    return;
  }
  fill(wm_.teammates, wm_.self.side, msg->sender, msg->senderPos_m);
  wm_.markedBy[static_cast<std::size_t>(msg->sender)] = msg->marking;
  BallBelief& b = wm_.ball;
  if (b.known() && (b.lastSeen_s >= observed || b.confidence >= conf)) return;
  BallState s;
  s.pos_m = {msg->ballPos_m.x(), msg->ballPos_m.y(), params_.ballModel.restHeight_m};
  s.vel_mps = {msg->ballVel_mps.x(), msg->ballVel_mps.y(), 0.0};
  b.state = ball::predict(s, std::max(0.0, wm_.serverTime_s - observed), params_.ballModel);
  b.lastSeen_s = observed;
  b.confidence = conf;
  b.source = BeliefSource::Heard;
}

void WorldEstimator::ageBeliefs() {
  const auto& w = params_.world;
  // The beliefs of one vision share their age, so the last exp2 is kept for the next belief
  // of the same age (the same argument gives the same double).
  double lastHalvings = 0.0, lastFactor = 1.0;
  auto confidenceOf = [&](BeliefSource src, double lastSeen) {
    const double base = src == BeliefSource::Heard ? w.heardConfidence : 1.0;
    const double age = std::max(0.0, wm_.serverTime_s - lastSeen);
    // Seen this cycle: exp2(+-0) is exactly 1, so the product is base; skip the call.
    const double halvings = -age / w.confidenceHalfLife_s;
    if (halvings == 0.0) return base;
    if (halvings != lastHalvings) {
      lastHalvings = halvings;
      lastFactor = std::exp2(halvings);
    }
    return base * lastFactor;
  };
  if (wm_.ball.known()) {
    wm_.ball.confidence =
        std::min(wm_.ball.confidence, confidenceOf(wm_.ball.source, wm_.ball.lastSeen_s));
    if (wm_.serverTime_s - wm_.ball.lastSeen_s > w.forgetAfter_s) wm_.ball = BallBelief{};
  }
  for (auto* list : {&wm_.teammates, &wm_.opponents}) {
    for (auto& p : *list) p.confidence = confidenceOf(p.source, p.lastSeen_s);
    std::erase_if(*list, [&](const PlayerBelief& p) {
      return wm_.serverTime_s - p.lastSeen_s > w.forgetAfter_s;
    });
  }
}

}  // namespace scorpius::agent
