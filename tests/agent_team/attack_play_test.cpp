// The full team's attacking play (agent/play/attack_play.h) on constructed world states with
// the shipped parameters: the real shoot DM decides whether a receiver would have a shot once
// the keeper has moved, and the selection lists put PassToShooter, Run and ShootAnyway where
// docs/team.md says, switched off for the baseline.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "agent/decide/phase1.h"
#include "agent/decide/shoot_to_goal.h"
#include "agent/play/action_selection.h"
#include "agent/play/attack_play.h"
#include "agent/play/goalie.h"
#include "agent/strategy/formation.h"
#include "tests/agent_team/selection_world.h"

namespace scorpius::agent {
namespace {

std::vector<std::string> names(const std::vector<CheckTrace>& checks) {
  std::vector<std::string> n;
  n.reserve(checks.size());
  for (const auto& c : checks) n.push_back(c.name + (c.applies ? "+" : "-"));
  return n;
}

using Names = std::vector<std::string>;

// Ball on the right wing near their line, keeper on the near post; receiver #10 free at the
// far side of the goal mouth.
WorldModel wingPlay(const Eigen::Vector2d& keeper) {
  WorldModel wm = onTheBall({12.7, 4.0}, {13.0, 4.0});
  add(wm.opponents, Side::Right, 1, keeper);
  add(wm.teammates, Side::Left, 10, {12.5, -1.5});
  return wm;
}

TEST(AttackPlay, TheKeeperMovesTowardsWhereHeWillGuardTheNewBall) {
  const AgentParams p = shippedParams();
  const AttackParams a;
  const WorldModel wm = wingPlay({14.7, 0.8});
  PassCandidateTrace c;
  c.target_m = {12.5, -1.5};
  c.ballTime_s = 0.8;
  const WorldModel after = worldAfterPass(wm, c, p, a);
  const Eigen::Vector2d guard = -guardPointFor(wm.field, -c.target_m);
  EXPECT_NEAR(guard.x(), 14.7, 1e-9);  // 0.3 m in front of their line
  EXPECT_LT(guard.y(), 0.0);           // on the receiver's side of the centre
  const Eigen::Vector2d k = after.opponents[0].pos_m;
  EXPECT_LT((k - guard).norm(), (wm.opponents[0].pos_m - guard).norm());
  EXPECT_LE((k - wm.opponents[0].pos_m).norm(),
            a.moveShare * p.body.maxSpeed_mps * (c.ballTime_s + a.controlTime_s) + 1e-9);
  // The receiver stands behind the ball, facing their goal.
  EXPECT_LT(after.me.pos_m.x(), c.target_m.x());
  EXPECT_DOUBLE_EQ(after.ballPos().x(), 12.5);
}

TEST(AttackPlay, APassFindsAShooterOnlyWhenTheKeeperCannotGetBack) {
  const AgentParams p = shippedParams();
  const AttackParams a;
  const auto candidates = [&](const WorldModel& wm) {
    PassTrace t;
    PassCandidateTrace c;
    c.receiver = {Side::Left, 10};
    c.target_m = {12.5, -1.5};
    c.ok = true;
    c.ballTime_s = 0.9;
    t.candidates.push_back(c);
    return findShotPass(wm, t, p, a);
  };
  // On his near post he reaches the far side in time (the keeper covers the mouth).
  const ShotPass guarded = candidates(wingPlay({14.7, 0.8}));
  EXPECT_EQ(guarded.candidate, -1) << guarded.reason;
  EXPECT_NE(guarded.reason.find("none with a shot"), std::string::npos);
  // Drawn out to the wing he does not.
  const ShotPass drawn = candidates(wingPlay({13.2, 5.0}));
  ASSERT_EQ(drawn.candidate, 0) << drawn.reason;
  EXPECT_GT(drawn.dt_s, 0.0);
  EXPECT_NE(drawn.reason.find("to #10"), std::string::npos) << drawn.reason;
}

TEST(AttackPlay, PassToShooterGoesBeforeTheSafestPassOnlyWhenSwitchedOn) {
  const AgentParams p = shippedParams();
  WorldModel wm = wingPlay({14.7, 0.8});
  Phase1Inputs in;
  in.markArea = {{-15, -10}, {15, 10}};
  const Phase1Result r = runPhase1(wm, in, p);
  SelectionInputs si{.wm = wm, .phase1 = r};
  si.hasBall = true;
  si.nearestToBall = true;
  si.shotPassCandidate = r.pass.candidates.empty() ? -1 : 0;
  si.shotPassReason = "to #10, his shot dt 0.40 s";
  ASSERT_FALSE(r.shoot.ok);  // the keeper on his near post stops every direct shot
  std::vector<CheckTrace> off;
  (void)selectAction(si, off);
  ASSERT_GE(off.size(), 2u);
  EXPECT_EQ(off[1].name, "PassToShooter");
  EXPECT_FALSE(off[1].applies);
  EXPECT_NE(off[1].reason.find("switched off"), std::string::npos);
  si.attackEnabled = true;
  std::vector<CheckTrace> on;
  const Selection sel = selectAction(si, on);
  ASSERT_FALSE(r.pass.candidates.empty());
  EXPECT_EQ(sel.action, PlayAction::Pass);
  EXPECT_EQ(names(on), (Names{"Shoot-", "PassToShooter+"}));
  EXPECT_EQ(on[1].reason, "to #10, his shot dt 0.40 s");
}

TEST(AttackPlay, ShootAnywayTakesTheKeepersSlowestTargetNearTheirGoal) {
  const AgentParams p = shippedParams();
  // Shipped at 12 m (docs/team.md, session 14); checked here at 8 m and switched off (0).
  AttackParams a;
  a.shootAnyway_m = 8.0;
  AttackParams off;
  off.shootAnyway_m = 0.0;
  // 5.7 m out, keeper on his guard spot: every target refused GoalieFaster.
  WorldModel wm = onTheBall({9.0, 0.0}, {9.3, 0.0});
  add(wm.opponents, Side::Right, 1, {14.7, 0.0});
  const ShootTrace s = shootToGoal(wm, p);
  ASSERT_FALSE(s.ok);
  EXPECT_EQ(blockedShotTarget(wm, s, off), -1);
  EXPECT_GE(blockedShotTarget(wm, s, p.attack), 0);
  const int best = blockedShotTarget(wm, s, a);
  ASSERT_GE(best, 0);
  for (const auto& t : s.targets) {
    if (t.refusal == Refusal::GoalieFaster) {
      EXPECT_LE(t.dt_s, s.targets[static_cast<std::size_t>(best)].dt_s);
    }
  }
  // Farther than shootAnyway_m: no shot, the clearance stays.
  WorldModel far = onTheBall({4.0, 0.0}, {4.3, 0.0});
  add(far.opponents, Side::Right, 1, {14.7, 0.0});
  EXPECT_EQ(blockedShotTarget(far, shootToGoal(far, p), a), -1);

  Phase1Result r;
  r.shoot = s;
  SelectionInputs si{.wm = wm, .phase1 = r};
  si.hasBall = true;
  si.nearestToBall = true;
  si.dribbleEnabled = false;
  si.attackEnabled = true;
  si.blockedShotTarget = best;
  si.keeperCoversGoal = false;
  std::vector<CheckTrace> checks;
  EXPECT_EQ(selectAction(si, checks).action, PlayAction::Shoot);
  EXPECT_EQ(names(checks), (Names{"Shoot-", "PassToShooter-", "Pass-", "ShootAnyway+"}));
  EXPECT_NE(checks.back().reason.find("keeper slowest"), std::string::npos);

  // A keeper whose reach spans the mouth catches such shots: dribble, or clear the ball.
  si.keeperCoversGoal = true;
  checks.clear();
  EXPECT_EQ(selectAction(si, checks).action, PlayAction::Clear);
  EXPECT_EQ(names(checks),
            (Names{"Shoot-", "PassToShooter-", "Pass-", "ShootAnyway-", "Dribble-", "Clear+"}));
  EXPECT_NE(checks[3].reason.find("covers the mouth"), std::string::npos) << checks[3].reason;
}

TEST(AttackPlay, AttackersTakeTheirFinishingSpotsInTheAttackingThird) {
  auto f = loadFormation(std::string(SCORPIUS_ASSET_DIR) + "/formations/4_4_2.json");
  ASSERT_TRUE(f.ok()) << f.error().message;
  const FieldGeometry field;
  const AttackParams a;
  const auto spot10 = finishingSpot(field, f.value().slot(10), {8.0, 3.0}, a);
  const auto spot11 = finishingSpot(field, f.value().slot(11), {8.0, 3.0}, a);
  ASSERT_TRUE(spot10 && spot11);
  EXPECT_DOUBLE_EQ(spot10->x(), 12.5);
  EXPECT_DOUBLE_EQ(spot10->y(), 1.5);  // #10 plays on the left (+y), #11 on the right
  EXPECT_DOUBLE_EQ(spot11->y(), -1.5);
  EXPECT_FALSE(finishingSpot(field, f.value().slot(10), {2.0, 0.0}, a));  // ball short of it
  EXPECT_FALSE(finishingSpot(field, f.value().slot(7), {8.0, 0.0}, a));   // a half back

  WorldModel wm = onTheBall({5.0, 0.0}, {8.0, 0.0});
  const Phase1Result r;
  SelectionInputs si{.wm = wm, .phase1 = r};
  si.attackEnabled = true;
  si.hasRunSpot = true;
  std::vector<CheckTrace> checks;
  EXPECT_EQ(selectAction(si, checks).action, PlayAction::Run);
  EXPECT_EQ(names(checks), (Names{"Intercept-", "Run+"}));

  // A keeper who leaves the mouth open is shot at, not waited for: nobody runs.
  si.keeperCoversGoal = false;
  checks.clear();
  EXPECT_EQ(selectAction(si, checks).action, PlayAction::Position);
  ASSERT_GE(checks.size(), 2U);
  EXPECT_EQ(checks[1].name, "Run");
  EXPECT_FALSE(checks[1].applies);
  EXPECT_NE(checks[1].reason.find("leaves the mouth open"), std::string::npos);
}

// The runs wait for a cut-back only where a keeper on his line reaches a ball inside either
// post (2.1 m goal: 1.008 m of reach), as the embedded (1.06 m) and stock (1.84 m) keepers do
// and the paper's (0.324 m) does not.
TEST(AttackPlay, OnlyAKeeperWhoCoversTheMouthIsWaitedFor) {
  const FieldGeometry field;
  ASSERT_DOUBLE_EQ(field.goalWidth_m, 2.1);
  EXPECT_TRUE(keeperCoversGoal(field, 1.06));
  EXPECT_TRUE(keeperCoversGoal(field, 1.84));
  EXPECT_TRUE(keeperCoversGoal(field, 1.008));
  EXPECT_FALSE(keeperCoversGoal(field, 1.0));
  EXPECT_FALSE(keeperCoversGoal(field, 0.322));
}

}  // namespace
}  // namespace scorpius::agent
