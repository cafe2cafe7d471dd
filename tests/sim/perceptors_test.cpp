// Perceptors: the polar convention and landmark geometry against the sphere fixture
// (fixtures/README.md section 4.3), the view cone turned by pan/tilt, vision and AgentState
// periods, GS identity once after init, hear range/length/capacity.

#include <cmath>
#include <numbers>

#include "fixture_lines.h"
#include "protocol/agent_perceptors.h"
#include "sim/perceptors.h"
#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

using testing::paramsWith;
using testing::placeAgent;
using testing::stepIdle;
using testing::stepWith;

AgentBody bodyAt(double x, double y, double z) {
  AgentBody a;
  a.pos_m = {x, y, z};
  return a;
}

TEST(Vision, PolarConventionMatchesTheSphereFixture) {
  const SimParams p = defaultSimParams();
  // README 4.3: at (-1.03, 0.04, 0.40) the sphere sees G1R at (16.07, 3.59, 1.44).
  const auto g1r = polarOf(bodyAt(-1.03, 0.04, 0.40), {15, 1.05, 0.8});
  EXPECT_NEAR(g1r.dist_m, 16.07, 0.01);
  EXPECT_NEAR(g1r.horizontal_deg, 3.59, 0.05);
  EXPECT_NEAR(g1r.vertical_deg, 1.44, 0.05);
  // Before init, at (0, -1): the ball at the centre is seen at +90 degrees (left is positive).
  const auto ball = polarOf(bodyAt(0, -1, 0.29), {0, 0, p.ball.radius_m});
  EXPECT_NEAR(ball.horizontal_deg, 90.0, 1e-9);
  EXPECT_NEAR(ball.dist_m, 1.03, 0.01);
  EXPECT_NEAR(ball.vertical_deg, -13.85, 0.15);
}

TEST(Vision, EveryFixtureLandmarkBeforeThePanIsReproduced) {
  const SimParams p = defaultSimParams();
  int checked = 0;
  for (const auto& t : testing::readTraffic("rcssserver3d-sphereagent-sample.txt")) {
    if (!t.received) continue;
    auto percept = protocol::parsePercept(t.payload);
    ASSERT_TRUE(percept.ok());
    // From 5.78 s (after the beam) until the pan at 7.52 s.
    if (percept->serverTime_s < 5.775 || percept->serverTime_s > 7.505) continue;
    const auto& v = *percept->vision;
    const auto& my = *v.myPos_m;
    for (const auto& seen : v.landmarks) {
      const Landmark* l = nullptr;
      const auto all = landmarks(p);
      for (const auto& cand : all) {
        if (cand.name == seen.name) l = &cand;
      }
      ASSERT_NE(l, nullptr) << seen.name;
      const auto pol = polarOf(bodyAt(my[0], my[1], my[2]), l->pos_m);
      EXPECT_NEAR(pol.dist_m, seen.pol.dist_m, 0.011 + 0.01) << t.lineNo << " " << seen.name;
      EXPECT_NEAR(pol.horizontal_deg, seen.pol.horizontal_deg, 0.09 + 0.05) << t.lineNo;
      EXPECT_NEAR(pol.vertical_deg, seen.pol.vertical_deg, 0.10 + 0.05) << t.lineNo;
      ++checked;
    }
  }
  EXPECT_GE(checked, 340);  // 87 Sees x 4 landmarks
}

TEST(Vision, ViewConeFollowsPanAndTilt) {
  SimParams p = defaultSimParams();
  p.profile.vision.halfAngleH_deg = 45;
  p.profile.vision.halfAngleV_deg = 20;
  AgentBody a = bodyAt(0, 0, 0.22);
  const Eigen::Vector3d ahead{5, 0, 0.22}, behind{-5, 0, 0.22}, left{0, 5, 0.22};
  EXPECT_TRUE(inViewCone(p, polarOf(a, ahead)));
  EXPECT_FALSE(inViewCone(p, polarOf(a, behind)));
  EXPECT_FALSE(inViewCone(p, polarOf(a, left)));
  a.pan_rad = std::numbers::pi / 2;
  EXPECT_TRUE(inViewCone(p, polarOf(a, left)));
  EXPECT_FALSE(inViewCone(p, polarOf(a, ahead)));
  EXPECT_NEAR(polarOf(a, left).horizontal_deg, 0, 1e-9);
  a.pan_rad = 0;
  const Eigen::Vector3d high{2, 0, 2.0};  // 40 degrees up
  EXPECT_FALSE(inViewCone(p, polarOf(a, high)));
  a.tilt_rad = 25 * std::numbers::pi / 180;
  EXPECT_TRUE(inViewCone(p, polarOf(a, high)));
  EXPECT_FALSE(inViewCone(p, polarOf(a, {0.05, 0, 0.22})));  // closer than 0.1 m: dropped
}

