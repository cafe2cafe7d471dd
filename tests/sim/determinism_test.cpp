// Determinism (style-by-example 7.9): one seed gives the same match bit for bit, another seed a
// different one, and a copied state (its ODE world rebuilt) continues identically.

#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

// A scripted match: 6 agents that chase the ball with seeded commands, kick and talk.
struct ScriptedMatch {
  SimParams p = testing::paramsWith("embedded");
  SimState s;
  Rng script{77};  // the script's own choices, independent of the server seed

  explicit ScriptedMatch(std::uint64_t seed) : s(makeSimState(p, seed)) {
    for (int i = 0; i < 6; ++i) {
      const AgentSlot a = addAgent(s);
      const std::vector<AgentCommand> join = {{a, {protocol::SceneCommand{"sphere.rsg", -1}}}};
      step(p, s, join);
      const std::vector<AgentCommand> init = {
          {a,
           {protocol::InitCommand{i / 2 + 1, i % 2 ? "Reds" : "Blues"},
            protocol::BeamCommand{-2.0 - i, 1.0 * i - 2.5, 0}}}};
      step(p, s, init);
    }
  }

  void run(int cycles) {
    for (int c = 0; c < cycles; ++c) {
      std::vector<AgentCommand> cmds;
      for (AgentSlot a = 0; a < s.agents.size(); ++a) {
        const Eigen::Vector3d to = s.ball.pos_m - s.agents[a].pos_m;
        const double sign = s.agents[a].id.side == Side::Right ? -1.0 : 1.0;
        AgentCommand cmd{a,
                         {protocol::DriveCommand{sign * 100 * to.x() / (to.norm() + 1e-9),
                                                 sign * 100 * to.y() / (to.norm() + 1e-9), 0},
                          protocol::KickCommand{script.uniform(0, 30), script.uniform(20, 100)},
                          protocol::PanTiltCommand{script.uniform(-20, 20), 0}}};
        if (c % 25 == 0) cmd.effectors.push_back(protocol::SayCommand{"hi" + std::to_string(c)});
        cmds.push_back(std::move(cmd));
      }
      step(p, s, cmds);
    }
  }
};

TEST(Determinism, SameSeedSameHashDifferentSeedDifferent) {
  ScriptedMatch a(42), b(42), c(43);
  a.run(1500);
  b.run(1500);
  c.run(1500);
  EXPECT_EQ(stateHash(a.s), stateHash(b.s));
  EXPECT_NE(stateHash(a.s), stateHash(c.s));
  EXPECT_NE(a.s.referee.playMode, PlayMode::BeforeKickOff);  // the match really played
  EXPECT_GT(a.s.ball.pos_m.head<2>().norm(), 0.0);
}

TEST(Determinism, CopiedStateRebuildsItsWorldAndContinuesIdentically) {
  ScriptedMatch a(5);
  a.run(400);
  ScriptedMatch b(5);
  b.s = a.s;  // a fresh ODE world is built from the plain state
  b.script = a.script;
  a.run(400);
  b.run(400);
  EXPECT_EQ(stateHash(a.s), stateHash(b.s));
}

}  // namespace
}  // namespace scorpius::sim
