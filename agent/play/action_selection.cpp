#include "agent/play/action_selection.h"

#include <cstdio>
#include <utility>

namespace scorpius::agent {
namespace {

std::string fmt(const char* format, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// The refusal of the best refused shot target, so the trace says why no shot.
Refusal firstRefusal(const ShootTrace& s) {
  for (const auto& t : s.targets) {
    if (t.refusal != Refusal::NotEvaluated && t.refusal != Refusal::Accepted) return t.refusal;
  }
  return s.targets.empty() ? Refusal::NotEvaluated : s.targets.front().refusal;
}

}  // namespace

std::string_view playActionName(PlayAction a) {
  constexpr std::array<std::string_view, 8> kNames = {"Shoot",     "Pass", "Dribble",  "Clear",
                                                      "Intercept", "Mark", "Position", "Run"};
  return kNames[static_cast<std::size_t>(a)];
}

Verdict checkShoot(const SelectionInputs& in) {
  if (in.indirectRestart) return {false, "indirect restart: no goal straight from it"};
  const ShootTrace& s = in.phase1.shoot;
  if (s.ok && s.chosen >= 0 && s.chosen < static_cast<int>(s.targets.size())) {
    const auto& t = s.targets[static_cast<std::size_t>(s.chosen)];
    return {true, fmt("dt %.2f s at target %.0f", t.dt_s, s.chosen)};
  }
  return {false, "no target with dt > 0: " + std::string(refusalName(firstRefusal(s)))};
}

Verdict checkPassToShooter(const SelectionInputs& in) {
  if (!in.attackEnabled) return {false, "attacking passes switched off"};
  const PassTrace& p = in.phase1.pass;
  if (in.shotPassCandidate >= 0 && in.shotPassCandidate < static_cast<int>(p.candidates.size())) {
    return {true, std::string(in.shotPassReason)};
  }
  return {false, std::string(in.shotPassReason)};
}

Verdict checkPass(const SelectionInputs& in) {
  const PassTrace& p = in.phase1.pass;
  if (p.chosen >= 0 && p.chosen < static_cast<int>(p.candidates.size())) {
    const auto& c = p.candidates[static_cast<std::size_t>(p.chosen)];
    return {true, std::string(passTypeName(c.type)) + " pass to #" +
                      std::to_string(c.receiver.unum) + fmt(", risk %.2f", c.risk)};
  }
  return {false, std::to_string(p.candidates.size()) + " candidates, none accepted"};
}

Verdict checkDribble(const SelectionInputs& in) {
  if (!in.dribbleEnabled) return {false, "dribble switched off"};
  if (in.indirectRestart) return {false, "indirect restart: the taker may not touch twice"};
  const DribbleTrace& d = in.phase1.dribble;
  if (d.ok) return {true, fmt("cone clear for %.1f m", d.secureDistance_m)};
  return {false, std::string(refusalName(d.refusal))};
}

Verdict checkShootAnyway(const SelectionInputs& in) {
  if (!in.attackEnabled) return {false, "attacking shots switched off"};
  if (in.indirectRestart) return {false, "indirect restart: no goal straight from it"};
  // A keeper whose reach spans the mouth catches these, and the lost ball starts their counter
  // (docs/team.md, session 4); one who leaves it open is beaten by some (session 14).
  if (in.keeperCoversGoal) return {false, "their keeper covers the mouth: dribble or clear"};
  const ShootTrace& s = in.phase1.shoot;
  if (in.blockedShotTarget < 0 || in.blockedShotTarget >= static_cast<int>(s.targets.size())) {
    return {false, "not GoodToGoal near their goal, or no target in reach"};
  }
  const auto& t = s.targets[static_cast<std::size_t>(in.blockedShotTarget)];
  return {true, fmt("keeper slowest at target %.0f, dt %.2f s", in.blockedShotTarget, t.dt_s)};
}

Verdict checkClear(const SelectionInputs&) {
  return {true, "nothing better: clear the ball"};
}

Verdict checkIntercept(const SelectionInputs& in) {
  if (in.nearestToBall) return {true, "our nearest player to the ball"};
  return {false, "a teammate is nearer the ball"};
}

Verdict checkRun(const SelectionInputs& in) {
  if (!in.attackEnabled) return {false, "attacking runs switched off"};
  if (!in.keeperCoversGoal) return {false, "their keeper leaves the mouth open: no waiting"};
  if (in.hasRunSpot) return {true, "attack: wait at the finishing spot"};
  return {false, "no finishing spot: not an attacker or ball short of the attacking third"};
}

Verdict checkMark(const SelectionInputs& in) {
  if (!in.markingEnabled) return {false, "marking switched off"};
  if (!in.theirBall) return {false, "ball not theirs (ours or loose): hold the position"};
  const MarkTrace& m = in.phase1.mark;
  if (m.ok) return {true, "marking #" + std::to_string(m.opponent.unum)};
  return {false, std::string(refusalName(m.refusal))};
}

Verdict checkPosition(const SelectionInputs&) {
  return {true, "go to the strategic position"};
}

Selection selectAction(const SelectionInputs& in, std::vector<CheckTrace>& checks) {
  const auto run = [&](const auto& list) -> Selection {
    for (const Check& c : list) {
      Verdict v = c.run(in);
      if (!v.applies) {  // the reason lives on only in the trace
        checks.push_back({std::string(c.name), false, std::move(v.reason)});
        continue;
      }
      checks.push_back({std::string(c.name), true, v.reason});
      return {c.action, std::move(v.reason)};
    }
    return {list.back().action, "fallback"};
  };
  return in.hasBall ? run(kWithBall) : run(kWithoutBall);
}

}  // namespace scorpius::agent
