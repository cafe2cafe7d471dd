#include "monitor/match_stats.h"

namespace scorpius::cli {
namespace {

const DecisionTrace* traceOf(std::span<const DecisionTrace> traces, std::uint8_t unum) {
  for (const DecisionTrace& t : traces) {
    if (t.player.unum == unum) return &t;
  }
  return nullptr;
}

void countStrategies(std::span<const DecisionTrace> traces, TeamStats& team) {
  for (const DecisionTrace& t : traces) {
    if (t.strategy.evaluated && t.strategy.chosen >= 0 && t.strategy.chosen < 4) {
      ++team.strategyDecisions[static_cast<std::size_t>(t.strategy.chosen)];
    }
  }
}

}  // namespace

void MatchStats::onKick(const sim::SimState& state, sim::AgentSlot kicker,
                        std::span<const DecisionTrace> traces) {
  const PlayerId id = state.agents[kicker].id;
  TeamStats& t = team(id.side);
  ++t.kicks;
  const DecisionTrace* trace = traceOf(traces, id.unum);
  if (trace == nullptr) return;
  if (trace->action == "Shoot") ++t.shots;
  if (trace->action == "Pass" && trace->pass.chosen >= 0 &&
      static_cast<std::size_t>(trace->pass.chosen) < trace->pass.candidates.size()) {
    const auto type = static_cast<int>(trace->pass.candidates[trace->pass.chosen].type);
    ++t.passes[static_cast<std::size_t>(type)];
    pending_.assign(1, PendingPass{id.side, kicker, type});
  }
}

void MatchStats::onTouch(const sim::SimState& state, sim::AgentSlot toucher) {
  if (pending_.empty() || toucher == pending_.front().kicker) return;
  const PendingPass pass = pending_.front();
  pending_.clear();
  if (state.agents[toucher].id.side == pass.side) {
    ++team(pass.side).passesCompleted[static_cast<std::size_t>(pass.type)];
  }
}

void MatchStats::record(const sim::SimState& state, const sim::StepEvents& events,
                        std::span<const DecisionTrace> left, std::span<const DecisionTrace> right) {
  ++cycles_;
  for (const sim::SimEvent& e : events.events) {
    if (e.agent >= state.agents.size() &&
        (e.kind == sim::EventKind::Kick || e.kind == sim::EventKind::Touch)) {
      continue;
    }
    if (e.kind == sim::EventKind::Kick) {
      const bool isLeft = state.agents[e.agent].id.side == Side::Left;
      onKick(state, e.agent, isLeft ? left : right);
    } else if (e.kind == sim::EventKind::Touch) {
      onTouch(state, e.agent);
    }
  }
  const sim::RefereeState& ref = state.referee;
  left_.goals = ref.scoreLeft;
  right_.goals = ref.scoreRight;
  if (ref.lastTouchSide != Side::Unknown) ++team(ref.lastTouchSide).possessionCycles;
  countStrategies(left, left_);
  countStrategies(right, right_);
}

}  // namespace scorpius::cli
