#include "monitor/embedded_match.h"

#include "sim/monitor_view.h"

namespace scorpius::cli {
namespace {

std::vector<std::unique_ptr<protocol::AgentPort>> connectPlayers(sim::MatchServer& server) {
  std::vector<std::unique_ptr<protocol::AgentPort>> ports;
  ports.reserve(11);
  for (int i = 0; i < 11; ++i) ports.push_back(server.connectInProcess());
  return ports;
}

}  // namespace

EmbeddedMatch::EmbeddedMatch(const MatchConfig& config)
    : config_(config), server_(std::make_unique<sim::MatchServer>(config.params, config.seed)) {}

Result<std::unique_ptr<EmbeddedMatch>> EmbeddedMatch::create(const MatchConfig& config) {
  agent::TeamEngineCache engines;  // both teams share one load when they play from one folder
  return create(config, engines);
}

Result<std::unique_ptr<EmbeddedMatch>> EmbeddedMatch::create(const MatchConfig& config,
                                                             agent::TeamEngineCache& engines) {
  if (config.seconds <= 0.0) return Error{"--seconds must be positive"};
  std::unique_ptr<EmbeddedMatch> m(new EmbeddedMatch(config));
  agent::TeamConfig left = config.left;
  agent::TeamConfig right = config.right;
  left.hint = Side::Left;  // the first team to init gets the left side, as on the real server
  right.hint = Side::Right;
  auto leftEngines = engines.forDir(left.assetDir);
  if (!leftEngines) return Error{"left team: " + leftEngines.error().message};
  auto l = agent::Team::create(left, connectPlayers(*m->server_), *leftEngines.value());
  if (!l) return Error{"left team: " + l.error().message};
  m->left_ = std::move(l).value();
  auto rightEngines = engines.forDir(right.assetDir);
  if (!rightEngines) return Error{"right team: " + rightEngines.error().message};
  auto r = agent::Team::create(right, connectPlayers(*m->server_), *rightEngines.value());
  if (!r) return Error{"right team: " + r.error().message};
  m->right_ = std::move(r).value();
  m->stats_.team(Side::Left).name = left.name;
  m->stats_.team(Side::Right).name = right.name;
  if (!config.logPath.empty()) {
    auto log = sim::MatchLog::create(config.logPath);
    if (!log) return log.error();
    m->log_.emplace(std::move(log).value());
  }
  if (!config.tracePath.empty()) {
    auto traces = protocol::TraceFileWriter::open(config.tracePath);
    if (!traces) return traces.error();
    m->traceFile_.emplace(std::move(traces).value());
  }
  if (config.roboviz) {
    auto emitter = RoboVizEmitter::open(*config.roboviz, config.robovizLimit);
    if (!emitter) return emitter.error();
    m->roboviz_.emplace(std::move(emitter).value());
  }
  return m;
}

Status EmbeddedMatch::recordTraces() {
  if (!traceFile_ || state().cycle % config_.traceEveryCycles != 0) return Ok{};
  for (Side side : {Side::Left, Side::Right}) {
    for (const DecisionTrace& t : traces(side)) {
      if (Status s = traceFile_->write(t); !s) return s;
    }
  }
  return Ok{};
}

double EmbeddedMatch::gameTime_s() const {
  return sim::gameTime_s(params(), state());
}

bool EmbeddedMatch::finished() const {
  return state().referee.playMode == PlayMode::GameOver || gameTime_s() >= config_.seconds;
}

Status EmbeddedMatch::step() {
  if (Status s = left_->step(); !s) return s;
  if (Status s = right_->step(); !s) return s;
  const sim::StepEvents& events = server_->runCycle();
  stats_.record(state(), events, left_->traces(), right_->traces());
  if (Status s = recordTraces(); !s) return s;
  if (roboviz_) {
    roboviz_->emit(left_->traces());
    roboviz_->emit(right_->traces());
  }
  if (log_) return log_->record(params(), state());
  return Ok{};
}

Status EmbeddedMatch::closeLog() {
  if (traceFile_) {
    Status s = traceFile_->flush();
    traceFile_.reset();
    if (!s) return s;
  }
  if (!log_) return Ok{};
  Status s = log_->close();
  log_.reset();
  return s;
}

std::span<const DecisionTrace> EmbeddedMatch::traces(Side side) const {
  return team(side).traces();
}

const agent::Team& EmbeddedMatch::team(Side side) const {
  return side == Side::Right ? *right_ : *left_;
}

std::string_view EmbeddedMatch::monitorPayload() {
  return encoder_.encode(sim::monitorSceneOf(params(), state()));
}

SourceItem EmbeddedMatchSource::next() {
  if (started_) {
    if (match_.finished()) return {SourceItem::Kind::End, {}, {}, false};
    if (Status s = match_.step(); !s) return {SourceItem::Kind::End, {}, s.error().message, false};
  }
  started_ = true;
  return {SourceItem::Kind::Payload, match_.monitorPayload(), {}, false};
}

std::string EmbeddedMatchSource::where() const {
  return "embedded match cycle " + std::to_string(match_.state().cycle);
}

}  // namespace scorpius::cli
