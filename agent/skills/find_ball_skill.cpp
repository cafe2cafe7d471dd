#include "agent/skills/find_ball_skill.h"

#include <cmath>

#include "agent/skills/basic_skills.h"

namespace scorpius::agent {
namespace {

constexpr double kTrackAge_s = 0.3;      // seen this recently: track; older: search
constexpr double kDeadBand_rad = 0.035;  // 2 deg: smaller corrections only add pan noise

}  // namespace

FindBallState findBall(const WorldModel& wm, const AgentParams& p, Action& a,
                       std::vector<SkillTrace>& path) {
  const bool seen =
      wm.ball.source == BeliefSource::Seen && wm.serverTime_s - wm.ball.lastSeen_s <= kTrackAge_s;
  // The camera pans in world axes (static vision frame), so the bearing goes to the field frame.
  const Eigen::Vector2d rel = toField(wm.self.side, wm.ballPos() - wm.me.pos_m);
  const double off =
      wm.ball.known() ? wrapAngle(std::atan2(rel.y(), rel.x()) - wm.me.panWorld_rad) : 1.0;
  if (seen) {
    // Commands still on their way count as done, or the camera overshoots and swings.
    const double elevation = std::atan2(wm.ball.state.pos_m.z() - wm.me.z_m, rel.norm());
    const double dPan = wrapAngle(off - wm.me.pendingPan_rad);
    const double dTilt = elevation - wm.me.tilt_rad - wm.me.pendingTilt_rad;
    if (std::abs(dPan) > kDeadBand_rad || std::abs(dTilt) > kDeadBand_rad) {
      panTilt(a, std::abs(dPan) > kDeadBand_rad ? dPan : 0.0,
              std::abs(dTilt) > kDeadBand_rad ? dTilt : 0.0, p.body);
    }
    path.push_back({"FindBall", "Track", 0});
    return FindBallState::Track;
  }
  if (std::abs(wm.me.pendingPan_rad) < p.body.maxPanAngle_rad / 2) {  // one sweep at a time
    panTilt(a, std::copysign(p.body.maxPanAngle_rad, off), 0.0 - wm.me.tilt_rad,
            p.body);  // no "-0"
  }
  path.push_back({"FindBall", "Search", 0});
  return FindBallState::Search;
}

}  // namespace scorpius::agent
