#pragma once
// TraceReceiver: decision traces over UDP (one datagram per agent per cycle, the
// protocol/trace_codec.h format), non-blocking, poll() style. TraceTimeline aligns received
// or file-read traces to frames by sim time.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "monitor/roboviz_receiver.h"
#include "soccer/decision_trace.h"

namespace scorpius::cli {

inline constexpr int kDefaultTracePort = 32770;

struct TraceCounters {
  std::uint64_t datagrams = 0;
  std::uint64_t decoded = 0;
  std::uint64_t dropped = 0;  // did not decode (wrong magic, version, truncated ...)
  std::uint64_t trimmed = 0;  // decoded, but the sender had trimmed details to fit
  std::uint64_t suppressedLogLines = 0;
};

class TraceReceiver {
 public:
  // options.port: the traces port (the CLI's --traces-port); 0 picks a free one.
  static Result<TraceReceiver> open(const UdpReceiverOptions& options);
  // Decoded traces waiting now, in arrival order (at most the per-poll limit of datagrams).
  Result<std::vector<DecisionTrace>> poll();
  // One datagram through the same path without a socket; appends to `out` when it decodes.
  void feed(std::span<const std::uint8_t> datagram, std::vector<DecisionTrace>& out);
  [[nodiscard]] const TraceCounters& counters() const { return counters_; }
  std::vector<std::string> takeLog();
  [[nodiscard]] int port() const { return socket_.port(); }

 private:
  TraceReceiver(UdpSocket socket, UdpReceiverOptions options)
      : socket_(std::move(socket)), options_(std::move(options)) {}

  UdpSocket socket_;
  UdpReceiverOptions options_;
  TraceCounters counters_;
  std::vector<std::string> log_;
  std::size_t loggedThisPoll_ = 0;
};

// Per player, the traces in time order; at(t) gives each player's latest trace with
// time_s <= t (and no older than maxAge_s), left team first, by unum: the overlays' input for
// the frame at time t. The same for live traces and for a trace file in replay.
class TraceTimeline {
 public:
  explicit TraceTimeline(double maxAge_s = 0.5) : maxAge_s_(maxAge_s) {}
  void add(DecisionTrace trace);
  [[nodiscard]] std::vector<DecisionTrace> at(double time_s) const;
  // The same traces in place: valid until the next add() or forgetBefore().
  [[nodiscard]] std::vector<const DecisionTrace*> latestAt(double time_s) const;
  // Drops traces older than time_s - keep_s (a live monitor keeps memory bounded).
  void forgetBefore(double time_s);
  [[nodiscard]] std::size_t size() const;

 private:
  double maxAge_s_;
  std::map<int, std::vector<DecisionTrace>> byPlayer_;  // key: side * 256 + unum
};

}  // namespace scorpius::cli
