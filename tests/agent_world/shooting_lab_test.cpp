// Shots against the real goalie (the team's PlayerBrain as unum 1 of the right team) in the
// embedded simulation: the shooter kicks at a fixed goal target (lateral and height, the
// elevation from elevationForHeight) from a fixed spot; the test counts goals and catches.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "agent/decide/shoot_to_goal.h"
#include "agent/play/play_assets.h"
#include "agent/play/player_brain.h"
#include "agent/skills/ball_skills.h"
#include "agent/skills/basic_skills.h"
#include "agent/skills/find_ball_skill.h"
#include "agent/skills/kick_to_skill.h"
#include "tests/agent_world/sim_harness.h"

namespace scorpius::agent {
namespace {

struct FixedShooter {
  const AgentParams* p;
  Eigen::Vector2d target{15.0, 0.0};
  double height = 0.0;
  KickToSkill skill{"Shoot"};
  bool started = false;
  void operator()(const WorldModel& wm, Action& a) {
    std::vector<SkillTrace> path;
    findBall(wm, *p, a, path);
    if (!started || !wm.ball.known() || wm.playMode != PlayMode::PlayOn ||
        skill.state() == KickToSkill::State::Done) {
      drive(a, Eigen::Vector3d::Zero(), p->body);
      return;
    }
    const double elev =
        height > 0 ? elevationForHeight(wm.ballPos(), target, height, *p).value_or(0.0) : 0.0;
    skill.run(wm, KickToOrder{target, p->body.maxKickForce, elev, 0.01}, *p, a, path);
  }
};

struct LabResult {
  int goals = 0, catches = 0, other = 0;
};

LabResult shootAt(double bx, double by, double ty, double tz, int trials, std::uint64_t seed) {
  SimHarness h(seed);
  FixedShooter shooter{&h.params};
  shooter.target = {15.0, ty};
  shooter.height = tz;
  auto assets = loadPlayAssets(SCORPIUS_ASSET_DIR, "4_4_2");
  EXPECT_TRUE(assets.ok());
  PlayerBrain keeper(*assets, PlaySwitches{false, false, false, false, false});
  h.addPlayer("Us", 9, std::ref(shooter));
  h.addPlayer("Them", 1, [&keeper](const WorldModel& wm, Action& a) {
    DecisionTrace t;
    keeper.decide(wm, a, t);
  });
  EXPECT_TRUE(h.cyclesUntilReady(200));
  LabResult r;
  const Eigen::Vector2d ball{bx, by};
  const Eigen::Vector2d u = (shooter.target - ball).normalized();
  for (int trial = 0; trial < trials; ++trial) {
    std::ostringstream s;
    const Eigen::Vector2d me = ball - 0.5 * u;
    // The keeper at his guard spot for this ball (goalie.cpp: 0.3 m out, on the line to it).
    const double gy = std::clamp(by * 0.3 / (15.0 - bx), -0.8, 0.8);
    s << "(playMode PlayOn)(ball (pos " << bx << ' ' << by << " 0.042)(vel 0 0 0))"
      << "(agent (team Left)(unum 9)(pos " << me.x() << ' ' << me.y() << " 0.22))"
      << "(agent (team Right)(unum 1)(pos 14.7 " << gy << " 0.22))";
    shooter.started = false;
    h.trainer(s.str());
    for (int c = 0; c < 40; ++c) h.cycle();  // both see the scene
    h.trainer(s.str());
    shooter.skill.reset();
    shooter.started = true;
    const std::size_t before = h.events().size();
    int outcome = 0;
    for (int c = 0; c < 150 && outcome == 0; ++c) {
      h.cycle();
      for (std::size_t e = before; e < h.events().size(); ++e) {
        const auto k = h.events()[e].kind;
        if (k == sim::EventKind::Goal) outcome = 1;
        if (k == sim::EventKind::Catch) outcome = 2;
        if (k == sim::EventKind::BallOut) outcome = 3;
      }
    }
    (outcome == 1 ? r.goals : (outcome == 2 ? r.catches : r.other))++;
    shooter.started = false;
    for (int c = 0; c < 30; ++c) h.cycle();
  }
  return r;
}

// Why the shoot DM refuses nearly every shot at a keeper in position (docs/team.md): his catch
// reach, a 1.06 m sphere round his centre, covers the top corners too, because a ball aimed
// there passes within reach in front of the line. Measured with the real goalie over
// 36 x 6 shots (ground, 0.45 m and 0.65 m; 4, 7 and 10 m; straight and 3 m wide): 4 goals.
TEST(ShootingLab, AGuardingKeeperCatchesTopCornerShotsFromSevenMetres) {
  const LabResult r = shootAt(8.0, 3.0, -0.9, 0.65, 6, 11);
  EXPECT_EQ(r.goals, 0);
  EXPECT_GE(r.catches, 5);
  RecordProperty("catches_of_6", std::to_string(r.catches));
}

}  // namespace
}  // namespace scorpius::agent
