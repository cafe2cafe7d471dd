#pragma once
// SIGINT/SIGTERM as a polled request instead of an asynchronous handler: the signals are blocked
// for the process (threads started later inherit the mask) and the render loop asks, between
// frames, whether one is pending. So a frame in flight is finished or discarded cleanly and the
// index is written, and no handler touches shared state.

#include <csignal>

namespace scorpius::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // True once SIGINT or SIGTERM has arrived (stays true). Non-blocking.
  bool requested();
  [[nodiscard]] int signalNumber() const { return signal_; }

 private:
  sigset_t set_{};
  sigset_t previous_{};
  int signal_ = 0;
};

}  // namespace scorpius::cli
