#pragma once
// Where a team's decision traces go when it plays against a server over the network: UDP
// datagrams to a monitor's --traces-port, a trace file (for `replay LOG --traces FILE`), and
// RoboViz drawings. Shared by `scorpius team` and `scorpius match --connect`.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "monitor/roboviz_emitter.h"
#include "monitor/tcp_connection.h"
#include "monitor/trace_sender.h"
#include "protocol/trace_codec.h"
#include "soccer/decision_trace.h"

namespace scorpius::cli {

struct TeamOutputOptions {
  std::optional<Endpoint> traces;   // UDP trace datagrams, every cycle
  std::string traceFile;            // empty: none
  std::optional<Endpoint> roboviz;  // RoboViz drawings, every cycle
  RoboVizSendLimit robovizLimit;    // whole frames over it are dropped and counted
  int fileEveryCycles = 10;         // the sparkmonitor log's step, so traces line up with it
};

class TeamOutputs {
 public:
  static Result<TeamOutputs> open(const TeamOutputOptions& options);
  // Called once per cycle with that cycle's traces; `cycle` decides whether the file gets them.
  Status publish(std::span<const DecisionTrace> traces, std::int64_t cycle);
  Status close();
  // One line per output: what went where and what was dropped.
  [[nodiscard]] std::string summary() const;

 private:
  TeamOutputOptions options_;
  std::optional<TraceSender> traces_;
  std::optional<protocol::TraceFileWriter> file_;
  std::optional<RoboVizEmitter> roboviz_;
  std::uint64_t fileRecords_ = 0;
};

}  // namespace scorpius::cli
