#include "agent/skills/ball_skills.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace scorpius::agent {
namespace {

constexpr double kOrderDistance_m = 5.0;  // a direction-only order aims at a point this far
// Kick bearing tolerances. A shot or pass may use this share of its room (the rest is for the
// kick's own direction noise, sigma 0.02 rad); a dribble or a clearance only needs a rough
// direction, and a wider window kicks sooner.
constexpr double kRoomShare = 0.6;
constexpr double kBallRadius_m = 0.042;
constexpr double kDribbleTolerance_rad = 8.0 * std::numbers::pi / 180.0;
constexpr double kClearTolerance_rad = 12.0 * std::numbers::pi / 180.0;

Eigen::Vector2d pointAhead(const Eigen::Vector2d& from, double dir, double dist) {
  return from + dist * Eigen::Vector2d(std::cos(dir), std::sin(dir));
}

}  // namespace

std::optional<KickToOrder> shootOrder(const WorldModel& wm, const ShootTrace& shoot,
                                      const AgentParams& p) {
  if (!shoot.ok || shoot.chosen < 0) return std::nullopt;
  const auto& t = shoot.targets[static_cast<std::size_t>(shoot.chosen)];
  // Room from the target to the nearer post, less the ball's radius.
  const double room = wm.field.goalWidth_m / 2 - kBallRadius_m - std::abs(t.shot.target_m.y());
  const double dist = std::max((t.shot.target_m - wm.ballPos()).norm(), 0.5);
  return KickToOrder{t.shot.target_m, p.body.maxKickForce, t.shot.elevation_rad,
                     kRoomShare * std::atan2(std::max(room, 0.0), dist)};
}

std::optional<KickToOrder> passOrder(const PassTrace& pass) {
  if (pass.chosen < 0) return std::nullopt;
  const auto& c = pass.candidates[static_cast<std::size_t>(pass.chosen)];
  return KickToOrder{c.target_m, c.shot.power, c.shot.elevation_rad,
                     kRoomShare * c.maxPassError_rad};
}

KickToOrder dribbleOrder(const WorldModel& wm, double direction_rad, const AgentParams& p) {
  return {pointAhead(wm.ballPos(), direction_rad, kOrderDistance_m), p.dribble.dribbleKickPower,
          0.0, kDribbleTolerance_rad};
}

KickToOrder clearOrder(const WorldModel& wm, const AgentParams& p) {
  const int n = std::max(2, p.clear.directions);
  double bestDir = 0.0, bestRoom = -1.0;
  for (int i = 0; i < n; ++i) {
    // Over the forward half, and never at our own goal: from -80 to +80 degrees.
    const double dir = (-80.0 + 160.0 * i / (n - 1)) * std::numbers::pi / 180.0;
    double room = std::numeric_limits<double>::infinity();
    for (const auto& o : wm.opponents) {
      const Eigen::Vector2d r = o.pos_m - wm.ballPos();
      const double off = std::abs(wrapAngle(std::atan2(r.y(), r.x()) - dir));
      // Lateral room to the opponent, or its full distance once it is behind the line.
      room = std::min(room, off < std::numbers::pi / 2 ? r.norm() * std::sin(off) : r.norm());
    }
    const double score = room - 0.01 * std::abs(dir);  // prefer straight ahead on a tie
    if (score > bestRoom) {
      bestRoom = score;
      bestDir = dir;
    }
  }
  return {pointAhead(wm.ballPos(), bestDir, kOrderDistance_m), p.clear.clearPower,
          p.clear.clearElevation_rad, kClearTolerance_rad};
}

}  // namespace scorpius::agent
