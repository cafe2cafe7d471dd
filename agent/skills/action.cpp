#include "agent/skills/action.h"

#include <numbers>

namespace scorpius::agent {
namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

}  // namespace

std::vector<protocol::Effector> toEffectors(const Action& a, bool sync) {
  std::vector<protocol::Effector> out;
  out.reserve(7);  // every command below at most once: one allocation, not a growing vector
  if (a.beam)
    out.emplace_back(protocol::BeamCommand{a.beam->x(), a.beam->y(), a.beam->z() * kToDeg});
  if (a.drive) out.emplace_back(protocol::DriveCommand{a.drive->x(), a.drive->y(), a.drive->z()});
  if (a.kick)
    out.emplace_back(protocol::KickCommand{a.kick->elevation_rad * kToDeg, a.kick->power});
  if (a.panTilt_rad) {
    out.emplace_back(
        protocol::PanTiltCommand{a.panTilt_rad->x() * kToDeg, a.panTilt_rad->y() * kToDeg});
  }
  if (a.catchBall) out.emplace_back(protocol::CatchCommand{});
  if (a.say && protocol::isValidSayMessage(*a.say)) out.emplace_back(protocol::SayCommand{*a.say});
  if (sync) out.emplace_back(protocol::SynCommand{});
  return out;
}

}  // namespace scorpius::agent
