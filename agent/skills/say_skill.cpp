#include "agent/skills/say_skill.h"

#include <algorithm>

#include "agent/world/say_codec.h"

namespace scorpius::agent {
namespace {

constexpr double kFreshSeen_s = 0.5;  // only share what we saw ourselves this recently

std::optional<std::string> goalieAlert(const WorldModel& wm, const AgentParams& p) {
  std::vector<const PlayerBelief*> near;
  for (const auto& o : wm.opponents) {
    if (o.source != BeliefSource::Seen || wm.serverTime_s - o.lastSeen_s > kFreshSeen_s) continue;
    if ((o.pos_m - wm.ownGoal()).norm() <= p.say.alertDistance_m) near.push_back(&o);
  }
  if (near.empty()) return std::nullopt;
  std::sort(near.begin(), near.end(), [&](const PlayerBelief* a, const PlayerBelief* b) {
    return (a->pos_m - wm.ownGoal()).norm() < (b->pos_m - wm.ownGoal()).norm();
  });
  SayMessage m;
  m.kind = SayMessage::Kind::Opponents;
  m.sender = wm.self.unum;
  m.observed_s = wm.gameTime_s;
  const auto n =
      std::min<std::size_t>(near.size(), static_cast<std::size_t>(p.say.maxAlertOpponents));
  for (std::size_t i = 0; i < n; ++i) m.opponents.push_back({near[i]->id.unum, near[i]->pos_m});
  return encodeSay(m);
}

}  // namespace

std::optional<std::string> chooseSay(const WorldModel& wm, int markingUnum, const AgentParams& p) {
  const int slots = std::max(1, p.say.saySlots);
  if (wm.self.unum < 1 || wm.cycle % slots != (wm.self.unum - 1) % slots) return std::nullopt;
  if (wm.self.unum == 1) {
    if (auto alert = goalieAlert(wm, p)) return alert;
  }
  if (wm.ball.source != BeliefSource::Seen || wm.serverTime_s - wm.ball.lastSeen_s > kFreshSeen_s) {
    return std::nullopt;
  }
  SayMessage m;
  m.kind = SayMessage::Kind::Ball;
  m.sender = wm.self.unum;
  m.observed_s = wm.gameTime_s - (wm.serverTime_s - wm.ball.lastSeen_s);
  m.ballPos_m = wm.ballPos();
  m.ballVel_mps = wm.ball.state.vel_mps.head<2>();
  m.senderPos_m = wm.me.pos_m;
  m.marking = markingUnum;
  return encodeSay(m);
}

}  // namespace scorpius::agent
