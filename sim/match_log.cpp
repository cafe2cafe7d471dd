#include "sim/match_log.h"

#include <algorithm>

#include "sim/monitor_view.h"

namespace scorpius::sim {

MatchLog::MatchLog(protocol::SparkMonitorLogWriter writer, MatchLogConfig config)
    : writer_(std::move(writer)),
      encoder_(protocol::MonitorEncoderOptions{config.fullStateInterval_s, 0.005}),
      config_(config) {}

Result<MatchLog> MatchLog::create(const std::filesystem::path& path, MatchLogConfig config) {
  auto w = protocol::SparkMonitorLogWriter::create(path, config.gzip);
  if (!w) return w.error();
  return MatchLog(std::move(w.value()), config);
}

Status MatchLog::record(const SimParams& params, const SimState& state) {
  if (state.cycle % std::max(1, config_.stepCycles) != 0) return Ok{};
  return writer_->write(encoder_.encode(monitorSceneOf(params, state)));
}

}  // namespace scorpius::sim
