#include "agent/decide/shoot_to_goal.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "agent/decide/can_shoot_to_position.h"
#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

constexpr double kPathStep_m = 0.25;      // the reach changes with the ball's height: sample finely
constexpr double kEnoughDt_s = 0.5;       // a target this safe is as good as any safer one
constexpr double kCentreWeight_s = 0.05;  // dt worth giving up for the middle of the goal
constexpr double kAerialWeight_s = 0.05;  // dt worth giving up for a ground ball (no bar to miss)
constexpr double kGoalieSearch_m = 4.0;   // an unnumbered keeper: the opponent this near the goal
constexpr double kElevationStep_rad = 0.5 * kPi / 180.0;  // scan for the wanted height
constexpr double kBallRadius_m =
    0.042;  // margin under the crossbar (the referee counts the centre)

const PlayerBelief* findGoalie(const WorldModel& wm) {
  if (const PlayerBelief* g = wm.opponentGoalie()) return g;
  const PlayerBelief* best = nullptr;
  for (const auto& o : wm.opponents) {
    const double d = (o.pos_m - wm.theirGoal()).norm();
    if (d < kGoalieSearch_m && (!best || d < (best->pos_m - wm.theirGoal()).norm())) best = &o;
  }
  return best;
}

double heightAt(const BallState& s, double distance_m, const AgentParams& p) {
  const auto t = ball::timeToCover(s, distance_m, p.ballModel);
  return t ? ball::predict(s, *t, p.ballModel).pos_m.z() : -1.0;
}

// The goalie's horizontal reach of a ball at height z at point xy: its catch reach inside its
// catch area, its body elsewhere; both are spheres round its centre, so a high ball needs a
// nearer goalie. Negative when the ball is out of his reach at any horizontal distance.
double goalieReachAt(const WorldModel& wm, const Eigen::Vector2d& xy, double z,
                     const AgentParams& p) {
  const bool inArea = wm.field.halfLength() - xy.x() <= p.body.catchAreaDepth_m &&
                      std::abs(xy.y()) <= p.body.catchAreaHalfWidth_m;
  if (!inArea && z > p.players.maxInterceptHeight_m) return -1.0;
  const double reach = inArea ? p.players.goalieReach_m : p.players.opponentReach_m;
  const double dz = z - p.body.radius_m;
  return std::abs(dz) >= reach ? -1.0 : std::sqrt(reach * reach - dz * dz);
}

// Fills Tg, Tb and dt from the path point where the goalie is soonest relative to the ball.
void timeAgainstGoalie(const WorldModel& wm, const PlayerBelief* goalie, const BallState& shot,
                       double distance_m, ShootTargetTrace& t, const AgentParams& p) {
  const auto tb = ball::timeToCover(shot, distance_m, p.ballModel);
  t.Tb_s = tb ? *tb + p.body.kickDelay_s : kNoGoalieTime_s;
  t.Tg_s = kNoGoalieTime_s;
  t.dt_s = t.Tg_s - (t.Tb_s + t.Tr_s);
  if (!goalie || !tb) {
    if (!tb) t.dt_s = -kNoGoalieTime_s;
    return;
  }
  t.goalie = goalie->id;
  const Eigen::Vector2d from = shot.pos_m.head<2>();
  const Eigen::Vector2d u = (t.shot.target_m - from).normalized();
  // Up to a hundred questions to the same ball: its contacts are solved once (same doubles).
  const ball::Trajectory path(shot, p.ballModel);
  const int steps = std::max(1, static_cast<int>(std::ceil(distance_m / kPathStep_m)));
  for (int i = 1; i <= steps; ++i) {
    const double s = distance_m * i / steps;
    const auto tbi = path.timeToCover(s);
    if (!tbi) break;
    const Eigen::Vector2d xy = from + s * u;
    const double reach = goalieReachAt(wm, xy, path.at(*tbi).pos_m.z(), p);
    if (reach < 0.0) continue;
    const double tb_i = *tbi + p.body.kickDelay_s;
    const double gap = std::max(0.0, (xy - goalie->pos_m).norm() - reach);
    if (p.players.reaction_s + gap / p.body.maxSpeed_mps - (tb_i + t.Tr_s) >= t.dt_s) continue;
    const double tg_i =
        p.players.reaction_s + playerTimeTo(goalie->pos_m, goalie->vel_mps, xy, reach, p.body);
    const double dt_i = tg_i - (tb_i + t.Tr_s);
    if (dt_i < t.dt_s) {
      t.dt_s = dt_i;
      t.Tg_s = tg_i;
      t.Tb_s = tb_i;
    }
  }
}

