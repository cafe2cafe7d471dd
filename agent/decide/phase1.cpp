#include "agent/decide/phase1.h"

#include <cmath>

#include "agent/decide/can_dribble.h"
#include "agent/decide/find_opponent_to_mark.h"
#include "agent/decide/shoot_to_goal.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

// The field frame is the own-side frame turned by pi for the right team.
struct ToField {
  Side side;
  [[nodiscard]] Eigen::Vector2d p(const Eigen::Vector2d& own) const { return toField(side, own); }
  [[nodiscard]] double a(double own_rad) const { return angleToField(side, own_rad); }
};

void mirror(const ToField& f, ShootToPositionTrace& s) {
  s.target_m = f.p(s.target_m);
}

void mirror(const ToField& f, PassTrace& pass) {
  for (auto& c : pass.candidates) {
    c.target_m = f.p(c.target_m);
    mirror(f, c.shot);
    for (auto& o : c.opponents) o.p_m = f.p(o.p_m);
  }
}

void mirror(const ToField& f, MarkTrace& m) {
  const Eigen::Vector2d a = f.p(m.areaMin_m), b = f.p(m.areaMax_m);
  m.areaMin_m = a.cwiseMin(b);
  m.areaMax_m = a.cwiseMax(b);
  m.markPoint_m = f.p(m.markPoint_m);
  for (auto& c : m.candidates) c.pos_m = f.p(c.pos_m);
}

}  // namespace

Phase1Result runPhase1(const WorldModel& wm, const Phase1Inputs& in, const AgentParams& p) {
  Phase1Result r;
  r.shoot = shootToGoal(wm, p);
  const PassChooser secure = [](const PlayerBelief&) { return PassRequest{}; };
  r.pass = evaluatePasses(wm, in.choosePass ? in.choosePass : secure, p);
  r.dribble = canDribble(wm, in.dribbleDirection_rad, p);
  r.mark = findOpponentToMark(wm, in.markArea, in.markMode, p);
  return r;
}

void writePhase1Trace(DecisionTrace& trace, const WorldModel& wm, const Phase1Result& r,
                      const AgentParams& p, double horizon_s) {
  const ToField f{wm.self.side};
  trace.player = wm.self;
  trace.cycle = wm.cycle;
  trace.time_s = wm.gameTime_s;
  trace.selfPos_m = f.p(wm.me.pos_m);
  trace.ball = wm.ball.state;
  trace.ball.pos_m.head<2>() = f.p(wm.ball.state.pos_m.head<2>());
  trace.ball.vel_mps.head<2>() = f.p(wm.ball.state.vel_mps.head<2>());
  trace.ballConfidence = wm.ball.confidence;
  trace.ballPath_m.clear();
  // ball::predictPath's points, written straight into the trace's buffer (no path vector).
  const double step = trace.pathStep_s;
  if (wm.ball.known() && step > 0.0 && horizon_s >= 0.0) {
    const int n = static_cast<int>(std::floor(horizon_s / step + 1e-9));
    const ball::Trajectory path(trace.ball, p.ballModel);
    for (int i = 0; i <= n; ++i) trace.ballPath_m.push_back(path.at(i * step).pos_m.head<2>());
  }
  trace.shoot = r.shoot;
  for (auto& t : trace.shoot.targets) mirror(f, t.shot);
  trace.pass = r.pass;
  mirror(f, trace.pass);
  trace.dribble = r.dribble;
  trace.dribble.apex_m = f.p(trace.dribble.apex_m);
  trace.dribble.predictedBall_m = f.p(trace.dribble.predictedBall_m);
  trace.dribble.direction_rad = f.a(trace.dribble.direction_rad);
  trace.mark = r.mark;
  mirror(f, trace.mark);
}

}  // namespace scorpius::agent
