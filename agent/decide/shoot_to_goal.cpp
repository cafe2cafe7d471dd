#include "agent/decide/shoot_to_goal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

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
constexpr double kElevationTol_rad = 1e-12;  // the search stops here: far below the kick noise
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

double heightAt(const ball::Trajectory& path, double distance_m) {
  const auto t = path.timeToCover(distance_m);
  return t ? path.at(*t).pos_m.z() : -1.0;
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

// The most goalieReachAt can be at xy, at any height.
double goalieReachBound(const WorldModel& wm, const Eigen::Vector2d& xy, const AgentParams& p) {
  const bool inArea = wm.field.halfLength() - xy.x() <= p.body.catchAreaDepth_m &&
                      std::abs(xy.y()) <= p.body.catchAreaHalfWidth_m;
  return inArea ? p.players.goalieReach_m : p.players.opponentReach_m;
}

// The goalie's lower-bound times to the path points of one lateral target and to its blocks
// of points (NaN: not asked yet). Its heights share the points (the same line, distance and
// step), and those bounds depend on the points alone: each is worked out once for all of them.
struct GoalieBounds {
  double distance_m = -1.0;
  int steps = 0;
  std::vector<double> point;  // per point k of the visit
  std::vector<double> block;  // per block, by its first point / kBoundBlock

  void prepare(double distance, int pathSteps) {
    if (distance == distance_m && pathSteps == steps) return;
    distance_m = distance;
    steps = pathSteps;
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    point.assign(static_cast<std::size_t>(pathSteps), unknown);
    block.assign(static_cast<std::size_t>((pathSteps + kBoundBlock - 1) / kBoundBlock), unknown);
  }
  template <typename Compute>
  static double cached(double& slot, Compute&& compute) {
    if (std::isnan(slot)) slot = compute();
    return slot;
  }
};

// Fills Tg, Tb and dt from the path point where the goalie is soonest relative to the ball.
// `bounds` holds the goalie's bounds for this lateral target (shared by its heights).
void timeAgainstGoalie(const WorldModel& wm, const PlayerBelief* goalie, const BallState& shot,
                       const ball::Trajectory& path, double distance_m, ShootTargetTrace& t,
                       BoundScratch& scratch, GoalieBounds& bounds, const AgentParams& p) {
  const auto tb = path.timeToCover(distance_m);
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
  // Every point is bounded first without the ball model: the ball only ever slows down (drag,
  // contacts, rolling), so its time to cover s is convex in s and at most the chord's
  // (s / d) times its time to the line; the goalie's reach is at most his catch reach. With
  // playerTimeLowerBound <= playerTimeTo no margin is below that bound, and a run of points
  // is bounded at once by the nearest point of its segment and its latest ball. Only the
  // points whose bound can still beat the least margin ask the trajectory, then the drive
  // (exact prunes: the least margin and its point do not change).
  const int steps = std::max(1, static_cast<int>(std::ceil(distance_m / kPathStep_m)));
  const double maxReach = std::max(p.players.goalieReach_m, p.players.opponentReach_m);
  constexpr double kSlack_s = 1e-9;  // rounding of the ball times against their chord
  // Point k of the visit is path point i = k + 1 (i = steps is on the line).
  const auto pointAt = [&](int i) -> Eigen::Vector2d {
    return from + (distance_m * i / steps) * u;
  };
  const auto reachBound = [&](const Eigen::Vector2d& xy) { return goalieReachBound(wm, xy, p); };
  const auto latestBall = [&](int i) {
    return p.body.kickDelay_s + *tb * (static_cast<double>(i) / steps) + t.Tr_s + kSlack_s;
  };
  bounds.prepare(distance_m, steps);
  const auto blockBound = [&](int first, int last) {
    const double toSegment =
        GoalieBounds::cached(bounds.block[static_cast<std::size_t>(first / kBoundBlock)], [&] {
          return playerTimeLowerBoundToSegment(goalie->pos_m, goalie->vel_mps, pointAt(first + 1),
                                               pointAt(last + 1), maxReach, p.body);
        });
    return p.players.reaction_s + toSegment - latestBall(last + 1);
  };
  // Inside a block the ball's time is bounded by the chord between the block's ends (the
  // time is convex in s everywhere, so on every interval), which is far tighter than the
  // chord of the whole path: two model times per block spare most points their visit.
  double chordFirst_s = 0.0, chordSlope_s = 0.0;  // per point index, from the block's first
  int chordFrom = -1;                             // -1: no chord, the whole path's
  const auto enterBlock = [&](int first, int last) {
    chordFrom = -1;
    const auto t0 = path.timeToCover(distance_m * (first + 1) / steps);
    const auto t1 = path.timeToCover(distance_m * (last + 1) / steps);
    if (!t0 || !t1) return;
    chordFrom = first;
    chordFirst_s = *t0;
    chordSlope_s = last > first ? (*t1 - *t0) / (last - first) : 0.0;
  };
  const auto pointBound = [&](int k) -> std::optional<double> {
    const double latest = chordFrom < 0 ? latestBall(k + 1)
                                        : p.body.kickDelay_s + chordFirst_s +
                                              chordSlope_s * (k - chordFrom) + t.Tr_s + kSlack_s;
    // The reach at a point is at most its catch reach inside the catch area, the body's
    // outside (goalieReachAt), whatever the ball's height there.
    const double toPoint = GoalieBounds::cached(bounds.point[static_cast<std::size_t>(k)], [&] {
      const Eigen::Vector2d xy = pointAt(k + 1);
      return playerTimeLowerBound(goalie->pos_m, goalie->vel_mps, xy, reachBound(xy), p.body);
    });
    return p.players.reaction_s + toPoint - latest;
  };
  LeastMargin least{t.dt_s};
  const auto visit = [&](int k) {
    const int i = k + 1;
    const double s = distance_m * i / steps;
    const auto tbi = path.timeToCover(s);
    if (!tbi) return;
    const Eigen::Vector2d xy = from + s * u;
    const double reach = goalieReachAt(wm, xy, path.at(*tbi).pos_m.z(), p);
    if (reach < 0.0) return;
    const double tb_i = *tbi + p.body.kickDelay_s;
    const double tgLow = p.players.reaction_s +
                         playerTimeLowerBound(goalie->pos_m, goalie->vel_mps, xy, reach, p.body);
    if (least.pruned(tgLow - (tb_i + t.Tr_s), k)) return;
    const double tg_i =
        p.players.reaction_s + playerTimeTo(goalie->pos_m, goalie->vel_mps, xy, reach, p.body);
    const double dt_i = tg_i - (tb_i + t.Tr_s);
    if (!least.improves(dt_i, k)) return;
    least = {dt_i, k};
    t.dt_s = dt_i;
    t.Tg_s = tg_i;
    t.Tb_s = tb_i;
  };
  visitBlocksByBound(steps, least, blockBound, enterBlock, pointBound, visit, scratch.blocks,
                     scratch.points);
}

// Field players on the path stop a ball lower than maxInterceptHeight where they stand; the
// goalie is timed separately.
bool clearsFieldPlayers(const WorldModel& wm, const PlayerBelief* goalie, const BallState& s,
                        const ball::Trajectory& path, const Eigen::Vector2d& target,
                        const AgentParams& p) {
  const Eigen::Vector2d from = s.pos_m.head<2>();
  const Eigen::Vector2d d = target - from;
  const double len = d.norm();
  if (len < 1e-9) return true;
  const Eigen::Vector2d u = d / len;
  for (const auto& o : wm.opponents) {
    if (&o == goalie) continue;
    const Eigen::Vector2d r = o.pos_m - from;
    const double along = r.dot(u);
    if (along <= 0.0 || along >= len) continue;
    if (std::abs(u.x() * r.y() - u.y() * r.x()) > p.players.opponentReach_m) continue;
    const auto t = path.timeToCover(along);
    const double z = t ? path.at(*t).pos_m.z() : -1.0;
    if (z <= p.players.maxInterceptHeight_m) return false;
  }
  return true;
}

// "Shoot to position" for an aerial target: full power at the elevation that reaches height_m.
// `path` gets the launched ball's trajectory, for the goalie timing and the bar check.
ShootToPositionTrace aerialShot(const WorldModel& wm, const PlayerBelief* goalie,
                                const Eigen::Vector2d& target, double height_m,
                                std::optional<ball::Trajectory>& path, const AgentParams& p) {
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
  path.emplace(s, p.ballModel);
  if (const auto t = path->timeToCover(out.distance_m)) {
    out.arrivalSpeed_mps = path->at(*t).vel_mps.head<2>().norm();
  }
  if (!clearsFieldPlayers(wm, goalie, s, *path, target, p)) {
    out.refusal = Refusal::TooSteep;  // the height that scores does not clear the players
    return out;
  }
  out.ok = true;
  out.refusal = Refusal::Accepted;
  return out;
}

// `path`: the full-power kick at the shot's elevation towards its target.
bool underTheBar(const WorldModel& wm, const ShootToPositionTrace& shot,
                 const ball::Trajectory& path) {
  return heightAt(path, shot.distance_m) < wm.field.goalHeight_m - kBallRadius_m;
}

// A full-power kick's first flight towards a point distance_m away, as a function of the
// elevation e. Linear drag keeps the axes apart, so on the flight's way to the line the model's
// own formulas (ball_model.cpp flyFor) solve in closed form: with a = k d / (v cos e) the ball
// is there at t = -ln(1 - a) / k, at height Z(e) = h0 + d tan e + (g / k^2) (a + ln(1 - a)).
// Z is the model's height at the line as long as Z >= h0 (the flight has not come down
// before it; z(t) is concave). dZ/de = (d / cos^2 e) (1 - (g d / v^2) tan e / (1 - a)), and
// tan e / (1 - a) grows with e, so Z rises to one apex e* and falls after it.
struct DirectFlight {
  double distance_m;
  double speed_mps;
  const ball::BallModelParams& model;

  [[nodiscard]] double a(double e) const {
    return model.airDecay_per_s * distance_m / (speed_mps * std::cos(e));
  }
  // The elevation from which on the horizontal speed no longer carries the ball that far.
  [[nodiscard]] double reach() const {
    const double c = model.airDecay_per_s * distance_m / speed_mps;
    return c < 1.0 ? std::acos(c) : 0.0;
  }
  [[nodiscard]] double height(double e) const {
    const double k = model.airDecay_per_s;
    const double ae = a(e);
    return model.restHeight_m + distance_m * std::tan(e) +
           model.gravity_mps2 / (k * k) * (ae + std::log1p(-ae));
  }
  [[nodiscard]] double slope(double e) const {
    const double k = model.airDecay_per_s;
    const double ae = a(e);
    const double c = std::cos(e);
    return distance_m / (c * c) - model.gravity_mps2 / (k * k) * ae * ae * std::tan(e) / (1.0 - ae);
  }
};

// The largest e in [lo, hi] with holds(e), for a predicate that holds up to one point.
template <typename Pred>
double bisect(Pred holds, double lo, double hi) {
  while (hi - lo > kElevationTol_rad) {
    const double mid = 0.5 * (lo + hi);
    (holds(mid) ? lo : hi) = mid;
  }
  return lo;
}

// Z(e) = height on [lo, hi], where Z rises from below height to at least height: Newton's
// steps kept inside the shrinking bracket, bisection when a step would leave it.
double risingRoot(const DirectFlight& f, double height, double lo, double hi) {
  double e = hi;
  for (int i = 0; i < 60 && hi - lo > kElevationTol_rad; ++i) {
    const double r = f.height(e) - height;
    (r >= 0.0 ? hi : lo) = e;
    const double s = f.slope(e);
    double next = s > 0.0 ? e - r / s : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - e) < kElevationTol_rad) return next;
    e = next;
  }
  return hi;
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
  const DirectFlight f{(target_m - ball).norm(),
                       p.body.kickSpeedPerPowerAir_mps * p.body.maxKickForce, p.ballModel};
  const double eMax = p.body.maxKickDegree_rad;
  // Never that far in flight, or no higher than a ground ball (that is no aerial target).
  if (!(f.reach() > 0.0) || eMax <= 0.0 || height_m <= f.height(0.0)) return std::nullopt;
  // Z rises up to its apex e* and falls after it; only its rising part is searched, so the
  // answer is the lowest elevation, as the former upward scan found it.
  double top = std::min(eMax, f.reach() * (1.0 - 1e-12));
  if (f.slope(top) < 0.0) top = bisect([&](double e) { return f.slope(e) >= 0.0; }, 0.0, top);
  if (f.height(top) < height_m) return std::nullopt;
  return risingRoot(f, height_m, 0.0, top);
}

