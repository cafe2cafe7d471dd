// `scorpius serve`: the embedded sphere-agent server on its own, for outside agents (TCP 3100)
// and outside monitors such as RoboViz, rcssmonitor3d or `scorpius monitor` (TCP 3200).

#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "monitor/commands.h"
#include "monitor/sim_setup.h"
#include "monitor/stop_signals.h"
#include "sim/match_log.h"
#include "sim/match_server.h"
#include "sim/monitor_gateway.h"

namespace scorpius::cli {
namespace {

struct ServeArgs {
  std::string host = "127.0.0.1";
  int agentPort = 3100;
  int monitorPort = 3200;
  std::uint64_t seed = 1;
  std::string profile;
  std::string log;
  double seconds = 0.0;  // server seconds; 0 = until GameOver
  bool fast = false;
  int maxMessageBytes = sim::SimParams{}.maxMessageBytes;
  std::size_t maxNestingDepth = sim::MatchServerConfig{}.maxNestingDepth;
};

int runServe(const ServeArgs& args) {
  auto params = simParamsFor(args.profile);
  if (!params) {
    std::cerr << "scorpius serve: " << params.error().message << "\n";
    return 2;
  }
  params->maxMessageBytes = args.maxMessageBytes;
  sim::MatchServerConfig config;
  config.maxNestingDepth = args.maxNestingDepth;
  sim::MatchServer server(*params, args.seed, config);
  if (Status s = server.listen(args.host, static_cast<std::uint16_t>(args.agentPort)); !s) {
    std::cerr << "scorpius serve: " << s.error().message << "\n";
    return 1;
  }
  sim::MonitorGateway gateway;
  if (Status s = gateway.listen(args.host, static_cast<std::uint16_t>(args.monitorPort)); !s) {
    std::cerr << "scorpius serve: " << s.error().message << "\n";
    return 1;
  }
  std::optional<sim::MatchLog> log;
  if (!args.log.empty()) {
    auto created = sim::MatchLog::create(args.log);
    if (!created) {
      std::cerr << "scorpius serve: " << created.error().message << "\n";
      return 1;
    }
    log.emplace(std::move(created).value());
  }
  std::cout << "scorpius serve: agents on " << args.host << ":" << server.tcpPort()
            << ", monitors on " << args.host << ":" << gateway.port() << ", seed " << args.seed
            << std::endl;
  StopSignals signals;
  auto start = std::chrono::steady_clock::now();
  const auto cycle = std::chrono::duration<double>(params->world.cycle_s);
  std::uint64_t cycles = 0;
  bool started = false;
  while (!signals.requested()) {
    sim::StepEvents events = server.runCycle();
    gateway.update(server.params(), server.mutableState(), events.events);
    if (!started && server.connectedAgents() == 0) {
      // The clock starts with the first agent: until then every idle cycle is undone, so a
      // match against this server is the embedded match of the same seed, cycle for cycle
      // (`match --connect`), and the kick-off wait counts from the agents' arrival.
      server.mutableState() = sim::makeSimState(server.params(), args.seed);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    if (!started) start = std::chrono::steady_clock::now();
    started = true;
    if (log) {
      if (Status s = log->record(server.params(), server.state()); !s) {
        std::cerr << "scorpius serve: " << s.error().message << "\n";
        return 1;
      }
    }
    ++cycles;
    if (server.state().referee.playMode == PlayMode::GameOver) break;
    if (args.seconds > 0 && cycles * params->world.cycle_s >= args.seconds) break;
    // Real time unless --fast: outside agents and monitors expect the server's pace.
    if (!args.fast) std::this_thread::sleep_until(start + cycles * cycle);
  }
  if (log) {
    if (Status s = log->close(); !s) {
      std::cerr << "scorpius serve: " << s.error().message << "\n";
      return 1;
    }
  }
  const auto& ref = server.state().referee;
  std::cout << "scorpius serve: stopped after " << cycles << " cycles; score " << ref.scoreLeft
            << ":" << ref.scoreRight << "\n";
  return 0;
}

}  // namespace

void addServeCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<ServeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "serve",
      "Run the embedded sphere-agent server for outside agents (3100) and monitors (3200)");
  cmd->add_option("--bind,--host", args->host,
                  "IPv4 address to bind both ports to (loopback unless told otherwise)")
      ->capture_default_str();
  cmd->add_option("--max-message-bytes", args->maxMessageBytes,
                  "Largest agent message; a longer one disconnects the agent")
      ->check(CLI::Range(64, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--max-depth", args->maxNestingDepth,
                  "Deepest S-expression nesting in an agent message")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  cmd->add_option("--agent-port", args->agentPort, "Agent port")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--monitor-port", args->monitorPort, "Monitor port")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every random draw")->capture_default_str();
  cmd->add_option("--profile", args->profile, "Server profile JSON (default: embedded)");
  cmd->add_option("--log", args->log, "Write a sparkmonitor.log here");
  cmd->add_option("--seconds", args->seconds, "Stop after this many server seconds")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--fast", args->fast, "Do not pace cycles to real time");
  cmd->callback([args, &exit] { exit.value = runServe(*args); });
}

}  // namespace scorpius::cli
