#include "monitor/connected_match.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <nlohmann/json.hpp>

#include "monitor/tcp_agent_port.h"

namespace scorpius::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kPlayers = 11;
// Per player and step(): short, because a percept is either there or a cycle away.
constexpr std::chrono::milliseconds kPollTimeout{1};
constexpr const char* kStrategyNames[4] = {"Danger", "Careful", "Attack", "GoodToGoal"};

// The same count as MatchStats: every evaluated strategy of every player, once per cycle.
void countStrategies(std::span<const DecisionTrace> traces, TeamStats& team) {
  for (const DecisionTrace& t : traces) {
    if (t.strategy.evaluated && t.strategy.chosen >= 0 && t.strategy.chosen < 4) {
      ++team.strategyDecisions[static_cast<std::size_t>(t.strategy.chosen)];
    }
  }
}

std::vector<std::unique_ptr<protocol::AgentPort>> unconnectedPorts(
    const Endpoint& server, std::vector<TcpAgentPort*>& raw) {
  std::vector<std::unique_ptr<protocol::AgentPort>> ports;
  for (std::size_t i = 0; i < kPlayers; ++i) {
    auto port = std::make_unique<TcpAgentPort>(server);
    raw.push_back(port.get());
    ports.push_back(std::move(port));
  }
  return ports;
}

nlohmann::json teamJson(const TeamStats& t, const agent::Team& team) {
  std::uint64_t decisions = 0;
  for (auto n : t.strategyDecisions) decisions += n;
  nlohmann::json strategy = nlohmann::json::object();
  for (std::size_t i = 0; i < 4; ++i) {
    strategy[kStrategyNames[i]] = decisions == 0 ? 0.0
                                                 : static_cast<double>(t.strategyDecisions[i]) /
                                                       static_cast<double>(decisions);
  }
  return {{"name", t.name},
          {"kind", std::string(agent::teamKindName(team.config().kind))},
          {"goals", t.goals},
          {"strategy_share", strategy}};
}

}  // namespace

Result<std::unique_ptr<ConnectedMatch>> ConnectedMatch::create(const MatchConfig& config,
                                                               const ConnectOptions& options) {
  if (config.seconds <= 0.0) return Error{"--seconds must be positive"};
  if (!config.logPath.empty()) {
    return Error{"--log: with --connect the server writes the log (scorpius serve --log FILE)"};
  }
  std::unique_ptr<ConnectedMatch> m(new ConnectedMatch(config, options));
  TeamOutputOptions out;
  out.traceFile = config.tracePath;
  out.roboviz = config.roboviz;
  out.robovizLimit = config.robovizLimit;
  out.fileEveryCycles = config.traceEveryCycles;
  auto outputs = TeamOutputs::open(out);
  if (!outputs) return outputs.error();
  m->outputs_.emplace(std::move(outputs).value());

  agent::TeamConfig left = config.left, right = config.right;
  left.hint = Side::Left;  // the first team to init gets the left side
  right.hint = Side::Right;
  left.pollTimeout = right.pollTimeout = kPollTimeout;
  std::vector<TcpAgentPort*> raw;
  // The teams are created first (assets loaded, scene messages queued), so the server sees
  // the 22 sockets connect and speak within milliseconds, well inside its sync timeout.
  auto l = agent::Team::create(left, unconnectedPorts(options.server, raw));
  if (!l) return Error{"left team: " + l.error().message};
  m->left_ = std::move(l).value();
  auto r = agent::Team::create(right, unconnectedPorts(options.server, raw));
  if (!r) return Error{"right team: " + r.error().message};
  m->right_ = std::move(r).value();
  m->leftStats_.name = left.name;
  m->rightStats_.name = right.name;
  if (Status s = m->connectAll(raw); !s) return s.error();
  return m;
}

// Every socket connects before any sends: otherwise a fast server could run a cycle with only
// the first few agents and number the rest differently from the embedded match.
Status ConnectedMatch::connectAll(std::vector<TcpAgentPort*>& ports) {
  for (std::size_t i = 0; i < ports.size(); ++i) {
    if (Status s = ports[i]->open(options_.connectTimeout); !s) {
      return Error{"agent " + std::to_string(i + 1) + " of " + std::to_string(ports.size()) + ": " +
                   s.error().message};
    }
  }
  for (TcpAgentPort* p : ports) {
    if (Status s = p->flushQueued(); !s) return s;
  }
  ports_ = ports;
  return Ok{};
}

