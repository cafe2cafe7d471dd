#include "sim/monitor_view.h"

#include <Eigen/Geometry>

namespace scorpius::sim {
namespace {

GameState gameOf(const SimParams& p, const SimState& s) {
  GameState g;
  g.time_s = gameTime_s(p, s);
  g.half = s.referee.half;
  g.scoreLeft = s.referee.scoreLeft;
  g.scoreRight = s.referee.scoreRight;
  g.playMode = s.referee.playMode;
  g.teamLeft = s.referee.teamNames[0];
  g.teamRight = s.referee.teamNames[1];
  return g;
}

}  // namespace

Frame frameOf(const SimParams& p, const SimState& s) {
  Frame f;
  f.index = static_cast<std::uint64_t>(s.cycle);
  f.game = gameOf(p, s);
  f.field = p.field;
  f.ball.pos_m = s.ball.pos_m;
  f.ball.vel_mps = s.ball.vel_mps;
  for (const auto& a : s.agents) {
    if (!a.connected || !a.hasBody) continue;
    Player pl;
    pl.id = a.id;
    pl.kind = BodyKind::Sphere;
    pl.pos_m = a.pos_m;
    pl.heading_rad = a.heading_rad;
    pl.radius_m = p.agent.radius_m;
    f.players.push_back(std::move(pl));
  }
  return f;
}

protocol::MonitorScene monitorSceneOf(const SimParams& p, const SimState& s) {
  protocol::MonitorScene m;
  m.simTime_s = serverTime_s(p, s);
  m.field = p.field;
  m.rules.goalPauseTime_s = p.rules.goalPause_s;
  m.rules.kickInPauseTime_s = p.rules.kickInPause_s;
  m.rules.halfTime_s = p.rules.halfTime_s;
  m.rules.waitBeforeKickOff_s = p.profile.referee.kickOffWait_s;
  m.game = gameOf(p, s);
  const auto& q = s.ball.quat_wxyz;
  m.ball = Eigen::Translation3d(s.ball.pos_m) * Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  for (const auto& a : s.agents) {
    if (!a.connected || !a.hasBody) continue;
    protocol::SphereAgentView v;
    v.id = a.id;
    v.pose =
        Eigen::Translation3d(a.pos_m) * Eigen::AngleAxisd(a.heading_rad, Eigen::Vector3d::UnitZ());
    v.radius_m = p.agent.radius_m;
    m.spheres.push_back(v);
  }
  return m;
}

}  // namespace scorpius::sim
