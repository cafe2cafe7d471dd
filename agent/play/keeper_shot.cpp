#include "agent/play/keeper_shot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agent/decide/shoot_to_goal.h"
#include "agent/decide/time_models.h"
#include "agent/play/goalie.h"

namespace scorpius::agent {
namespace {

constexpr double kBallRadius_m = 0.042;
// He acts on what he saw this long ago: one percept and one answer cycle.
constexpr double kSeeDelay_s = 0.04;
// go_to.cpp's drive law: the wanted speed brakes into the target, the force closes the
// velocity error within kResponse_s; the sphere follows at the drive's time constant.
constexpr double kResponse_s = 0.2;
constexpr double kBrakeDecel_mps2 = 2.0;
constexpr double kFinal_s = 0.25;
constexpr double kAreaSlack_m = 0.3;  // goalie.cpp: his penalty area check's slack
constexpr double kKeeperSearch_m = 4.0;
constexpr double kHeights[] = {0.0, 0.45, 0.6, 0.7, 0.75};  // ball centre over the line; 0: ground
constexpr double kLowBall_m = 0.5;  // a field player stops a ball lower than this

struct Keeper {
  Eigen::Vector2d pos, vel;
  void driveTowards(const Eigen::Vector2d& target, double dt, const BodyParams& b) {
    const Eigen::Vector2d err = target - pos;
    const double dist = err.norm();
    const double speed =
        std::min({b.maxSpeed_mps, std::sqrt(2.0 * kBrakeDecel_mps2 * dist), dist / kFinal_s});
    const Eigen::Vector2d want =
        dist > 1e-6 ? Eigen::Vector2d(err / dist * speed) : Eigen::Vector2d::Zero();
    Eigen::Vector2d u = want + (want - vel) * (b.driveTimeConstant_s / kResponse_s);
    if (u.norm() > b.maxSpeed_mps) u *= b.maxSpeed_mps / u.norm();
    vel += (u - vel) * (dt / b.driveTimeConstant_s);
    pos += vel * dt;
  }
};

const PlayerBelief* findKeeper(const WorldModel& wm) {
  if (const PlayerBelief* g = wm.opponentGoalie()) return g;
  const PlayerBelief* best = nullptr;
  for (const auto& o : wm.opponents) {
    const double d = (o.pos_m - wm.theirGoal()).norm();
    if (d < kKeeperSearch_m && (!best || d < (best->pos_m - wm.theirGoal()).norm())) best = &o;
  }
  return best;
}

bool inTheirPenaltyArea(const FieldGeometry& f, const Eigen::Vector2d& b) {
  return b.x() >= f.halfLength() - f.penaltyLength_m - kAreaSlack_m &&
         std::abs(b.y()) <= f.penaltyWidth_m / 2.0 + kAreaSlack_m;
}

// Their keeper rushes a ball in his area when no teammate of his is nearer (goalie.cpp).
bool keeperIsNearest(const WorldModel& wm, const PlayerBelief& keeper) {
  const double mine = (keeper.pos_m - wm.ballPos()).norm();
  return std::none_of(wm.opponents.begin(), wm.opponents.end(), [&](const PlayerBelief& o) {
    return o.id != keeper.id && (o.pos_m - wm.ballPos()).norm() < mine;
  });
}

// Where he heads for a ball he sees at b.
Eigen::Vector2d keeperTarget(const WorldModel& wm, bool rushes, const Eigen::Vector2d& b) {
  if (rushes && inTheirPenaltyArea(wm.field, b)) return b;
  return -guardPointFor(wm.field, -b);  // the mirror of our own guard spot
}

double reachAt(const WorldModel& wm, const Eigen::Vector3d& ball, const AgentParams& p) {
  const bool inArea = wm.field.halfLength() - ball.x() <= p.body.catchAreaDepth_m &&
                      std::abs(ball.y()) <= p.body.catchAreaHalfWidth_m;
  return inArea ? p.body.catchReach_m : p.body.radius_m + kBallRadius_m;
}

bool clearsFieldPlayers(const WorldModel& wm, const PlayerBelief& keeper,
                        const ball::Trajectory& path, const Eigen::Vector2d& from,
                        const Eigen::Vector2d& target, const AgentParams& p) {
  const Eigen::Vector2d d = target - from;
  const double len = d.norm();
  const Eigen::Vector2d u = d / len;
  for (const auto& o : wm.opponents) {
    if (o.id == keeper.id) continue;
    const Eigen::Vector2d r = o.pos_m - from;
    const double along = r.dot(u);
    if (along <= 0.0 || along >= len) continue;
    if (std::abs(u.x() * r.y() - u.y() * r.x()) > p.players.opponentReach_m) continue;
    const auto t = path.timeToCover(along);
    if (!t || path.at(*t).pos_m.z() <= kLowBall_m) return false;
  }
  return true;
}

}  // namespace

double keeperClearance(const WorldModel& wm, const PlayerBelief& keeper,
                       const ball::Trajectory& path, double distance_m, double wait_s,
                       const AgentParams& p, const KeeperShotParams& k) {
  const bool rushes = keeperIsNearest(wm, keeper);
  const Eigen::Vector2d rest = wm.ballPos();
  Keeper g{keeper.pos_m, keeper.vel_mps};
  const auto flight = path.timeToCover(distance_m);
  if (!flight) return -1e9;
  // The ball he sees at time t (from the start of our run-up to the kick).
  const auto seen = [&](double t) -> Eigen::Vector2d {
    const double ts = t - kSeeDelay_s - wait_s;
    return ts <= 0.0 ? rest : Eigen::Vector2d(path.at(ts).pos_m.head<2>());
  };
  double t = 0.0;
  for (; t < wait_s; t += k.step_s)
    g.driveTowards(keeperTarget(wm, rushes, seen(t)), k.step_s, p.body);
  double least = 1e9;
  for (double f = 0.0; f <= *flight + 1e-9; f += k.step_s, t += k.step_s) {
    const Eigen::Vector3d b = path.at(std::min(f, *flight)).pos_m;
    const Eigen::Vector3d c(g.pos.x(), g.pos.y(), p.body.radius_m);
    least = std::min(least, (b - c).norm() - reachAt(wm, b, p));
    g.driveTowards(keeperTarget(wm, rushes, seen(t)), k.step_s, p.body);
  }
  return least;
}

KeeperShot findKeeperShot(const WorldModel& wm, const AgentParams& p, const KeeperShotParams& k) {
  KeeperShot best;
  const PlayerBelief* keeper = wm.ball.known() ? findKeeper(wm) : nullptr;
  if (!keeper || (wm.theirGoal() - wm.ballPos()).norm() > k.maxDistance_m) {
    best.reason = keeper ? "too far from their goal" : "no ball or no keeper seen";
    return best;
  }
  const Eigen::Vector2d ball = wm.ballPos();
  const double half = wm.field.goalWidth_m / 2.0 - k.postMargin_m;
  const int n = std::max(2, k.lateralTargets);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d target{wm.field.halfLength(), -half + 2.0 * half * i / (n - 1)};
    const Eigen::Vector2d d = target - ball;
    const double dir = std::atan2(d.y(), d.x());
    const double wait = timeBehindBall(wm, dir, p);
    for (const double h : kHeights) {
      const auto elev = h > 0.0 ? elevationForHeight(ball, target, h, p) : std::optional(0.0);
      if (!elev) continue;
      const ball::Trajectory path(launchedBall(ball, dir, *elev, p.body.maxKickForce, p),
                                  p.ballModel);
      const auto tb = path.timeToCover(d.norm());
      if (!tb || path.at(*tb).pos_m.z() >= wm.field.goalHeight_m - kBallRadius_m) continue;
      if (!clearsFieldPlayers(wm, *keeper, path, ball, target, p)) continue;
      ++best.tried;
      const double c = keeperClearance(wm, *keeper, path, d.norm(), wait, p, k);
      if (c > best.clearance_m) {
        best.clearance_m = c;
        best.target_m = target;
        best.height_m = h;
        best.elevation_rad = *elev;
      }
    }
  }
  best.ok = best.tried > 0 && best.clearance_m > k.margin_m;
  char buf[112];
  if (best.tried == 0) {
    std::snprintf(buf, sizeof buf, "no target clears the field players");
  } else {
    std::snprintf(buf, sizeof buf, "best y %.2f z %.2f: %.2f m beyond his reach (need %.2f)",
                  best.target_m.y(), best.height_m, best.clearance_m, k.margin_m);
  }
  best.reason = buf;
  return best;
}

KickToOrder keeperShotOrder(const KeeperShot& s, const AgentParams& p) {
  return {s.target_m, p.body.maxKickForce, s.elevation_rad, p.shoot.alignTolerance_rad};
}

}  // namespace scorpius::agent
