#include "agent/play/player_brain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "agent/decide/can_dribble.h"
#include "agent/decide/find_opponent_to_mark.h"
#include "agent/decide/shoot_to_goal.h"
#include "agent/play/attack_play.h"
#include "agent/play/goalie.h"
#include "agent/play/set_play.h"
#include "agent/skills/ball_skills.h"
#include "agent/skills/basic_skills.h"
#include "agent/skills/find_ball_skill.h"
#include "agent/skills/go_to.h"
#include "agent/skills/intercept.h"
#include "agent/skills/mark_skill.h"
#include "agent/skills/say_skill.h"
#include "agent/strategy/ball_ownership.h"
#include "agent/strategy/positioning.h"
#include "agent/strategy/strategic_area.h"
#include "agent/strategy/team_frame.h"
#include "agent/strategy/team_strategy.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

constexpr double kIndirectGrace_s = 0.5;  // a kick this soon after an indirect restart is its
                                          // taker's
constexpr double kMinPassLever_m = 0.5;   // receivers nearer than this: the error is an angle of
                                          // at most atan(err / 0.5)

double freeDistance(const WorldModel& wm, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : wm.opponents) best = std::min(best, (o.pos_m - p).norm());
  return best;
}

// Towards the centre of their goal, from the ball.
double dribbleDirection(const WorldModel& wm) {
  const Eigen::Vector2d d = wm.theirGoal() - wm.ballPos();
  return std::atan2(d.y(), d.x());
}

bool isKick(PlayAction a) {
  return a == PlayAction::Shoot || a == PlayAction::Pass || a == PlayAction::Dribble ||
         a == PlayAction::Clear;
}

// Empties a buffer but keeps its storage (a moved-from vector or string is empty).
template <typename Buffer>
Buffer emptied(Buffer&& b) {
  b.clear();
  return std::forward<Buffer>(b);  // callers pass rvalues: a move
}

// Starts the cycle's trace: every field as DecisionTrace{} has it, but the storage of the
// last cycle's vectors and strings is kept, so that a cycle does not free and allocate them
// again. strategy.firedRules keeps its strings as well, for assess() to overwrite in place
// (it rewrites the list every cycle).
void startTrace(DecisionTrace& t) {
  auto path = std::move(t.ballPath_m);
  auto targets = std::move(t.shoot.targets);
  auto candidates = std::move(t.pass.candidates);
  auto inCone = std::move(t.dribble.opponentsInCone);
  auto markCandidates = std::move(t.mark.candidates);
  auto fired = std::move(t.strategy.firedRules);
  auto checks = std::move(t.checks);
  auto skills = std::move(t.skills);
  auto action = std::move(t.action), reason = std::move(t.reason), said = std::move(t.say);
  t = DecisionTrace{};
  t.ballPath_m = emptied(std::move(path));
  t.shoot.targets = emptied(std::move(targets));
  t.pass.candidates = emptied(std::move(candidates));
  t.dribble.opponentsInCone = emptied(std::move(inCone));
  t.mark.candidates = emptied(std::move(markCandidates));
  t.strategy.firedRules = std::move(fired);
  t.checks = emptied(std::move(checks));
  t.skills = emptied(std::move(skills));
  t.action = emptied(std::move(action));
  t.reason = emptied(std::move(reason));
  t.say = emptied(std::move(said));
}

}  // namespace

PlayerBrain::PlayerBrain(const PlayAssets& assets, PlaySwitches switches)
    : assets_(assets), switches_(switches) {}

