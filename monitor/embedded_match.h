#pragma once
// The embedded match: our server and both teams in one process, no socket. The teams talk to the
// server through in-process AgentPorts in the agent protocol's messages, handed across as their
// wire images (protocol/wire_image.h: exactly what their text would read as), and the match writes
// the same monitor stream (RSG/RDS) a real server writes, so rendering it goes through the same
// decoder as a live server or a log (DESIGN.md section 1).

#include <memory>
#include <optional>
#include <span>
#include <string>

#include "agent/team/team.h"
#include "monitor/match_stats.h"
#include "monitor/payload_source.h"
#include "monitor/roboviz_emitter.h"
#include "monitor/tcp_connection.h"
#include "protocol/monitor_encoder.h"
#include "protocol/trace_codec.h"
#include "sim/match_log.h"
#include "sim/match_server.h"

namespace scorpius::cli {

struct MatchConfig {
  sim::SimParams params;
  std::uint64_t seed = 1;
  agent::TeamConfig left;
  agent::TeamConfig right;
  double seconds = 600.0;     // game time to play; 600 = two halves, the match ends at GameOver
  std::string logPath;        // sparkmonitor.log to write; empty: none
  std::string tracePath;      // decision traces to write (replay --traces); empty: none
  int traceEveryCycles = 10;  // the log recorder's step, so traces line up with log records
  std::optional<Endpoint> roboviz;  // both teams' overlays in the RoboViz protocol, every cycle
  RoboVizSendLimit robovizLimit;    // --roboviz-rate: whole frames over it are dropped, counted
};

class EmbeddedMatch {
 public:
  static Result<std::unique_ptr<EmbeddedMatch>> create(const MatchConfig& config);
  // The same with the teams' fuzzy engines taken from the caller's cache (loaded there on
  // first use), so a caller playing many matches samples the surfaces once per process.
  // Both forms play the same match.
  static Result<std::unique_ptr<EmbeddedMatch>> create(const MatchConfig& config,
                                                       agent::TeamEngineCache& engines);
  // One cycle: both teams decide, the server steps, stats and log record it.
  Status step();
  [[nodiscard]] bool finished() const;
  // Flushes and closes the log and the trace file.
  Status closeLog();

  [[nodiscard]] const sim::SimState& state() const { return server_->state(); }
  [[nodiscard]] const sim::SimParams& params() const { return server_->params(); }
  [[nodiscard]] double gameTime_s() const;
  [[nodiscard]] const MatchStats& stats() const { return stats_; }
  [[nodiscard]] std::span<const DecisionTrace> traces(Side side) const;
  [[nodiscard]] const agent::Team& team(Side side) const;
  // The RoboViz emitter when config.roboviz is set (its counters), else nullptr.
  [[nodiscard]] const RoboVizEmitter* roboviz() const { return roboviz_ ? &*roboviz_ : nullptr; }
  // The monitor message of the current cycle, as the server's monitor port would send it.
  std::string_view monitorPayload();

 private:
  explicit EmbeddedMatch(const MatchConfig& config);

  MatchConfig config_;
  std::unique_ptr<sim::MatchServer> server_;
  std::unique_ptr<agent::Team> left_;
  std::unique_ptr<agent::Team> right_;
  Status recordTraces();

  std::optional<sim::MatchLog> log_;
  std::optional<protocol::TraceFileWriter> traceFile_;
  std::optional<RoboVizEmitter> roboviz_;
  protocol::MonitorEncoder encoder_;
  MatchStats stats_;
};

// The match as a PayloadSource: every next() plays one cycle and returns its monitor message.
class EmbeddedMatchSource final : public PayloadSource {
 public:
  explicit EmbeddedMatchSource(EmbeddedMatch& match) : match_(match) {}
  SourceItem next() override;
  [[nodiscard]] std::string where() const override;

 private:
  EmbeddedMatch& match_;
  bool started_ = false;
};

}  // namespace scorpius::cli
