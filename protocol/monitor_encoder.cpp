#include "protocol/monitor_encoder.h"

#include <cmath>

#include "soccer/play_mode.h"

namespace scorpius::protocol {
namespace {

bool sameEnvironment(const FieldGeometry& a, const RuleParameters& ra, const FieldGeometry& b,
                     const RuleParameters& rb) {
  for (const EnvironmentPredicate& p : kEnvironmentPredicates) {
    if (p.field != nullptr && a.*p.field != b.*p.field) return false;
    if (p.rule != nullptr && ra.*p.rule != rb.*p.rule) return false;
  }
  return true;
}

double environmentValue(const EnvironmentPredicate& p, const FieldGeometry& f,
                        const RuleParameters& r) {
  return p.field != nullptr ? f.*p.field : r.*p.rule;
}

}  // namespace

MonitorScene sceneFromFrame(const Frame& frame, double simTime_s) {
  MonitorScene s;
  s.simTime_s = simTime_s;
  s.field = frame.field;
  s.game = frame.game;
  s.ball = Eigen::Translation3d(frame.ball.pos_m);
  for (const Player& p : frame.players) {
    if (p.kind != BodyKind::Sphere) continue;
    SphereAgentView v;
    v.id = p.id;
    v.pose =
        Eigen::Translation3d(p.pos_m) * Eigen::AngleAxisd(p.heading_rad, Eigen::Vector3d::UnitZ());
    v.radius_m = p.radius_m;
    s.spheres.push_back(v);
  }
  return s;
}

MonitorEncoder::MonitorEncoder(MonitorEncoderOptions options) : options_(options) {
  w_.reserve(8192);
}

bool MonitorEncoder::needsFullState(const MonitorScene& scene) const {
  if (fullRequested_ || messages_ == 0) return true;
  if (scene.spheres.size() != agents_.size()) return true;
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    if (!(scene.spheres[k].id == agents_[k]) || scene.spheres[k].radius_m != radii_[k]) return true;
  }
  if (!sameEnvironment(scene.field, scene.rules, sentField_, sentRules_)) return true;
  return options_.fullStateInterval_s > 0.0 &&
         scene.simTime_s - lastFullTime_s > options_.fullStateInterval_s;
}

void MonitorEncoder::rebuild(const MonitorScene& scene) {
  spec_ = makeFieldScene(scene.field);
  agents_.clear();
  radii_.clear();
  for (const SphereAgentView& a : scene.spheres) {
    appendSphereAgent(spec_, a.id, a.radius_m);
    agents_.push_back(a.id);
    radii_.push_back(a.radius_m);
  }
}

void MonitorEncoder::updatePoses(const MonitorScene& scene) {
  spec_.nodes[spec_.ballNode].slt = toSlt(scene.ball);
  for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
    spec_.nodes[spec_.sphereBodies[k]].slt = toSlt(scene.spheres[k].pose);
  }
}

// Full state: environment, play_modes and the whole game state; delta: time and changes.
void MonitorEncoder::writePredicates(const MonitorScene& scene, bool full) {
  const GameState& g = scene.game;
  w_.raw("(");
  if (full) {
    for (const EnvironmentPredicate& p : kEnvironmentPredicates) {
      w_.pair(p.name, environmentValue(p, scene.field, scene.rules));
    }
    w_.open("play_modes");
    for (std::string_view name : kPlayModeNames) w_.atom(name);
    w_.close();
  }
  w_.pair("time", g.time_s);
  if (!g.teamLeft.empty() && (full || g.teamLeft != sentGame_.teamLeft)) {
    w_.pair("team_left", g.teamLeft);
  }
  if (!g.teamRight.empty() && (full || g.teamRight != sentGame_.teamRight)) {
    w_.pair("team_right", g.teamRight);
  }
  if (full || g.half != sentGame_.half) w_.open("half").integer(g.half).close();
  if (full || g.scoreLeft != sentGame_.scoreLeft)
    w_.open("score_left").integer(g.scoreLeft).close();
  if (full || g.scoreRight != sentGame_.scoreRight) {
    w_.open("score_right").integer(g.scoreRight).close();
  }
  if (full || g.playMode != sentGame_.playMode) {
    w_.open("play_mode").integer(static_cast<int>(g.playMode)).close();
  }
  if (scene.foul) {
    const FoulEvent& f = *scene.foul;
    const int team = f.side == Side::Left ? 1 : (f.side == Side::Right ? 2 : 0);
    w_.open("foul").integer(f.index).integer(f.type).integer(team).integer(f.unum).close();
  }
  w_.raw(")");
}