PlayerBrain::Situation PlayerBrain::assess(const WorldModel& wm, DecisionTrace& trace) {
  const AgentParams& p = assets_.params;
  Situation s;
  // Every player we believe in, ours first (we are index 0): the head of the list is ours.
  // Written over in place (the list keeps its size from cycle to cycle, no push_back checks).
  players_.resize(1 + wm.teammates.size() + wm.opponents.size());
  std::size_t k = 0;
  players_[k++] = {wm.self, wm.me.pos_m, wm.me.vel_mps};
  for (const auto& t : wm.teammates) players_[k++] = {t.id, t.pos_m, t.vel_mps};
  const std::size_t oursCount = k;
  for (const auto& o : wm.opponents) players_[k++] = {o.id, o.pos_m, o.vel_mps};
  const std::span<const PlayerSnapshot> all(players_);
  const std::span<const PlayerSnapshot> ours = all.first(oursCount);

  const double slow = p.dribble.maxBallControllableSpeed_mps;
  // One trajectory for both questions: a flying ball's contacts are solved once.
  const ball::Trajectory path(wm.ball.state, p.ballModel);
  const double t = path.timeUntilSpeedBelow(slow);
  BallSnapshot ball{wm.ballPos(), wm.ball.state.vel_mps.head<2>(), path.at(t).pos_m.head<2>(), t};
  s.controllable_m = ball.controllablePoint_m;
  const OwnershipParams op{slow, 1.0};
  const auto nearest = nearestPlayerToBall(ours, ball, op);
  s.nearest = wm.ball.known() && nearest && nearest->index == 0;
  const BallOwnership owner = ballOwnership(all, ball, wm.self.side, op);
  s.ownership = static_cast<int>(owner);

  const FormationSlot& slot = assets_.formation.slot(wm.self.unum);
  StrategyTrace& st = trace.strategy;
  st.evaluated = true;
  if (switches_.strategy) {
    const StrategyDecision d = assets_.strategy.lookup(ball.pos_m.x(), owner);
    s.strategyValue = d.value;
    st.membership = d.memberships;
    st.chosen = static_cast<int>(d.strategy);
    assets_.strategy.firedRules(d, st.firedRules);
    const ShiftedArea area =
        strategicArea(assets_.formation, wm.self.unum, d.value, ball.pos_m, wm.field);
    s.area = area.area;
    s.home_m = area.home_m;
    const double keep = assets_.positioning.lookup(ball.pos_m.x(), slot.role);
    s.position_m = strategicPosition(s.area, s.home_m, ball.pos_m, keep);
    // Attack and GoodToGoal: the attackers wait at their finishing spots.
    if (d.value >= static_cast<double>(Strategy::Attack) - 0.5) {
      s.runSpot = finishingSpot(wm.field, slot, ball.pos_m, assets_.params.attack);
    }
  } else {  // the previous version: a static formation, Careful for ever
    st.firedRules.clear();
    st.membership = {0.0, 1.0, 0.0, 0.0};
    st.chosen = static_cast<int>(Strategy::Careful);
    s.area = slot.area;
    s.home_m = slot.home_m;
    s.position_m = slot.home_m;
  }
  st.crispOutput = s.strategyValue;
  st.homePosition_m = toFieldFrame(wm.self.side, s.home_m);
  const FieldRect fieldArea = toFieldFrame(wm.self.side, s.area);
  st.areaMin_m = fieldArea.min_m;
  st.areaMax_m = fieldArea.max_m;
  trace.isNearestToBall = s.nearest;
  trace.ballOwnership = s.ownership;
  return s;
}

Phase1Inputs PlayerBrain::phase1Inputs(const WorldModel& wm, const Situation& s) const {
  Phase1Inputs in;
  in.markArea = s.area;
  in.markMode = s.strategyValue < 0.5 ? MarkMode::Ball : MarkMode::Player;
  in.dribbleDirection_rad = dribbleDirection(wm);
  const Eigen::Vector2d ball = wm.ballPos();
  if (switches_.passType) {
    in.choosePass = [this, &wm, ball](const PlayerBelief& r) {
      const double free = std::min(freeDistance(wm, r.pos_m), 6.0);
      const PassTypeDecision d = assets_.passType.lookup({ball.x(), free});
      const double lever = std::max((r.pos_m - ball).norm(), kMinPassLever_m);
      return PassRequest{d.type, std::atan2(d.maxAllowedPassError_m, lever)};
    };
  } else {
    const double err = assets_.params.play.baselinePassError_m;
    in.choosePass = [ball, err](const PlayerBelief& r) {
      const double lever = std::max((r.pos_m - ball).norm(), kMinPassLever_m);
      return PassRequest{scorpius::PassType::Normal, std::atan2(err, lever)};
    };
  }
  return in;
}

