#include "agent/skills/go_to.h"

#include <algorithm>
#include <cmath>

#include "agent/skills/basic_skills.h"

namespace scorpius::agent {
namespace {

constexpr double kResponse_s = 0.2;  // close the velocity error within this
// Braking: the drive decelerates at up to 0.0513 * 100 m/s^2 plus its damping (§5.5.4); plan
// with well under half of that so the velocity loop (kResponse_s) keeps up. Near the target
// the wanted speed falls linearly (gain 1 / kFinal_s) so the approach does not chatter.
constexpr double kBrakeDecel_mps2 = 2.0;
constexpr double kFinal_s = 0.25;

}  // namespace

double driveTo(Action& a, const WorldModel& wm, const Eigen::Vector2d& target_m,
               const AgentParams& p, double maxSpeed_mps, double arriveSpeed_mps) {
  const BodyParams& b = p.body;
  const Eigen::Vector2d err = target_m - wm.me.pos_m;
  const double dist = err.norm();
  const double brake =
      std::min(std::sqrt(2.0 * kBrakeDecel_mps2 * dist), dist / kFinal_s) + arriveSpeed_mps;
  const double speed = std::min({maxSpeed_mps, b.maxSpeed_mps, brake});
  const Eigen::Vector2d want =
      dist > 1e-6 ? Eigen::Vector2d(err / dist * speed) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d v = wm.me.vel_mps;
  const double perPower = b.maxSpeed_mps / b.maxDrivePower;  // terminal speed per power unit
  const Eigen::Vector2d force =
      (want + (want - v) * (b.driveTimeConstant_s / kResponse_s)) / perPower;
  drive(a, Eigen::Vector3d(force.x(), force.y(), 0.0), b);
  return dist;
}

double driveTo(Action& a, const WorldModel& wm, const Eigen::Vector2d& target_m,
               const AgentParams& p) {
  return driveTo(a, wm, target_m, p, p.body.maxSpeed_mps);
}

}  // namespace scorpius::agent
