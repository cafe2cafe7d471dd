// step() written over a kept StepEvents and PerceptStorage (what MatchServer does, so a match
// allocates its percept lists once) gives the events, percepts and state of the fresh step():
// checked on a scripted match whose agents pan, run and talk, so the number of players each one
// sees, the hear lists and the vision cycles change from cycle to cycle, and an agent leaves.

#include <string>
#include <vector>

#include "protocol/agent_perceptors.h"
#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

struct Scripted {
  SimParams p = testing::paramsWith("embedded");
  SimState s;
  explicit Scripted(std::uint64_t seed) : s(makeSimState(p, seed)) {}
};

// Ten agents, both teams, joined and beamed to spread-out spots (the referee's kick-off).
void join(Scripted& m) {
  for (int i = 0; i < 10; ++i) {
    const AgentSlot a = addAgent(m.s);
    const int pair = i / 2;  // one of each team per uniform number
    const std::vector<AgentCommand> scene = {{a, {protocol::SceneCommand{"sphere.rsg", -1}}}};
    (void)step(m.p, m.s, scene);
    const std::vector<AgentCommand> init = {
        {a,
         {protocol::InitCommand{pair + 1, i % 2 ? "Reds" : "Blues"},
          protocol::BeamCommand{-1.5 - 1.5 * pair, 2.0 * pair - 4.0, 0}}}};
    (void)step(m.p, m.s, init);
  }
}

// Cycle c's commands: every agent pans by a different amount and drives in a circle; some
// talk; from cycle 120 agent 3 is gone.
std::vector<AgentCommand> commandsAt(const SimState& s, int c) {
  std::vector<AgentCommand> cmds;
  for (AgentSlot a = 0; a < s.agents.size(); ++a) {
    if (!s.agents[a].connected) continue;
    const double phase = 0.05 * c + static_cast<double>(a);
    AgentCommand cmd{a,
                     {protocol::DriveCommand{80 * std::cos(phase), 80 * std::sin(phase), 0},
                      protocol::PanTiltCommand{7.0 + 3.0 * static_cast<double>(a), 0}}};
    if ((c + static_cast<int>(a)) % 17 == 0) {
      cmd.effectors.push_back(protocol::SayCommand{"msg" + std::to_string(c) + "x" +
                                                   std::string(static_cast<std::size_t>(a), 'y')});
    }
    cmds.push_back(std::move(cmd));
  }
  return cmds;
}

std::string textOf(const StepEvents& e) {
  std::string t;
  for (const SimEvent& ev : e.events) {
    t += std::to_string(static_cast<int>(ev.kind)) + "/" + std::to_string(ev.cycle) + "/" +
         std::to_string(ev.agent) + " ";
  }
  for (const AgentPercept& ap : e.percepts) {
    t += "\n" + std::to_string(ap.agent) + ": " + protocol::writePercept(ap.percept) + " +" +
         std::to_string(ap.percept.otherPerceptors);
  }
  return t;
}

TEST(PerceptReuse, KeptStorageGivesTheFreshStepsEventsPerceptsAndState) {
  Scripted fresh(11), kept(11);
  join(fresh);
  join(kept);
  StepEvents reused;
  PerceptStorage storage;
  std::size_t seenMin = 99, seenMax = 0, heard = 0, visionCycles = 0;
  for (int c = 0; c < 240; ++c) {
    if (c == 120) {
      removeAgent(fresh.s, 3);
      removeAgent(kept.s, 3);
    }
    const auto cmds = commandsAt(fresh.s, c);
    const StepEvents a = step(fresh.p, fresh.s, cmds);
    step(kept.p, kept.s, cmds, reused, storage);
    ASSERT_EQ(textOf(a), textOf(reused)) << "cycle " << c;
    ASSERT_EQ(stateHash(fresh.s), stateHash(kept.s)) << "cycle " << c;
    for (const AgentPercept& ap : a.percepts) {
      heard += ap.percept.heard.size();
      if (!ap.percept.vision) continue;
      seenMin = std::min(seenMin, ap.percept.vision->players.size());
      seenMax = std::max(seenMax, ap.percept.vision->players.size());
    }
    visionCycles += !a.percepts.empty() && a.percepts.front().percept.vision ? 1 : 0;
  }
  // The script did exercise what the reuse must get right: lists that shrink and grow, hear
  // lists, cycles with and without vision (every third cycle on this profile).
  EXPECT_LT(seenMin, seenMax);
  EXPECT_GT(heard, 0u);
  EXPECT_EQ(visionCycles, 80u);
}

}  // namespace
}  // namespace scorpius::sim
