#pragma once
// What a match summary reports per team: goals, kicks, shots, passes by type with their success,
// possession and the share of decisions under each fuzzy strategy. Counted from the server's
// events (what happened) and the agents' traces (what they meant by it).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/sim_state.h"
#include "sim/step_events.h"
#include "soccer/decision_trace.h"

namespace scorpius::cli {

struct TeamStats {
  std::string name;
  int goals = 0;
  int kicks = 0;
  int shots = 0;
  std::array<int, 3> passes{};           // by PassType: Secure, Normal, Risky
  std::array<int, 3> passesCompleted{};  // the next touch was a team-mate's
  std::uint64_t possessionCycles = 0;    // cycles in which this team touched the ball last
  std::array<std::uint64_t, 4> strategyDecisions{};  // Danger, Careful, Attack, GoodToGoal
};

class MatchStats {
 public:
  // Call once per cycle with that cycle's events and both teams' last traces.
  void record(const sim::SimState& state, const sim::StepEvents& events,
              std::span<const DecisionTrace> left, std::span<const DecisionTrace> right);
  [[nodiscard]] const TeamStats& team(Side s) const { return s == Side::Right ? right_ : left_; }
  TeamStats& team(Side s) { return s == Side::Right ? right_ : left_; }
  [[nodiscard]] std::uint64_t cycles() const { return cycles_; }

 private:
  struct PendingPass {
    Side side = Side::Unknown;
    sim::AgentSlot kicker = 0;
    int type = 0;
  };
  void onKick(const sim::SimState& state, sim::AgentSlot kicker,
              std::span<const DecisionTrace> traces);
  void onTouch(const sim::SimState& state, sim::AgentSlot toucher);

  TeamStats left_;
  TeamStats right_;
  std::vector<PendingPass> pending_;  // at most one: the last pass not yet received
  std::uint64_t cycles_ = 0;
};

}  // namespace scorpius::cli