std::size_t ConnectedMatch::waitingPlayers() const {
  return static_cast<std::size_t>(std::count_if(
      ports_.begin(), ports_.end(), [](const TcpAgentPort* p) { return !p->allowanceUsed(); }));
}

// Every player gets exactly one more perceptor message, as in one embedded cycle. The gate
// (TcpAgentPort::allowMessages) holds back the next cycle's message of a player whose server
// cycle has already moved on, so every trace counted in record() is of the same cycle.
Status ConnectedMatch::step() {
  if (finished_) return Ok{};
  for (TcpAgentPort* p : ports_) p->allowMessages(1);
  auto lastProgress = Clock::now();
  std::size_t waiting = waitingPlayers();
  while (waiting > 0) {
    if (Status s = left_->step(); !s) return s;
    if (Status s = right_->step(); !s) return s;
    const std::size_t now = waitingPlayers();
    if (now != waiting) {
      waiting = now;
      lastProgress = Clock::now();
    } else if (Clock::now() - lastProgress > options_.silence) {
      return Error{options_.server.str() + ": no percept for " +
                   std::to_string(options_.silence.count() / 1000) +
                   " s: the server stopped answering"};
    }
  }
  return record();
}

// Decisions on a percept count when the embedded match would have made them: while the game
// time that percept reports is below --seconds (EmbeddedMatch::finished's rule).
Status ConnectedMatch::record() {
  const agent::WorldModel& w = left_->worldOf(0);
  const double cycle_s = config_.params.world.cycle_s;
  gameCycles_ = std::llround(w.gameTime_s / cycle_s);
  cycles_ = static_cast<std::uint64_t>(w.cycle);
  leftStats_.goals = w.scoreOwn;
  rightStats_.goals = w.scoreTheirs;
  finished_ = w.playMode == PlayMode::GameOver || gameTime_s() >= config_.seconds;
  if (finished_) return Ok{};
  countStrategies(left_->traces(), leftStats_);
  countStrategies(right_->traces(), rightStats_);
  // The trace file pairs log record C with the decisions that drive server cycle C, as the
  // embedded match does: those were taken on the percept of cycle C - 1 (w.cycle).
  if (Status s = outputs_->publish(left_->traces(), w.cycle + 1); !s) return s;
  return outputs_->publish(right_->traces(), w.cycle + 1);
}

double ConnectedMatch::gameTime_s() const {
  return static_cast<double>(gameCycles_) * config_.params.world.cycle_s;
}

const TeamStats& ConnectedMatch::stats(Side side) const {
  return side == Side::Right ? rightStats_ : leftStats_;
}

const agent::Team& ConnectedMatch::team(Side side) const {
  return side == Side::Right ? *right_ : *left_;
}

Status ConnectedMatch::close() {
  return outputs_->close();
}

void printConnectedSummary(const ConnectedMatch& match, std::uint64_t seed, std::ostream& out) {
  out << "scorpius match: " << match.stats(Side::Left).name << " " << match.stats(Side::Left).goals
      << ":" << match.stats(Side::Right).goals << " " << match.stats(Side::Right).name << " after "
      << match.gameTime_s() << " s of game time (seed " << seed << ", over TCP to "
      << match.server().str() << ")\n";
  out << match.outputs().summary();
}

std::string connectedResultJson(const ConnectedMatch& match, std::uint64_t seed) {
  const nlohmann::json j = {
      {"seed", seed},
      {"game_time_s", match.gameTime_s()},
      {"cycles", match.cycles()},
      {"server", match.server().str()},
      {"left", teamJson(match.stats(Side::Left), match.team(Side::Left))},
      {"right", teamJson(match.stats(Side::Right), match.team(Side::Right))},
  };
  return j.dump(2) + "\n";
}

}  // namespace scorpius::cli
