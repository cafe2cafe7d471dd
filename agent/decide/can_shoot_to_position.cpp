#include "agent/decide/can_shoot_to_position.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

constexpr double kElevationStep_rad = 5.0 * std::numbers::pi / 180.0;
constexpr int kPowerBisections = 14;  // 100 / 2^14: 0.006 power units

struct Blocker {
  double along_m;  // distance from the ball along the path
};

// Opponents standing on the straight path (within their reach of it) stop a ground ball.
std::vector<Blocker> blockersOnPath(const WorldModel& wm, const Eigen::Vector2d& from,
                                    const Eigen::Vector2d& to, const AgentParams& p) {
  std::vector<Blocker> out;
  const Eigen::Vector2d d = to - from;
  const double len = d.norm();
  if (len < 1e-9) return out;
  const Eigen::Vector2d u = d / len;
  for (const auto& o : wm.opponents) {
    const Eigen::Vector2d r = o.pos_m - from;
    const double along = r.dot(u);
    if (along <= 0.0 || along >= len) continue;
    const double lateral = std::abs(u.x() * r.y() - u.y() * r.x());
    if (lateral <= p.players.opponentReach_m) out.push_back({along});
  }
  return out;
}

// Horizontal speed when the ball has covered distance_m; 0 when it stops short.
double speedAt(const ball::Trajectory& ball, double distance_m) {
  const auto t = ball.timeToCover(distance_m);
  if (!t) return 0.0;
  return ball.at(*t).vel_mps.head<2>().norm();
}

double speedAt(const BallState& s, double distance_m, const ball::BallModelParams& bm) {
  return speedAt(ball::Trajectory(s, bm), distance_m);
}

bool clearsBlockers(const ball::Trajectory& ball, const std::vector<Blocker>& blockers,
                    const AgentParams& p) {
  for (const auto& b : blockers) {
    const auto t = ball.timeToCover(b.along_m);
    if (!t) return true;  // it stops before the blocker: the power check decides
    if (ball.at(*t).pos_m.z() <= p.players.maxInterceptHeight_m) return false;
  }
  return true;
}

// Least power (bisection) that keeps arrivalSpeed at distance; above max when none does.
double powerFor(const Eigen::Vector2d& ball, double dir, double elev, double distance,
                double arrival, const AgentParams& p) {
  if (elev <= 1e-6) {
    const double v0 = ball::rollingLaunchSpeed(distance, arrival, p.ballModel);
    return powerForSpeed(v0, false, p.body);
  }
  const double maxPower = p.body.maxKickForce;
  if (speedAt(launchedBall(ball, dir, elev, maxPower, p), distance, p.ballModel) < arrival) {
    return maxPower * 2.0;
  }
  double lo = 0.0, hi = maxPower;
  for (int i = 0; i < kPowerBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    const bool enough =
        speedAt(launchedBall(ball, dir, elev, mid, p), distance, p.ballModel) >= arrival;
    (enough ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

ShootToPositionTrace canShootToPosition(const WorldModel& wm, const ShotRequest& request,
                                        const AgentParams& p) {
  ShootToPositionTrace out;
  out.target_m = request.target_m;
  if (!wm.ball.known()) {
    out.refusal = Refusal::NoBall;
    return out;
  }
  const Eigen::Vector2d ball = wm.ballPos();
  const Eigen::Vector2d d = request.target_m - ball;
  out.distance_m = d.norm();
  const double dir = std::atan2(d.y(), d.x());
  const auto blockers = blockersOnPath(wm, ball, request.target_m, p);
  bool foundMin = false;
  for (double elev = 0.0; elev <= p.body.maxKickDegree_rad + 1e-9; elev += kElevationStep_rad) {
    const double power =
        request.fullPower ? p.body.maxKickForce
                          : powerFor(ball, dir, elev, out.distance_m, request.arrivalSpeed_mps, p);
    const BallState s = launchedBall(ball, dir, elev, std::min(power, p.body.maxKickForce), p);
    const ball::Trajectory flight(s, p.ballModel);
    if (!clearsBlockers(flight, blockers, p)) continue;
    if (!foundMin) out.minElevation_rad = elev;
    foundMin = true;
    const double arrival = speedAt(flight, out.distance_m);
    if (power > p.body.maxKickForce || arrival + 1e-9 < request.arrivalSpeed_mps) continue;
    out.ok = true;
    out.refusal = Refusal::Accepted;
    out.elevation_rad = elev;
    out.power = std::max(power, 1.0);  // the server clamps powers below 1 up to 1
    out.launchSpeed_mps = s.vel_mps.norm();
    out.arrivalSpeed_mps = arrival;
    return out;
  }
  out.refusal = foundMin ? Refusal::TooFar : Refusal::TooSteep;
  if (!foundMin) out.minElevation_rad = p.body.maxKickDegree_rad + kElevationStep_rad;
  return out;
}

}  // namespace scorpius::agent