// Field players on the path stop a ball lower than maxInterceptHeight where they stand; the
// goalie is timed separately.
bool clearsFieldPlayers(const WorldModel& wm, const PlayerBelief* goalie, const BallState& s,
                        const Eigen::Vector2d& target, const AgentParams& p) {
  const Eigen::Vector2d from = s.pos_m.head<2>();
  const Eigen::Vector2d d = target - from;
  const double len = d.norm();
  if (len < 1e-9) return true;
  const Eigen::Vector2d u = d / len;
  std::optional<ball::Trajectory> path;  // solved on the first player near the line
  for (const auto& o : wm.opponents) {
    if (&o == goalie) continue;
    const Eigen::Vector2d r = o.pos_m - from;
    const double along = r.dot(u);
    if (along <= 0.0 || along >= len) continue;
    if (std::abs(u.x() * r.y() - u.y() * r.x()) > p.players.opponentReach_m) continue;
    if (!path) path.emplace(s, p.ballModel);
    const auto t = path->timeToCover(along);
    const double z = t ? path->at(*t).pos_m.z() : -1.0;
    if (z <= p.players.maxInterceptHeight_m) return false;
  }
  return true;
}

// "Shoot to position" for an aerial target: full power at the elevation that reaches height_m.
ShootToPositionTrace aerialShot(const WorldModel& wm, const PlayerBelief* goalie,
                                const Eigen::Vector2d& target, double height_m,
                                const AgentParams& p) {
  ShootToPositionTrace out;
  out.target_m = target;
  if (!wm.ball.known()) {
    out.refusal = Refusal::NoBall;
    return out;
  }
  const Eigen::Vector2d ball = wm.ballPos();
  const Eigen::Vector2d d = target - ball;
  out.distance_m = d.norm();
  const auto elev = elevationForHeight(ball, target, height_m, p);
  if (!elev) {
    out.refusal = Refusal::TooSteep;
    out.minElevation_rad = p.body.maxKickDegree_rad;
    return out;
  }
  const BallState s = launchedBall(ball, std::atan2(d.y(), d.x()), *elev, p.body.maxKickForce, p);
  out.minElevation_rad = *elev;
  out.elevation_rad = *elev;
  out.power = p.body.maxKickForce;
  out.launchSpeed_mps = s.vel_mps.norm();
  if (const auto t = ball::timeToCover(s, out.distance_m, p.ballModel)) {
    out.arrivalSpeed_mps = ball::predict(s, *t, p.ballModel).vel_mps.head<2>().norm();
  }
  if (!clearsFieldPlayers(wm, goalie, s, target, p)) {
    out.refusal = Refusal::TooSteep;  // the height that scores does not clear the players
    return out;
  }
  out.ok = true;
  out.refusal = Refusal::Accepted;
  return out;
}

bool underTheBar(const WorldModel& wm, const ShootToPositionTrace& shot, const AgentParams& p) {
  const Eigen::Vector2d d = shot.target_m - wm.ballPos();
  const BallState s = launchedBall(wm.ballPos(), std::atan2(d.y(), d.x()), shot.elevation_rad,
                                   p.body.maxKickForce, p);
  return heightAt(s, shot.distance_m, p) < wm.field.goalHeight_m - kBallRadius_m;
}

double targetHeight(int level, const WorldModel& wm, const AgentParams& p) {
  const int levels = std::max(1, p.shoot.heightTargets);
  if (level == 0) return 0.0;
  const double top = wm.field.goalHeight_m - p.shoot.crossbarMargin_m;
  if (levels == 2) return top;
  return p.shoot.lowestAerial_m + (top - p.shoot.lowestAerial_m) * (level - 1) / (levels - 2);
}

}  // namespace

