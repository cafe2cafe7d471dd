#pragma once
// MatchLog: sparkmonitor.log of an embedded match, written as rcssserver3d's logger writes it
// (simspark-protocols.md section 3.9): one monitor payload per line every `stepCycles` cycles
// (0.2 s, $monitorLoggerStep), a full state first and then every `fullStateInterval_s`.

#include <filesystem>
#include <optional>

#include "protocol/monitor_encoder.h"
#include "protocol/sparkmonitor_log.h"
#include "sim/sim_state.h"

namespace scorpius::sim {

struct MatchLogConfig {
  int stepCycles = 10;
  double fullStateInterval_s = 3.0;
  bool gzip = false;
};

class MatchLog {
 public:
  static Result<MatchLog> create(const std::filesystem::path& path, MatchLogConfig config = {});
  // Call once per cycle after step(); writes when the cycle is due.
  Status record(const SimParams& params, const SimState& state);
  Status close() { return writer_->close(); }
  [[nodiscard]] std::uint64_t linesWritten() const { return writer_->linesWritten(); }

 private:
  MatchLog(protocol::SparkMonitorLogWriter writer, MatchLogConfig config);
  std::optional<protocol::SparkMonitorLogWriter> writer_;
  protocol::MonitorEncoder encoder_;
  MatchLogConfig config_;
};

}  // namespace scorpius::sim
