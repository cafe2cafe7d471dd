#include "agent/world/world_model.h"

#include <cmath>
#include <numbers>

namespace scorpius::agent {
namespace {

const PlayerBelief* find(const std::vector<PlayerBelief>& list, int unum) {
  for (const auto& p : list) {
    if (p.id.unum == unum) return &p;
  }
  return nullptr;
}

}  // namespace

const PlayerBelief* WorldModel::opponentGoalie() const {
  return find(opponents, 1);
}
const PlayerBelief* WorldModel::teammate(int unum) const {
  return find(teammates, unum);
}
const PlayerBelief* WorldModel::opponent(int unum) const {
  return find(opponents, unum);
}

Eigen::Vector3d WorldModel::ballFromMe(double maxAge_s) const {
  if (ball.relativeSeen_s >= 0.0 && serverTime_s - ball.relativeSeen_s <= maxAge_s) {
    return ball.relative_m;
  }
  return ball.state.pos_m - Eigen::Vector3d(me.pos_m.x(), me.pos_m.y(), me.z_m);
}

Eigen::Vector2d toField(Side side, const Eigen::Vector2d& own) {
  return side == Side::Right ? Eigen::Vector2d(-own) : own;
}

Eigen::Vector2d fromField(Side side, const Eigen::Vector2d& field) {
  return side == Side::Right ? Eigen::Vector2d(-field) : field;
}

double angleToField(Side side, double own_rad) {
  return side == Side::Right ? wrapAngle(own_rad + std::numbers::pi) : wrapAngle(own_rad);
}

double wrapAngle(double a_rad) {
  double r = std::remainder(a_rad, 2.0 * std::numbers::pi);
  if (r <= -std::numbers::pi) r += 2.0 * std::numbers::pi;
  return r;
}

}  // namespace scorpius::agent
