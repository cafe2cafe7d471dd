#pragma once
// TraceSender: the agent side of the trace channel. One UDP datagram per trace in the
// protocol/trace_codec.h format, to a monitor's --traces-port (TraceReceiver is the other end).
// A monitor that is not there must never stop the team, so a failed send is counted, not fatal.

#include <cstdint>
#include <string>

#include "monitor/roboviz_receiver.h"
#include "monitor/tcp_connection.h"
#include "soccer/decision_trace.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct UdpSendCounters {
  std::uint64_t datagrams = 0;    // sent
  std::uint64_t bytes = 0;        // sent
  std::uint64_t failed = 0;       // sendto refused (buffer full, no route): dropped
  std::uint64_t unencodable = 0;  // did not fit a datagram even trimmed
  std::uint64_t trimmed = 0;      // sent without the details that did not fit
};

// An IPv4 address and a port 1..65535, or an error naming host:port.
Status checkUdpTarget(const Endpoint& to);

class TraceSender {
 public:
  // to.host must be an IPv4 address (the monitor's).
  static Result<TraceSender> open(const Endpoint& to);
  void send(const DecisionTrace& trace);
  [[nodiscard]] const UdpSendCounters& counters() const { return counters_; }
  [[nodiscard]] const Endpoint& target() const { return to_; }
  // The first failure's message, empty when every send went out.
  [[nodiscard]] const std::string& firstError() const { return firstError_; }

 private:
  TraceSender(UdpSocket socket, Endpoint to) : socket_(std::move(socket)), to_(std::move(to)) {}
  UdpSocket socket_;
  Endpoint to_;
  UdpSendCounters counters_;
  std::string firstError_;
};

}  // namespace scorpius::cli
