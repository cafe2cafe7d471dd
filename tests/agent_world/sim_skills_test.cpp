// Skills in the embedded simulation (sim/): the agents play through the agent protocol only,
// and the test compares with the server's truth. Seeded: the same run every time.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "agent/decide/can_pass.h"
#include "agent/decide/shoot_to_goal.h"
#include "agent/skills/ball_skills.h"
#include "agent/skills/basic_skills.h"
#include "agent/skills/find_ball_skill.h"
#include "agent/skills/kick_to_skill.h"
#include "tests/agent_world/sim_harness.h"

namespace scorpius::agent {
namespace {

std::string place(double bx, double by, int unum, double ax, double ay) {
  std::ostringstream s;
  s << "(playMode PlayOn)(ball (pos " << bx << ' ' << by
    << " 0.042)(vel 0 0 0))(agent (team Left)(unum " << unum << ")(pos " << ax << ' ' << ay
    << " 0.22))";
  return s.str();
}

// Shoot: get behind the ball and kick at the best goal target, looking after the ball.
struct Shooter {
  const AgentParams* p;
  KickToSkill skill{"Shoot"};
  void operator()(const WorldModel& wm, Action& a) {
    std::vector<SkillTrace> path;
    findBall(wm, *p, a, path);
    if (!wm.ball.known() || wm.playMode != PlayMode::PlayOn) {
      drive(a, Eigen::Vector3d::Zero(), p->body);
      return;
    }
    const auto order = shootOrder(wm, shootToGoal(wm, *p), *p)
                           .value_or(KickToOrder{wm.theirGoal(), p->body.maxKickForce, 0.0});
    if (skill.state() == KickToSkill::State::Done) skill.reset();
    skill.run(wm, order, *p, a, path);
  }
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// Each trial must score within kShotCycles (game time, not wall clock): from 1.5 m in front of
// the ball, circling it takes about 1.7 s and the shot up to 0.8 s; running in along the kick
// line instead of stopping behind the ball keeps every trial under 4 s (p50 2.1 s measured).
constexpr int kShotCycles = 200;

TEST(SimSkills, ShootsIntoTheEmptyGoalFromTenRandomStartsWithABoundedWorldModelError) {
  SimHarness h(20261213);
  Shooter shooter{&h.params};
  SimPlayer& me = h.addPlayer("Scorpius", 9, std::ref(shooter));
  ASSERT_TRUE(h.cyclesUntilReady(200));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> bx(3.0, 10.0), by(-5.0, 5.0), ang(-3.14159, 3.14159);
  std::vector<double> selfErr, ballErr, toGoal;
  int goals = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const double x = bx(rng), y = by(rng), a = ang(rng);
    h.trainer(place(x, y, 9, x + 1.5 * std::cos(a), y + 1.5 * std::sin(a)));
    shooter.skill.reset();
    const std::size_t before = h.events().size();
    bool scored = false;
    int c = 0;
    for (; c < kShotCycles && !scored; ++c) {
      h.cycle();
      for (std::size_t e = before; e < h.events().size(); ++e) {
        scored = scored ||
                 (h.events()[e].kind == sim::EventKind::Goal && h.events()[e].side == Side::Left);
      }
      const WorldModel& wm = me.world->model();
      const sim::AgentBody* truth = h.body(Side::Left, 9);
      if (c > 10 && truth) selfErr.push_back((wm.me.pos_m - truth->pos_m.head<2>()).norm());
      if (c > 10 && wm.ball.source == BeliefSource::Seen &&
          wm.serverTime_s - wm.ball.lastSeen_s < 0.07) {
        ballErr.push_back((wm.ballPos() - h.truth().ball.pos_m.head<2>()).norm());
      }
    }
    goals += scored ? 1 : 0;
    if (scored) toGoal.push_back(c * 0.02);
    EXPECT_TRUE(scored) << "trial " << trial << " from ball (" << x << ", " << y << ")";
    for (int s = 0; s < 10; ++s) h.cycle();  // let the referee settle Goal_Left
  }
  EXPECT_EQ(goals, 10);
  RecordProperty("to_goal_p50_s", std::to_string(percentile(toGoal, 0.5)));
  RecordProperty("to_goal_max_s", std::to_string(percentile(toGoal, 1.0)));
  RecordProperty("self_p50_m", std::to_string(percentile(selfErr, 0.5)));
  RecordProperty("self_p95_m", std::to_string(percentile(selfErr, 0.95)));
  RecordProperty("ball_p50_m", std::to_string(percentile(ballErr, 0.5)));
  RecordProperty("ball_p95_m", std::to_string(percentile(ballErr, 0.95)));
  EXPECT_LT(percentile(selfErr, 0.95), 0.10);
  EXPECT_LT(percentile(ballErr, 0.95), 0.30);
  EXPECT_GT(selfErr.size(), 300u);
  EXPECT_GT(ballErr.size(), 150u);
}

TEST(SimSkills, ASecurePassArrives) {
  SimHarness h(99);
  const AgentParams& p = h.params;
  KickToSkill passSkill{"Pass"};
  PassCandidateTrace verdict;
  bool kicked = false;
  auto passer = [&](const WorldModel& wm, Action& a) {
    std::vector<SkillTrace> path;
    findBall(wm, p, a, path);
    const PlayerBelief* mate = wm.teammate(7);
    if (!mate || !wm.ball.known() || wm.playMode != PlayMode::PlayOn || kicked) {
      drive(a, Eigen::Vector3d::Zero(), p.body);
      return;
    }
    verdict = canPass(wm, *mate, {PassType::Secure, 0.05}, p);
    if (!verdict.ok) return;
    PassTrace t;
    t.candidates.push_back(verdict);
    t.chosen = 0;
    passSkill.run(wm, *passOrder(t), p, a, path);
    kicked = passSkill.state() == KickToSkill::State::WaitKick;
  };
  auto receiver = [&](const WorldModel& wm, Action& a) {
    std::vector<SkillTrace> path;
    findBall(wm, p, a, path);
    drive(a, Eigen::Vector3d::Zero(), p.body);
  };
  h.addPlayer("Scorpius", 9, passer);
  h.addPlayer("Scorpius", 7, receiver);
  ASSERT_TRUE(h.cyclesUntilReady(200));
  h.trainer(place(0.0, 0.0, 9, -0.6, -0.3) + "(agent (team Left)(unum 7)(pos 7 2 0.22))");
  double closest = 1e9;
  int kickedAt = -1;
  for (int c = 0; c < 400; ++c) {
    h.cycle();
    if (!kicked) continue;
    if (kickedAt < 0) kickedAt = c;
    const sim::AgentBody* r = h.body(Side::Left, 7);
    ASSERT_NE(r, nullptr);
    closest = std::min(closest, (h.truth().ball.pos_m.head<2>() - r->pos_m.head<2>()).norm());
  }
  ASSERT_TRUE(kicked);
  // From 0.67 m beside the ball to the kick, running in along the kick line: about a second.
  EXPECT_LT(kickedAt, 75);
  RecordProperty("pass_kicked_after_cycles", std::to_string(kickedAt));
  EXPECT_EQ(verdict.type, PassType::Secure);
  EXPECT_TRUE(verdict.ok);
  // The ball reaches the receiver: it touches him (0.22 + 0.042) or stops within his reach.
  EXPECT_LT(closest, 0.5);
  RecordProperty("pass_closest_m", std::to_string(closest));
}

}  // namespace
}  // namespace scorpius::agent
