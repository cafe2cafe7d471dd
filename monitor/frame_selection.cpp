#include "monitor/frame_selection.h"

namespace scorpius::cli {

std::string_view selectReasonName(SelectReason r) {
  switch (r) {
    case SelectReason::Skipped:
      return "skipped";
    case SelectReason::Regular:
      return "regular";
    case SelectReason::Goal:
      return "goal";
    case SelectReason::PlayModeChange:
      return "play_mode";
    case SelectReason::First:
      return "first";
  }
  return "unknown";
}

SelectReason FrameSelector::classify(const Frame& frame) const {
  if (!previous_) return SelectReason::First;
  const GameState& before = *previous_;
  const GameState& now = frame.game;
  if (now.scoreLeft != before.scoreLeft || now.scoreRight != before.scoreRight) {
    return SelectReason::Goal;
  }
  if (now.playMode != before.playMode) return SelectReason::PlayModeChange;
  return SelectReason::Regular;
}

SelectReason FrameSelector::consider(const Frame& frame) {
  if (done_) return SelectReason::Skipped;
  const SelectReason reason = classify(frame);
  previous_ = frame.game;
  const double t = frame.game.time_s;
  if (selection_.to_s && t > *selection_.to_s) {
    done_ = true;
    return SelectReason::Skipped;
  }
  if (selection_.from_s && t < *selection_.from_s) return SelectReason::Skipped;
  if (selection_.eventsOnly && reason != SelectReason::Goal &&
      reason != SelectReason::PlayModeChange) {
    return SelectReason::Skipped;
  }
  const std::uint64_t n = candidates_++;
  if (selection_.every > 1 && n % selection_.every != 0) return SelectReason::Skipped;
  ++selected_;
  if (selection_.maxFrames && selected_ >= *selection_.maxFrames) done_ = true;
  return reason;
}

}  // namespace scorpius::cli