void PlayerBrain::decide(const WorldModel& wm, Action& a, DecisionTrace& trace) {
  startTrace(trace);
  findBall(wm, assets_.params, a, trace.skills);
  const Situation s = assess(wm, trace);
  const SetPlay play = setPlayOf(wm.playMode, wm.self.side);
  const bool goalie = assets_.formation.slot(wm.self.unum).role == Role::Goalie;
  if (play == SetPlay::Idle || play == SetPlay::Beam) {
    writePhase1Trace(trace, wm, Phase1Result{}, assets_.params, ballPathHorizon_s());
    kicking_ = false;
    if (play == SetPlay::Idle) {
      trace.action = "Idle";
      trace.reason = "game over";
    } else {
      const FormationSlot& slot = assets_.formation.slot(wm.self.unum);
      const Eigen::Vector2d spot = kickOffPosition(slot.home_m, wm.field);
      if ((wm.me.pos_m - spot).norm() > assets_.params.play.beamTolerance_m) beam(a, wm, spot, 0.0);
      trace.action = "Beam";
      trace.reason = "kick-off position";
    }
  } else if (goalie) {
    playGoalie(wm, s, play != SetPlay::TheirRestart, a, trace);
  } else {  // our goal kicks are the goalie's
    const bool goalKick =
        wm.playMode == PlayMode::GoalKickLeft || wm.playMode == PlayMode::GoalKickRight;
    playField(wm, s, play != SetPlay::TheirRestart && !goalKick, a, trace);
  }
  // The first touch already ends the restart mode, so a kick soon after it still counts.
  if (isIndirectRestart(wm.playMode)) indirectMode_s_ = wm.serverTime_s;
  if (a.kick && wm.serverTime_s - indirectMode_s_ < kIndirectGrace_s) {
    indirectKick_s_ = wm.serverTime_s;
  }
  if (switches_.say) {
    const int marking = trace.action == "Mark" ? trace.mark.opponent.unum : 0;
    if (auto msg = chooseSay(wm, marking, assets_.params)) {
      say(a, *msg);
      if (a.say) trace.say = *a.say;
    }
  }
}

void PlayerBrain::playField(const WorldModel& wm, const Situation& s, bool mayPlayBall, Action& a,
                            DecisionTrace& trace) {
  const AgentParams& p = assets_.params;
  // After our taker's kick of an indirect restart he leaves the ball to the others for a
  // while: a second touch before anyone else's is a free kick for them.
  const bool tookRestart = wm.serverTime_s - indirectKick_s_ < assets_.params.play.indirectHold_s;
  const bool nearest = mayPlayBall && s.nearest && !tookRestart;
  const bool hasBall =
      nearest && wm.ballFromMe().head<2>().norm() <= assets_.params.play.withBallDistance_m;
  if (hasBall && carryingOn(wm)) {
    writePhase1Trace(trace, wm, Phase1Result{}, p, ballPathHorizon_s());
    // The pass being carried out stays in the trace, so the kick that ends it is a pass
    // (match statistics and overlays read the chosen candidate).
    if (committed_ == PlayAction::Pass) trace.pass = committedPass_;
    ++committedCycles_;
    trace.action = playActionName(committed_);
    trace.reason.assign("carrying on for ")
        .append(std::to_string(committedCycles_))
        .append(" cycles");
    trace.checks.push_back({"Commit", true, trace.reason});
    kick_.run(wm, order_, p, a, trace.skills);
    return;
  }
  const Phase1Inputs inputs = phase1Inputs(wm, s);
  Phase1Result r;  // only the decision makers the selection can consult this cycle
  ShotPass shotPass;
  int blockedShot = -1;
  if (hasBall) {
    r.shoot = shootToGoal(wm, p);
    r.pass = evaluatePasses(wm, inputs.choosePass, p);
    if (switches_.dribble) r.dribble = canDribble(wm, inputs.dribbleDirection_rad, p);
    if (switches_.strategy && !r.shoot.ok) {
      shotPass = findShotPass(wm, r.pass, p, assets_.params.attack);
      if (strategyFromValue(s.strategyValue) == Strategy::GoodToGoal) {
        blockedShot = blockedShotTarget(wm, r.shoot, assets_.params.attack);
      }
    }
  }
  // Mark only while they own the ball: a loose ball is as often ours to win, and a marker
  // has left the strategic position the next pass or clearance needs (docs/team.md, lab A).
  const bool theirBall = s.ownership == static_cast<int>(BallOwnership::Theirs);
  if (!hasBall && switches_.marking && !nearest && theirBall) {
    r.mark = findOpponentToMark(wm, inputs.markArea, inputs.markMode, p);
  }
  const SelectionInputs in{wm,
                           r,
                           hasBall,
                           nearest,
                           switches_.dribble,
                           switches_.marking,
                           isIndirectRestart(wm.playMode),
                           switches_.strategy,
                           shotPass.candidate,
                           shotPass.reason,
                           s.runSpot.has_value(),
                           blockedShot,
                           keeperCoversGoal(wm.field, p.players.goalieReach_m),
                           theirBall};
  // The checks go straight into the trace (nothing else writes trace.checks on this path).
  const std::size_t firstCheck = trace.checks.size();
  Selection sel = selectAction(in, trace.checks);
  const std::string_view lastCheck =
      trace.checks.size() > firstCheck ? std::string_view(trace.checks.back().name) : "";
  // PassToShooter plays its own candidate, and the trace says so (overlays draw the chosen).
  if (lastCheck == "PassToShooter") r.pass.chosen = shotPass.candidate;
  writePhase1Trace(trace, wm, r, p, ballPathHorizon_s());
  // ShootAnyway kicks at its target; the trace keeps the DM's own verdict (no dt > 0).
  if (lastCheck == "ShootAnyway") {
    r.shoot.ok = true;
    r.shoot.chosen = blockedShot;
  }
  trace.action = playActionName(sel.action);
  trace.reason = std::move(sel.reason);
  if (isKick(sel.action)) {
    kickWith(wm, sel.action, r, a, trace);
    return;
  }
  kicking_ = false;
  if (sel.action == PlayAction::Intercept) {
    goTo(wm, interceptBall(wm, p, s.controllable_m).point_m, "Intercept", a, trace);
  } else if (sel.action == PlayAction::Mark && markOpponent(wm, r.mark, p, a, trace.skills)) {
    return;
  } else if (sel.action == PlayAction::Run && s.runSpot) {
    goTo(wm, *s.runSpot, "Run", a, trace);
  } else {
    goTo(wm, s.position_m, "Position", a, trace);
  }
}