TEST(Vision, PeriodsPlayersAndMirroredMyPos) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  const AgentSlot l = placeAgent(p, s, Side::Left, 2, -3, 0);
  const AgentSlot r = placeAgent(p, s, Side::Right, 7, 3, 1);
  int sees = 0, states = 0;
  for (int i = 0; i < 30; ++i) {
    const auto ev = stepIdle(p, s);
    ASSERT_EQ(ev.percepts.size(), 2u);
    const auto& mine = ev.percepts[0].percept;
    sees += mine.vision.has_value();
    states += mine.agentState.has_value();
    if (mine.vision) {
      ASSERT_EQ(mine.vision->players.size(), 1u);  // the other agent, never itself
      EXPECT_EQ(mine.vision->players[0].team, "RightTeam");
      EXPECT_EQ(mine.vision->players[0].id, 7);
      EXPECT_NEAR(mine.vision->players[0].parts[0].pol.dist_m, std::hypot(6.0, 1.0), 0.05);
      const auto& theirs = *ev.percepts[1].percept.vision;
      EXPECT_NEAR((*theirs.myPos_m)[0], -s.agents[r].pos_m.x(), 0.01);  // own-side frame
    }
  }
  EXPECT_EQ(sees, 10);   // every 3 cycles
  EXPECT_EQ(states, 3);  // every 10 cycles
  (void)l;
  const SimParams stock = paramsWith("rcssserver3d-0.7.3-sphere");
  SimState s2 = makeSimState(stock, 1);
  placeAgent(stock, s2, Side::Left, 2, -3, 0);
  placeAgent(stock, s2, Side::Right, 7, 3, 1);
  const auto ev = stepIdle(stock, s2);
  ASSERT_TRUE(ev.percepts[0].percept.vision);                   // every cycle
  EXPECT_TRUE(ev.percepts[0].percept.vision->players.empty());  // 0.7.3: no P for spheres
}

TEST(GameState, IdentityOnlyInTheFirstGsAfterInit) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  const AgentSlot a = addAgent(s);
  auto ev = stepWith(p, s, a, protocol::SceneCommand{"sphere.rsg", -1});
  ASSERT_EQ(ev.percepts.size(), 1u);
  EXPECT_FALSE(ev.percepts[0].percept.gameState->unum);
  ev = stepWith(p, s, a, protocol::InitCommand{5, "Sphere"});
  EXPECT_EQ(ev.percepts[0].percept.gameState->unum, 5);
  EXPECT_EQ(ev.percepts[0].percept.gameState->team, Side::Left);
  ev = stepIdle(p, s);
  EXPECT_FALSE(ev.percepts[0].percept.gameState->unum);
  const std::string text = protocol::writePercept(ev.percepts[0].percept);
  EXPECT_EQ(text.rfind("(time (now 0.06))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))", 0), 0u)
      << text;
}

TEST(Hear, SelfRangeLengthAndCapacity) {
  const SimParams p = paramsWith("embedded");
  SimState s = makeSimState(p, 1);
  const AgentSlot a = placeAgent(p, s, Side::Left, 2, 0, 0);
  const AgentSlot b = placeAgent(p, s, Side::Left, 3, 3, 4);
  const AgentSlot c = placeAgent(p, s, Side::Left, 4, -3, 0);
  const AgentSlot far = placeAgent(p, s, Side::Right, 5, 0, 60);  // beyond 50 m from b and c
  testing::playOn(s);
  const std::vector<AgentCommand> both = {{b, {protocol::SayCommand{"pass2me"}}},
                                          {c, {protocol::SayCommand{"mine"}}}};
  auto ev = step(p, s, both);
  const auto& heardByA = ev.percepts[0].percept.heard;
  ASSERT_EQ(heardByA.size(), 1u);  // one teammate message per capacity period
  EXPECT_EQ(heardByA[0].message, "pass2me");
  EXPECT_FALSE(heardByA[0].self);
  EXPECT_NEAR(heardByA[0].direction_deg, std::atan2(4.0, 3.0) * 180 / std::numbers::pi, 0.01);
  EXPECT_EQ(heardByA[0].team, "LeftTeam");
  EXPECT_TRUE(ev.percepts[1].percept.heard[0].self);
  EXPECT_TRUE(ev.percepts[far].percept.heard.empty());  // 56 m away: out of range
  ev = testing::stepWith(p, s, b, protocol::SayCommand{"again"});
  EXPECT_TRUE(ev.percepts[0].percept.heard.empty());  // capacity 1 < 2
  ev = testing::stepWith(p, s, b, protocol::SayCommand{"third"});
  ASSERT_EQ(ev.percepts[0].percept.heard.size(), 1u);
  testing::stepWith(p, s, b, protocol::SayCommand{std::string(21, 'x')});
  EXPECT_EQ(s.warnings.badSay, 1u);
  (void)a;
}

}  // namespace
}  // namespace scorpius::sim
