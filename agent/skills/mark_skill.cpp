#include "agent/skills/mark_skill.h"

#include "agent/decide/find_opponent_to_mark.h"
#include "agent/skills/go_to.h"

namespace scorpius::agent {
namespace {

constexpr double kHold_m = 0.3;

}  // namespace

bool markOpponent(const WorldModel& wm, const MarkTrace& mark, const AgentParams& p, Action& a,
                  std::vector<SkillTrace>& path) {
  const PlayerBelief* o = mark.ok ? wm.opponent(mark.opponent.unum) : nullptr;
  if (!o) return false;
  const Eigen::Vector2d point = markPoint(wm, o->pos_m, mark.mode, p.mark.markSecureDistance_m);
  const double left = driveTo(a, wm, point, p);
  path.push_back({mark.mode == MarkMode::Player ? "MarkPlayer" : "MarkBall",
                  left <= kHold_m ? "Hold" : "Approach", 0});
  return true;
}

}  // namespace scorpius::agent