void PlayerBrain::playGoalie(const WorldModel& wm, const Situation& s, bool mayPlayBall, Action& a,
                             DecisionTrace& trace) {
  writePhase1Trace(trace, wm, Phase1Result{}, assets_.params, ballPathHorizon_s());
  const bool goalKick = wm.playMode == (wm.self.side == Side::Left ? PlayMode::GoalKickLeft
                                                                   : PlayMode::GoalKickRight);
  const GoalieInputs in{wm, assets_.params, mayPlayBall && s.nearest, goalKick};
  const GoalieAction act = selectGoalieAction(in, trace.checks, trace.reason);
  trace.action = kGoalie[static_cast<std::size_t>(act)].name;
  if (act == GoalieAction::Clear) {
    kickWith(wm, PlayAction::Clear, Phase1Result{}, a, trace);
    return;
  }
  kicking_ = false;
  if (act == GoalieAction::Catch) {
    catchBall(a, wm);
    trace.skills.push_back({"Catch", "Catch", 0});
  } else {
    goTo(wm, guardPoint(wm), "Guard", a, trace);
  }
}

void PlayerBrain::kickWith(const WorldModel& wm, PlayAction action, const Phase1Result& r,
                           Action& a, DecisionTrace& trace) {
  const AgentParams& p = assets_.params;
  std::optional<KickToOrder> order;
  if (action == PlayAction::Shoot) order = shootOrder(wm, r.shoot, p);
  if (action == PlayAction::Pass) order = passOrder(r.pass);
  if (action == PlayAction::Dribble) order = dribbleOrder(wm, dribbleDirection(wm), p);
  if (!order) order = clearOrder(wm, p);
  if (!kicking_ || kick_.state() == KickToSkill::State::Done) kick_.reset();
  kick_.run(wm, *order, p, a, trace.skills);
  kicking_ = true;
  committed_ = action;
  if (action == PlayAction::Pass) committedPass_ = trace.pass;
  order_ = *order;
  committedBall_m = wm.ballPos();
  committedCycles_ = 0;
}

bool PlayerBrain::carryingOn(const WorldModel& wm) const {
  return kicking_ && kick_.state() != KickToSkill::State::Done &&
         committedCycles_ < assets_.params.play.commitCycles &&
         (wm.ballPos() - committedBall_m).norm() <= assets_.params.play.commitBallShift_m;
}

void PlayerBrain::goTo(const WorldModel& wm, const Eigen::Vector2d& target, std::string_view skill,
                       Action& a, DecisionTrace& trace) const {
  const double left = agent::driveTo(a, wm, target, assets_.params);
  trace.skills.push_back({std::string(skill), left > 0.3 ? "Drive" : "Arrived", 0});
}

}  // namespace scorpius::agent
