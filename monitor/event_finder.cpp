#include "monitor/event_finder.h"

#include <algorithm>

namespace scorpius::cli {
namespace {

std::string playerName(const PlayerId& id) {
  const char side = id.side == Side::Left ? 'L' : (id.side == Side::Right ? 'R' : '?');
  return side + std::to_string(id.unum);
}

bool decidedPass(const DecisionTrace& t) {
  return t.action == "Pass" && t.pass.chosen >= 0 &&
         static_cast<std::size_t>(t.pass.chosen) < t.pass.candidates.size();
}

std::string passLabel(const DecisionTrace& t) {
  const PassCandidateTrace& c = t.pass.candidates[static_cast<std::size_t>(t.pass.chosen)];
  return "pass " + playerName(t.player) + " -> " + playerName(c.receiver) + " (" +
         std::string(passTypeName(c.type)) + ")";
}

std::string teamName(const GameState& g, Side side) {
  const std::string& name = side == Side::Left ? g.teamLeft : g.teamRight;
  return name.empty() ? std::string(sideName(side)) : name;
}

}  // namespace

Result<EventKind> parseEventKind(std::string_view text) {
  if (text == "goal") return EventKind::Goal;
  if (text == "pass") return EventKind::Pass;
  if (text == "playmode") return EventKind::PlayMode;
  return Error{"--event: expected goal, pass or playmode, got '" + std::string(text) + "'"};
}

std::string_view eventKindName(EventKind kind) {
  switch (kind) {
    case EventKind::Goal:
      return "goal";
    case EventKind::Pass:
      return "pass";
    case EventKind::PlayMode:
      return "playmode";
  }
  return "goal";
}

void EventFinder::observeGoal(const Frame& frame) {
  const GameState& g = frame.game;
  const Side scorer = g.scoreLeft > previous_->scoreLeft     ? Side::Left
                      : g.scoreRight > previous_->scoreRight ? Side::Right
                                                             : Side::Unknown;
  if (scorer == Side::Unknown) return;
  events_.push_back({EventKind::Goal, g.time_s,
                     "goal " + teamName(g, scorer) + " " + std::to_string(g.scoreLeft) + ":" +
                         std::to_string(g.scoreRight)});
}

void EventFinder::observePlayMode(const Frame& frame) {
  const GameState& g = frame.game;
  if (g.playMode == previous_->playMode) return;
  events_.push_back({EventKind::PlayMode, g.time_s,
                     std::string(playModeName(previous_->playMode)) + " -> " +
                         std::string(playModeName(g.playMode))});
}

void EventFinder::observeKickedPasses(const Frame& frame,
                                      const std::function<std::vector<DecisionTrace>()>& traces,
                                      const std::array<int, 2>& kicked) {
  if (kicked == kicked_) return;
  const std::vector<DecisionTrace> now = traces();
  for (const Side side : {Side::Left, Side::Right}) {
    const std::size_t i = side == Side::Left ? 0 : 1;
    for (int n = kicked_[i]; n < kicked[i]; ++n) {
      // The kicker is the team's player whose trace of this cycle decided the pass.
      const auto kicker = std::find_if(now.begin(), now.end(), [&](const DecisionTrace& t) {
        return t.player.side == side && decidedPass(t);
      });
      events_.push_back(
          {EventKind::Pass, frame.game.time_s,
           kicker != now.end() ? passLabel(*kicker) : "pass " + teamName(frame.game, side)});
    }
  }
  kicked_ = kicked;
}

void EventFinder::observeTracedPasses(std::span<const DecisionTrace> traces) {
  for (const DecisionTrace& before : passing_) {
    const auto now = std::find_if(traces.begin(), traces.end(), [&](const DecisionTrace& t) {
      return t.player == before.player && decidedPass(t);
    });
    if (now == traces.end())
      events_.push_back({EventKind::Pass, previousTime_s_, passLabel(before)});
  }
  passing_.clear();
  for (const DecisionTrace& t : traces) {
    if (decidedPass(t)) passing_.push_back(t);
  }
}

void EventFinder::observe(const Frame& frame,
                          const std::function<std::vector<DecisionTrace>()>& traces,
                          const std::optional<std::array<int, 2>>& passesKicked) {
  if (previous_) {
    if (kind_ == EventKind::Goal) observeGoal(frame);
    if (kind_ == EventKind::PlayMode) observePlayMode(frame);
  }
  if (kind_ == EventKind::Pass) {
    if (passesKicked) {
      observeKickedPasses(frame, traces, *passesKicked);
    } else {
      observeTracedPasses(traces());
    }
  }
  previous_ = frame.game;
  previousTime_s_ = frame.game.time_s;
}

}  // namespace scorpius::cli