std::optional<double> elevationForHeight(const Eigen::Vector2d& ball,
                                         const Eigen::Vector2d& target_m, double height_m,
                                         const AgentParams& p) {
  const Eigen::Vector2d d = target_m - ball;
  const double dir = std::atan2(d.y(), d.x());
  const double dist = d.norm();
  double prevElev = 0.0;
  double prevZ = heightAt(launchedBall(ball, dir, 0.0, p.body.maxKickForce, p), dist, p);
  for (double e = kElevationStep_rad; e <= p.body.maxKickDegree_rad + 1e-9;
       e += kElevationStep_rad) {
    const double z = heightAt(launchedBall(ball, dir, e, p.body.maxKickForce, p), dist, p);
    if (z >= height_m && prevZ < height_m && prevZ >= 0.0) {
      // Linear between the two scanned elevations: 0.5 degree apart, well under the noise.
      return prevElev + (e - prevElev) * (height_m - prevZ) / (z - prevZ);
    }
    prevElev = e;
    prevZ = z;
  }
  return std::nullopt;
}

ShootTrace shootToGoal(const WorldModel& wm, const AgentParams& p) {
  ShootTrace out;
  out.evaluated = true;
  const int n = std::max(1, p.shoot.goalTargets);
  const int levels = std::max(1, p.shoot.heightTargets);
  const double half = std::max(0.0, wm.field.goalWidth_m / 2 - p.shoot.postMargin_m);
  const PlayerBelief* goalie = findGoalie(wm);
  out.targets.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(levels));
  double best = -1e9;
  // Ground targets first (indices 0..n-1 as with one level), then each aerial level.
  for (int level = 0; level < levels; ++level) {
    const double z = targetHeight(level, wm, p);
    for (int i = 0; i < n; ++i) {
      ShootTargetTrace t;
      t.height_m = z;
      const double y = n == 1 ? 0.0 : -half + 2.0 * half * i / (n - 1);
      const Eigen::Vector2d target{wm.field.halfLength(), y};
      if (level == 0) {
        t.shot = canShootToPosition(wm, {target, p.shoot.shotArrivalSpeed_mps, true}, p);
      } else {
        t.shot = aerialShot(wm, goalie, target, z, p);
      }
      if (t.shot.refusal != Refusal::NoBall && t.shot.refusal != Refusal::NotEvaluated) {
        const Eigen::Vector2d d = target - wm.ballPos();
        const double dir = std::atan2(d.y(), d.x());
        t.Tr_s = timeBehindBall(wm, dir, p);
        const BallState shot =
            launchedBall(wm.ballPos(), dir, t.shot.elevation_rad, p.body.maxKickForce, p);
        timeAgainstGoalie(wm, goalie, shot, t.shot.distance_m, t, p);
      }
      // A ball lifted over a player on the way may still be rising at the goal: over the bar.
      if (t.shot.ok && !underTheBar(wm, t.shot, p)) {
        t.shot.ok = false;
        t.shot.refusal = Refusal::TooSteep;
      }
      t.ok = t.shot.ok && t.dt_s > p.shoot.minDt_s;
      t.refusal = t.ok ? Refusal::Accepted : (t.shot.ok ? Refusal::GoalieFaster : t.shot.refusal);
      // More dt than kEnoughDt_s buys nothing; then the target nearer the middle, and a
      // ground ball, are safer against the kick's direction and elevation noise.
      const double score = std::min(t.dt_s, kEnoughDt_s) -
                           kCentreWeight_s * (half > 0 ? std::abs(y) / half : 0.0) -
                           (level > 0 ? kAerialWeight_s : 0.0);
      if (t.ok && score > best) {
        best = score;
        out.chosen = static_cast<int>(out.targets.size());
      }
      out.targets.push_back(t);
    }
  }
  out.ok = out.chosen >= 0;
  return out;
}

}  // namespace scorpius::agent
