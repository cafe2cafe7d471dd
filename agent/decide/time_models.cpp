#include "agent/decide/time_models.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace scorpius::agent {
namespace {

// Standing within this angle of the line behind the ball, we walk straight to the kick point;
// beyond it we circle the ball at kDetourRadius_m so we do not push it the wrong way.
constexpr double kStraightApproach_rad = std::numbers::pi / 3;
constexpr double kDetourRadius_m = 0.6;

}  // namespace

double travelTime(double distance_m, const BodyParams& body, double v0_mps) {
  if (distance_m <= 0.0) return 0.0;
  const double vT = body.maxSpeed_mps;
  const double tau = body.driveTimeConstant_s;
  const double v0 = std::clamp(v0_mps, 0.0, vT);
  double t = distance_m / vT + tau * (1.0 - v0 / vT);  // the asymptote: a good first guess
  for (int i = 0; i < 6; ++i) {
    const double e = std::exp(-t / tau);
    const double f = vT * t - (vT - v0) * tau * (1.0 - e) - distance_m;
    const double df = vT - (vT - v0) * e;
    if (df <= 1e-9) break;
    const double next = std::max(0.0, t - f / df);
    // A fixed point repeats itself: the remaining steps would give the same bits.
    if (next == t) break;
    t = next;
  }
  return t;
}

double travelTimeLowerBound(double distance_m, const BodyParams& body, double v0_mps) {
  if (distance_m <= 0.0) return 0.0;
  const double vT = body.maxSpeed_mps;
  const double tau = body.driveTimeConstant_s;
  const double v0 = std::clamp(v0_mps, 0.0, vT);
  // vT t^2 + (v0 tau - d) t - d tau = 0, its positive root.
  const double b = distance_m - v0 * tau;
  const double t = (b + std::sqrt(b * b + 4.0 * vT * distance_m * tau)) / (2.0 * vT);
  // travelTime's Newton steps come down onto the root from above, so they end at or above it;
  // the slack covers the rounding of both.
  constexpr double kSlack = 1e-9;
  return std::max(0.0, t * (1.0 - kSlack) - kSlack);
}

double travelDistance(double t_s, const BodyParams& body) {
  const double tau = body.driveTimeConstant_s;
  return body.maxSpeed_mps * (t_s - tau * (1.0 - std::exp(-t_s / tau)));
}

namespace {

// What a player still has to run to come within reach of `to`, and its speed along that line
// already; nullopt when it is in reach. Shared by the exact time and its lower bound.
struct RunLeft {
  double distance_m;
  double alongSpeed_mps;
};

std::optional<RunLeft> runLeft(const Eigen::Vector2d& from, const Eigen::Vector2d& vel,
                               const Eigen::Vector2d& to, double reach_m) {
  const Eigen::Vector2d d = to - from;
  const double dist = d.norm();
  if (dist <= reach_m) return std::nullopt;
  const double along = dist > 1e-9 ? vel.dot(d) / dist : 0.0;
  return RunLeft{dist - reach_m, along};
}

}  // namespace

double playerTimeTo(const Eigen::Vector2d& from, const Eigen::Vector2d& vel,
                    const Eigen::Vector2d& to, double reach_m, const BodyParams& body) {
  const auto run = runLeft(from, vel, to, reach_m);
  return run ? travelTime(run->distance_m, body, run->alongSpeed_mps) : 0.0;
}

double playerTimeLowerBound(const Eigen::Vector2d& from, const Eigen::Vector2d& vel,
                            const Eigen::Vector2d& to, double reach_m, const BodyParams& body) {
  const auto run = runLeft(from, vel, to, reach_m);
  return run ? travelTimeLowerBound(run->distance_m, body, run->alongSpeed_mps) : 0.0;
}

double playerTimeLowerBoundToSegment(const Eigen::Vector2d& from, const Eigen::Vector2d& vel,
                                     const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     double reach_m, const BodyParams& body) {
  // The points the makers bound lie on the segment up to their rounding (about 1e-15 m); the
  // slacks keep this bound below each of theirs anyway.
  constexpr double kSlack_m = 1e-9;
  constexpr double kSpeedSlack = 1e-12;
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((from - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const double dist = (from - (a + t * ab)).norm();
  const double speed = vel.norm() * (1.0 + kSpeedSlack) + kSpeedSlack;
  return travelTimeLowerBound(dist - reach_m - kSlack_m, body, speed);
}

BallState launchedBall(const Eigen::Vector2d& ball, double direction_rad, double elevation_rad,
                       double power, const AgentParams& p) {
  const bool air = elevation_rad > 1e-6;
  const double perPower =
      air ? p.body.kickSpeedPerPowerAir_mps : p.body.kickSpeedPerPowerGround_mps;
  const double speed = perPower * power;
  BallState s;
  s.pos_m = {ball.x(), ball.y(), p.ballModel.restHeight_m};
  s.vel_mps = speed * Eigen::Vector3d(std::cos(elevation_rad) * std::cos(direction_rad),
                                      std::cos(elevation_rad) * std::sin(direction_rad),
                                      std::sin(elevation_rad));
  return s;
}

double powerForSpeed(double speed_mps, bool airborne, const BodyParams& body) {
  return speed_mps / (airborne ? body.kickSpeedPerPowerAir_mps : body.kickSpeedPerPowerGround_mps);
}

Eigen::Vector2d behindBallPoint(const Eigen::Vector2d& ball, double direction_rad,
                                double distance_m) {
  return ball - distance_m * Eigen::Vector2d(std::cos(direction_rad), std::sin(direction_rad));
}

double timeBehindBall(const WorldModel& wm, double direction_rad, const AgentParams& p) {
  const Eigen::Vector2d ball = wm.ballPos();
  const Eigen::Vector2d behind = behindBallPoint(ball, direction_rad, p.shoot.behindDistance_m);
  const Eigen::Vector2d rel = wm.me.pos_m - ball;
  double path = (behind - wm.me.pos_m).norm();
  if (rel.norm() > 1e-6) {
    const double off =
        std::abs(wrapAngle(std::atan2(rel.y(), rel.x()) - (direction_rad + std::numbers::pi)));
    if (off > kStraightApproach_rad) {
      // Out to the circle, round it, and in to the kick point.
      path = std::max(0.0, rel.norm() - kDetourRadius_m) +
             kDetourRadius_m * (off - kStraightApproach_rad) +
             (kDetourRadius_m - p.shoot.behindDistance_m);
    }
  }
  return travelTime(path, p.body) + p.body.kickDelay_s;
}

}  // namespace scorpius::agent
