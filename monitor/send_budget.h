#pragma once
// SendBudget: a sender's datagram rate limit that takes or refuses a whole group of datagrams at
// once (one player's RoboViz frame: its shapes and the swap). Dropping single datagrams would
// tear a frame, or lose its swap so that RoboViz never shows it; a whole frame dropped only
// leaves the previous one up. A token bucket over caller-given times (seconds on any monotonic
// clock), so tests decide time and the budget is deterministic.

#include <cstddef>

namespace scorpius::cli {

class SendBudget {
 public:
  // perSecond 0: no limit. burst: the most datagrams sent back to back after a pause.
  SendBudget(double perSecond, double burst);
  // True, and the datagrams charged, when `datagrams` more may go out at now_s. A group larger
  // than the burst goes out when the bucket is full and its excess is paid back before the next
  // one, so the long-run rate holds for any group size.
  bool admit(std::size_t datagrams, double now_s);
  [[nodiscard]] double perSecond() const { return rate_; }

 private:
  double rate_;
  double burst_;
  double tokens_;
  double last_s_ = 0;
  bool started_ = false;
};

}  // namespace scorpius::cli