void MonitorEncoder::writeFullNode(std::uint32_t i) {
  const SpecNode& n = spec_.nodes[i];
  switch (n.kind) {
    case SceneNodeKind::Transform:
      w_.raw("(nd TRF (SLT");
      for (double v : n.slt) w_.number(v);
      w_.raw(")");
      for (std::uint32_t c = i + 1; c < n.end; c = spec_.nodes[c].end) writeFullNode(c);
      w_.raw(")");
      return;
    case SceneNodeKind::StaticMesh:
    case SceneNodeKind::SingleMaterialMesh: {
      const bool smn = n.kind == SceneNodeKind::SingleMaterialMesh;
      w_.raw(smn ? "(nd SMN (setVisible " : "(nd StaticMesh (setVisible ").integer(n.visible);
      w_.raw(n.transparent ? ") (setTransparent) (load " : ") (load ").raw(n.mesh).raw(") (sSc");
      for (double v : n.scale) w_.number(v);
      if (smn) {
        w_.raw(") (sMat ").raw(n.materials).raw(")");
      } else if (!n.materials.empty()) {
        w_.raw(")(resetMaterials ").raw(n.materials).raw(")");
      } else {
        w_.raw(")");
      }
      w_.raw(")");
      return;
    }
    case SceneNodeKind::Light:
      w_.raw("(nd Light (setDiffuse");
      for (double v : n.diffuse) w_.number(v);
      w_.raw(") (setAmbient");
      for (double v : n.ambient) w_.number(v);
      w_.raw(") (setSpecular");
      for (double v : n.specular) w_.number(v);
      w_.raw("))");
      return;
    case SceneNodeKind::Group:
    case SceneNodeKind::Unknown:
      w_.raw("(nd");
      for (std::uint32_t c = i + 1; c < n.end; c = spec_.nodes[c].end) writeFullNode(c);
      w_.raw(")");
      return;
  }
}

void MonitorEncoder::writeDeltaNode(std::uint32_t i) {
  const SpecNode& n = spec_.nodes[i];
  if (n.kind == SceneNodeKind::StaticMesh || n.kind == SceneNodeKind::SingleMaterialMesh) {
    w_.raw(n.kind == SceneNodeKind::StaticMesh ? "(nd StaticMesh" : "(nd SMN");
    if (firstDeltaAfterFull_) w_.raw(" (setVisible ").integer(n.visible).raw(")");
    w_.raw(")");
    return;
  }
  w_.raw("(nd");
  if (n.kind == SceneNodeKind::Transform) {
    double moved = 0.0;
    for (std::size_t k = 0; k < 16; ++k) moved = std::max(moved, std::fabs(n.slt[k] - sent_[i][k]));
    if (moved > options_.sltThreshold) {
      w_.raw(" (SLT");
      for (double v : n.slt) w_.number(v);
      w_.raw(")");
      sent_[i] = n.slt;
    }
  }
  for (std::uint32_t c = i + 1; c < n.end; c = spec_.nodes[c].end) writeDeltaNode(c);
  w_.raw(")");
}

std::string_view MonitorEncoder::encode(const MonitorScene& scene) {
  const bool full = needsFullState(scene);
  if (full) rebuild(scene);
  updatePoses(scene);
  w_.clear();
  writePredicates(scene, full);
  w_.raw(full ? "(RSG 0 1)(" : "(RDS 0 1)(");
  for (std::uint32_t i = 0; i < spec_.nodes.size(); i = spec_.nodes[i].end) {
    full ? writeFullNode(i) : writeDeltaNode(i);
  }
  w_.raw(")");
  if (full) {
    sent_.resize(spec_.nodes.size());
    for (std::size_t i = 0; i < spec_.nodes.size(); ++i) sent_[i] = spec_.nodes[i].slt;
    sentField_ = scene.field;
    sentRules_ = scene.rules;
    lastFullTime_s = scene.simTime_s;
    fullRequested_ = false;
  }
  firstDeltaAfterFull_ = full;
  sentGame_ = scene.game;
  lastWasFull_ = full;
  ++messages_;
  return w_.view();
}

}  // namespace scorpius::protocol