ShootTrace shootToGoal(const WorldModel& wm, const AgentParams& p) {
  ShootTrace out;
  out.evaluated = true;
  const int n = std::max(1, p.shoot.goalTargets);
  const int levels = std::max(1, p.shoot.heightTargets);
  const double half = std::max(0.0, wm.field.goalWidth_m / 2 - p.shoot.postMargin_m);
  const PlayerBelief* goalie = findGoalie(wm);
  BoundScratch scratch;
  std::vector<GoalieBounds> goalieBounds(static_cast<std::size_t>(n));
  std::vector<double> behindTime(static_cast<std::size_t>(n),
                                 std::numeric_limits<double>::quiet_NaN());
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
      // One solved trajectory of the full-power kick answers every question below (the same
      // doubles as the free functions of ball_model.h, so the verdicts do not change).
      std::optional<ball::Trajectory> path;
      if (level == 0) {
        t.shot = canShootToPosition(wm, {target, p.shoot.shotArrivalSpeed_mps, true}, p, path);
      } else {
        t.shot = aerialShot(wm, goalie, target, z, path, p);
      }
      const bool launched =
          t.shot.refusal != Refusal::NoBall && t.shot.refusal != Refusal::NotEvaluated;
      if (launched) {
        const Eigen::Vector2d d = target - wm.ballPos();
        const double dir = std::atan2(d.y(), d.x());
        // Every level of a lateral target is the same kick direction: the same Tr.
        double& tr = behindTime[static_cast<std::size_t>(i)];
        if (std::isnan(tr)) tr = timeBehindBall(wm, dir, p);
        t.Tr_s = tr;
        const BallState shot =
            launchedBall(wm.ballPos(), dir, t.shot.elevation_rad, p.body.maxKickForce, p);
        if (!path) path.emplace(shot, p.ballModel);
        timeAgainstGoalie(wm, goalie, shot, *path, t.shot.distance_m, t, scratch,
                          goalieBounds[static_cast<std::size_t>(i)], p);
      }
      // A ball lifted over a player on the way may still be rising at the goal: over the bar.
      if (t.shot.ok && launched && !underTheBar(wm, t.shot, *path)) {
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
