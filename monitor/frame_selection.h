#pragma once
// Which frames a replay or live run renders: every Nth, a time range, or only at events
// (goals, play-mode changes). The same selection serves replay, monitor and match.

#include <cstdint>
#include <optional>
#include <string>

#include "soccer/frame.h"

namespace scorpius::cli {

struct FrameSelection {
  std::uint64_t every = 1;       // keep every Nth candidate frame (1 = all)
  std::optional<double> from_s;  // game time range, inclusive
  std::optional<double> to_s;
  bool eventsOnly = false;                 // only frames where the score or the play mode changed
  std::optional<std::uint64_t> maxFrames;  // stop after this many rendered frames
};

// Why a frame was kept, for the index and the log line.
enum class SelectReason { Skipped, Regular, Goal, PlayModeChange, First };

class FrameSelector {
 public:
  explicit FrameSelector(FrameSelection selection) : selection_(selection) {}
  SelectReason consider(const Frame& frame);
  // True once the time range has been left or maxFrames reached: the source may stop.
  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] std::uint64_t selectedCount() const { return selected_; }

 private:
  SelectReason classify(const Frame& frame) const;

  FrameSelection selection_;
  std::optional<GameState> previous_;
  std::uint64_t candidates_ = 0;
  std::uint64_t selected_ = 0;
  bool done_ = false;
};

std::string_view selectReasonName(SelectReason r);

}  // namespace scorpius::cli
