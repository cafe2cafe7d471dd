// Referee stage (referee.h).

#include "sim/referee.h"

#include <algorithm>
#include <cmath>

namespace scorpius::sim {
namespace {

Cycle cyclesOf(const SimParams& p, double seconds) {
  return static_cast<Cycle>(std::llround(seconds / p.world.cycle_s));
}
double secondsSince(const SimParams& p, const SimState& s, Cycle since) {
  return static_cast<double>(s.cycle - since) * p.world.cycle_s;
}
double secondsInMode(const SimParams& p, const SimState& s) {
  return secondsSince(p, s, s.referee.modeStartCycle);
}

bool isRestart(PlayMode m) {
  switch (m) {
    case PlayMode::KickInLeft:
    case PlayMode::KickInRight:
    case PlayMode::CornerKickLeft:
    case PlayMode::CornerKickRight:
    case PlayMode::GoalKickLeft:
    case PlayMode::GoalKickRight:
    case PlayMode::FreeKickLeft:
    case PlayMode::FreeKickRight:
      return true;
    default:
      return false;
  }
}

// Moves agents of `side` (Unknown: every side) that stand within `radius` of `centre` out to
// `moveDist`, radially, keeping their height (soccerruleaspect.cpp ClearPlayers).
void clearAround(SimState& s, const Eigen::Vector2d& centre, double radius, double moveDist,
                 Side side) {
  for (auto& a : s.agents) {
    if (!a.connected || !a.hasBody || a.id.unum == 0) continue;
    if (side != Side::Unknown && a.id.side != side) continue;
    Eigen::Vector2d d = a.pos_m.head<2>() - centre;
    if (d.norm() >= radius) continue;
    if (d.norm() < 1e-9) d = {a.id.side == Side::Left ? -1.0 : 1.0, 0.0};
    a.pos_m.head<2>() = centre + d.normalized() * moveDist;
    a.vel_mps.setZero();
  }
}

// Before a kick-off every player stays in its own half.
void keepInOwnHalf(const SimParams& p, SimState& s) {
  for (auto& a : s.agents) {
    if (!a.connected || !a.hasBody || a.id.unum == 0) continue;
    const double sign = a.id.side == Side::Left ? -1.0 : 1.0;
    if (sign * a.pos_m.x() < p.agent.radius_m) {
      a.pos_m.x() = sign * p.agent.radius_m;
      a.vel_mps.x() = 0;
    }
  }
}

void holdBall(const SimParams& p, SimState& s, const Eigen::Vector3d& at) {
  placeBall(p, s, at);
}

void checkBallLeft(const SimParams& p, SimState& s, std::vector<SimEvent>& events) {
  const Eigen::Vector3d& b = s.ball.pos_m;
  const double r = p.ball.radius_m, hl = p.field.halfLength();
  const bool beyondGoalLine = std::abs(b.x()) > hl + r;
  if (beyondGoalLine && std::abs(b.y()) < p.field.goalWidth_m / 2 && b.z() < p.field.goalHeight_m) {
    const Side scorer = b.x() > 0 ? Side::Left : Side::Right;
    const auto& kicker = s.referee.indirectKicker;
    if (kicker && s.agents[*kicker].id.side == scorer) {
      // Straight from a kick-off or free kick (PunishIndirectKickGoal): a goal kick instead.
      const PlayMode restart =
          scorer == Side::Left ? PlayMode::GoalKickRight : PlayMode::GoalKickLeft;
      events.push_back({EventKind::IndirectGoal, s.cycle, restart, scorer, *kicker});
      placeBall(p, s, restartSpot(p, restart, b));
      setPlayMode(p, s, restart, events);
      return;
    }
    (scorer == Side::Left ? s.referee.scoreLeft : s.referee.scoreRight) += 1;
    events.push_back({EventKind::Goal, s.cycle, s.referee.playMode, scorer, 0});
    setPlayMode(p, s, scorer == Side::Left ? PlayMode::GoalLeft : PlayMode::GoalRight, events);
    return;
  }
  if (!beyondGoalLine && std::abs(b.y()) <= p.field.halfWidth() + r) return;
  const PlayMode restart = restartAfterOut(p, b, s.referee.lastTouchSide);
  events.push_back({EventKind::BallOut, s.cycle, restart, restartTaker(restart), 0});
  placeBall(p, s, restartSpot(p, restart, b));
  setPlayMode(p, s, restart, events);
}

// A ball pinned between spheres of both teams does not move: after stuckBall_s the referee
// moves every sphere near it away (the spirit of 0.7.3's crowding rules, for spheres).
void checkStuckBall(const SimParams& p, SimState& s) {
  auto& r = s.referee;
  const double touch = p.agent.radius_m + p.ball.radius_m + 0.05;
  bool left = false, right = false;
  for (const auto& a : s.agents) {
    if (!a.connected || !a.hasBody || (a.pos_m - s.ball.pos_m).norm() > touch) continue;
    left = left || a.id.side == Side::Left;
    right = right || a.id.side == Side::Right;
  }
  const Eigen::Vector2d ball = s.ball.pos_m.head<2>();
  if (!(left && right)) {
    r.stuckSince = -1;
    return;
  }
  if (r.stuckSince < 0 || (ball - r.stuckAnchor_m).norm() > p.rules.stuckBallMove_m) {
    r.stuckSince = s.cycle;
    r.stuckAnchor_m = ball;
    return;
  }
  if (secondsSince(p, s, r.stuckSince) < p.rules.stuckBall_s) return;
  clearAround(s, ball, touch + 0.01, p.rules.stuckClear_m, Side::Unknown);
  r.stuckSince = -1;
}

// Every slot that touched the ball in this step: contacts, kicks and catches (ascending).
std::vector<AgentSlot> touchersOf(const SimState& s, std::span<const AgentSlot> touched,
                                  const std::vector<SimEvent>& events) {
  std::vector<AgentSlot> all(touched.begin(), touched.end());
  for (const auto& e : events) {
    if ((e.kind == EventKind::Kick || e.kind == EventKind::Catch) && e.cycle == s.cycle) {
      all.push_back(e.agent);
    }
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

void updateTouches(SimState& s, const std::vector<AgentSlot>& all, std::vector<SimEvent>& out) {
  for (AgentSlot slot : all) {
    if (s.referee.lastTouch == slot) continue;
    s.referee.lastTouch = slot;
    s.referee.lastTouchSide = s.agents[slot].id.side;
    out.push_back({EventKind::Touch, s.cycle, s.referee.playMode, s.agents[slot].id.side, slot});
  }
}

bool isIndirect(PlayMode m) {
  return m == PlayMode::KickOffLeft || m == PlayMode::KickOffRight || m == PlayMode::FreeKickLeft ||
         m == PlayMode::FreeKickRight;
}

// The restart `m` was just taken: remember its kicker for the indirect rules.
void noteIndirectKicker(const SimParams& p, SimState& s, PlayMode m,
                        const std::vector<AgentSlot>& all) {
  if (!p.rules.indirectRestartRules || !isIndirect(m)) return;
  for (AgentSlot slot : all) {
    if (s.agents[slot].id.side != restartTaker(m)) continue;
    s.referee.indirectKicker = slot;
    s.referee.kickerLeftBall = false;
    return;
  }
}

// Double touch (simspark-protocols.md 6.2): the taker of a kick-off or free kick touching the
// ball again before any other player gives the other side a free kick where the ball is. "Again"
// means after the ball was clear of the kicker, so resting contact does not count twice.
void checkDoubleTouch(const SimParams& p, SimState& s, const std::vector<AgentSlot>& all,
                      std::vector<SimEvent>& events) {
  auto& r = s.referee;
  if (!r.indirectKicker) return;
  const AgentSlot k = *r.indirectKicker;
  const bool kickerTouched = std::binary_search(all.begin(), all.end(), k);
  if (all.size() > (kickerTouched ? 1u : 0u)) {  // someone else touched it: the rule is over
    r.indirectKicker.reset();
    return;
  }
  if (!kickerTouched) {
    const double clear = p.agent.radius_m + p.ball.radius_m + p.rules.doubleTouchClear_m;
    if ((s.agents[k].pos_m - s.ball.pos_m).norm() > clear) r.kickerLeftBall = true;
    return;
  }
  if (!r.kickerLeftBall) return;
  const Side offender = s.agents[k].id.side;
  events.push_back({EventKind::DoubleTouch, s.cycle, r.playMode, offender, k});
  const double hl = p.field.halfLength(), hw = p.field.halfWidth();
  placeBall(p, s,
            {std::clamp(s.ball.pos_m.x(), -hl, hl), std::clamp(s.ball.pos_m.y(), -hw, hw),
             p.ball.radius_m});
  // Clear the offenders now: a kicker still pressed into the ball would push it off the spot.
  clearAround(s, s.ball.pos_m.head<2>(), p.rules.freeKickDistance_m, p.rules.freeKickMoveDist_m,
              offender);
  setPlayMode(p, s, offender == Side::Left ? PlayMode::FreeKickRight : PlayMode::FreeKickLeft,
              events);
}

bool anyAgent(const SimState& s) {
  return std::any_of(s.agents.begin(), s.agents.end(),
                     [](const AgentBody& a) { return a.connected && a.id.unum != 0; });
}

void updateMode(const SimParams& p, SimState& s, const std::vector<AgentSlot>& all,
                std::vector<SimEvent>& events) {
  const bool touchedNow = !all.empty();
  auto& r = s.referee;
  const Eigen::Vector3d centre(0, 0, p.ball.radius_m);
  const PlayMode m = r.playMode;
  if (m == PlayMode::BeforeKickOff) {
    holdBall(p, s, centre);
    keepInOwnHalf(p, s);
    if (p.profile.referee.autoKickOff && anyAgent(s) &&
        secondsInMode(p, s) >= p.profile.referee.kickOffWait_s) {
      setPlayMode(p, s,
                  r.nextKickOff == Side::Right ? PlayMode::KickOffRight : PlayMode::KickOffLeft,
                  events);
    }
  } else if (m == PlayMode::KickOffLeft || m == PlayMode::KickOffRight) {
    keepInOwnHalf(p, s);
    clearAround(s, Eigen::Vector2d::Zero(), p.field.centreCircleRadius_m,
                p.rules.freeKickMoveDist_m, opposite(restartTaker(m)));
    if (touchedNow || secondsInMode(p, s) >= p.rules.dropBall_s) {
      setPlayMode(p, s, PlayMode::PlayOn, events);
      noteIndirectKicker(p, s, m, all);
    }
  } else if (isRestart(m)) {
    const Eigen::Vector3d spot = s.ball.pos_m;
    clearAround(s, spot.head<2>(), p.rules.freeKickDistance_m, p.rules.freeKickMoveDist_m,
                opposite(restartTaker(m)));
    const bool paused = secondsInMode(p, s) < p.rules.kickInPause_s;
    const bool taken = touchedNow && !paused && r.lastTouchSide == restartTaker(m);
    if (taken || secondsInMode(p, s) >= p.rules.dropBall_s) {
      setPlayMode(p, s, PlayMode::PlayOn, events);
      if (taken) noteIndirectKicker(p, s, m, all);
    }
  } else if (m == PlayMode::GoalLeft || m == PlayMode::GoalRight) {
    if (secondsInMode(p, s) >= p.rules.goalPause_s) {
      holdBall(p, s, centre);
      r.nextKickOff = m == PlayMode::GoalLeft ? Side::Right : Side::Left;
      setPlayMode(p, s,
                  r.nextKickOff == Side::Right ? PlayMode::KickOffRight : PlayMode::KickOffLeft,
                  events);
    }
  } else if (m == PlayMode::PlayOn) {
    checkBallLeft(p, s, events);
    if (r.playMode == PlayMode::PlayOn) checkDoubleTouch(p, s, all, events);
    if (r.playMode == PlayMode::PlayOn) checkStuckBall(p, s);
  }
}

void updateHalves(const SimParams& p, SimState& s, std::vector<SimEvent>& events) {
  auto& r = s.referee;
  const Cycle half = cyclesOf(p, p.rules.halfTime_s);
  if (r.half == 1 && r.gameCycles >= half) {
    r.gameCycles = half;
    r.half = 2;
    r.nextKickOff = opposite(r.firstHalfKickOff);
    placeBall(p, s, {0, 0, p.ball.radius_m});
    setPlayMode(p, s, PlayMode::BeforeKickOff, events);
  } else if (r.half == 2 && r.gameCycles >= 2 * half && r.playMode != PlayMode::GameOver) {
    r.gameCycles = 2 * half;
    setPlayMode(p, s, PlayMode::GameOver, events);
  }
}

}  // namespace

void setPlayMode(const SimParams&, SimState& s, PlayMode mode, std::vector<SimEvent>& events) {
  if (s.referee.playMode == mode) return;
  if (s.referee.playMode == PlayMode::BeforeKickOff && s.referee.half == 1 &&
      (mode == PlayMode::KickOffLeft || mode == PlayMode::KickOffRight)) {
    s.referee.firstHalfKickOff = mode == PlayMode::KickOffLeft ? Side::Left : Side::Right;
  }
  s.referee.playMode = mode;
  s.referee.modeStartCycle = s.cycle;
  s.referee.indirectKicker.reset();  // set again by the referee when a restart is taken
  events.push_back({EventKind::PlayModeChange, s.cycle, mode, restartTaker(mode), 0});
}

void placeBall(const SimParams&, SimState& s, const Eigen::Vector3d& pos_m,
               const Eigen::Vector3d& vel_mps) {
  s.ball.pos_m = pos_m;
  s.ball.vel_mps = vel_mps;
  s.ball.angVel_radps.setZero();
  s.ball.kick = {};
}

PlayMode restartAfterOut(const SimParams& p, const Eigen::Vector3d& b, Side lastTouch) {
  if (std::abs(b.x()) <= p.field.halfLength() + p.ball.radius_m) {
    return lastTouch == Side::Left ? PlayMode::KickInRight : PlayMode::KickInLeft;
  }
  // Over the right team's goal line (+x): the right team defends it.
  const Side defender = b.x() > 0 ? Side::Right : Side::Left;
  if (lastTouch == defender) {
    return defender == Side::Right ? PlayMode::CornerKickLeft : PlayMode::CornerKickRight;
  }
  return defender == Side::Right ? PlayMode::GoalKickRight : PlayMode::GoalKickLeft;
}

Eigen::Vector3d restartSpot(const SimParams& p, PlayMode restart, const Eigen::Vector3d& b) {
  const double hl = p.field.halfLength(), hw = p.field.halfWidth(), r = p.ball.radius_m;
  const double sy = b.y() >= 0 ? 1.0 : -1.0, sx = b.x() >= 0 ? 1.0 : -1.0;
  switch (restart) {
    case PlayMode::KickInLeft:
    case PlayMode::KickInRight:
      return {std::clamp(b.x(), -hl, hl), sy * hw, r};
    case PlayMode::CornerKickLeft:
    case PlayMode::CornerKickRight:
      return {sx * hl, sy * hw, r};
    default:  // goal kick: on the penalty-area front edge, centred (docs/simulation.md)
      return {sx * (hl - p.field.penaltyLength_m), 0.0, r};
  }
}

void updateReferee(const SimParams& params, SimState& state, std::span<const AgentSlot> touched,
                   std::vector<SimEvent>& events) {
  const std::vector<AgentSlot> all = touchersOf(state, touched, events);
  updateTouches(state, all, events);
  const PlayMode m = state.referee.playMode;
  if (m != PlayMode::BeforeKickOff && m != PlayMode::GameOver) ++state.referee.gameCycles;
  updateMode(params, state, all, events);
  updateHalves(params, state, events);
}

}  // namespace scorpius::sim
