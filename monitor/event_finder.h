#pragma once
// Finds the events a contact sheet is centred on, frame by frame: goals (the score changed),
// play-mode changes (both from the frames' GameState, as any monitor sees them) and passes.
// A pass is exact in an embedded match (the match statistics count a kick by a player whose
// decision was Pass); from a log it comes from the decision traces: the last frame in which a
// player's trace still said Pass, i.e. the kick to within one trace step (0.2 s).

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "soccer/decision_trace.h"
#include "soccer/frame.h"
#include "soccer/result.h"

namespace scorpius::cli {

enum class EventKind { Goal, Pass, PlayMode };

// "goal", "pass" or "playmode": "--event: expected goal, pass or playmode, got 'x'".
Result<EventKind> parseEventKind(std::string_view text);
std::string_view eventKindName(EventKind kind);

struct MatchEvent {
  EventKind kind = EventKind::Goal;
  double time_s = 0.0;
  std::string label;  // "goal LeftTeam 1:0", "KickOff_Left -> PlayOn", "pass L7 -> L9 (Normal)"
};

class EventFinder {
 public:
  explicit EventFinder(EventKind kind) : kind_(kind) {}
  // Frames in order, with the passes kicked so far by the left and right team when the source
  // knows them. `traces` gives the frame's traces; it is called only when a pass needs them.
  void observe(const Frame& frame, const std::function<std::vector<DecisionTrace>()>& traces,
               const std::optional<std::array<int, 2>>& passesKicked);
  [[nodiscard]] const std::vector<MatchEvent>& events() const { return events_; }

 private:
  void observeGoal(const Frame& frame);
  void observePlayMode(const Frame& frame);
  void observeKickedPasses(const Frame& frame,
                           const std::function<std::vector<DecisionTrace>()>& traces,
                           const std::array<int, 2>& kicked);
  void observeTracedPasses(std::span<const DecisionTrace> traces);

  EventKind kind_;
  std::optional<GameState> previous_;
  std::array<int, 2> kicked_{};
  // The previous frame's Pass decisions (and that frame's time), for passes read from traces.
  std::vector<DecisionTrace> passing_;
  double previousTime_s_ = 0.0;
  std::vector<MatchEvent> events_;
};

}  // namespace scorpius::cli
