// `scorpius team`: one team (1..11 players, one process) against any server over TCP: a stock
// rcssserver3d 0.7.x with the sphere scene, or `scorpius serve`. Traces go to a monitor over
// UDP (--traces-port), to a file (--traces) and as RoboViz drawings (--roboviz).

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "agent/team/team.h"
#include "monitor/commands.h"
#include "monitor/handshake_port.h"
#include "monitor/render_cli_options.h"
#include "monitor/stop_signals.h"
#include "monitor/tcp_agent_port.h"
#include "monitor/team_outputs.h"
#include "monitor/team_spec.h"
#include "sim/server_profile.h"

namespace scorpius::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct TeamArgs {
  std::string host = "127.0.0.1";
  int port = 3100;
  std::string team = "scorpius";
  std::string name;
  int players = 11;
  int unum = 0;
  int tracesPort = 0;
  std::string tracesHost = "127.0.0.1";
  std::string traces;
  std::string roboviz;
  double robovizRate = kDefaultRoboVizSendRate;
  double seconds = 0.0;
  double connectTimeout_s = 5.0;
  double silence_s = 10.0;
  std::string assets;
  std::string scene;
  std::string profile;
};

std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

Result<TeamOutputOptions> outputOptions(const TeamArgs& args) {
  TeamOutputOptions o;
  if (args.tracesPort > 0) o.traces = Endpoint{args.tracesHost, args.tracesPort};
  o.traceFile = args.traces;
  if (!args.roboviz.empty()) {
    auto to = parseEndpoint(args.roboviz, "--roboviz");
    if (!to) return to.error();
    o.roboviz = std::move(to).value();
  }
  o.robovizLimit.datagramsPerSecond = args.robovizRate;
  return o;
}

// --profile: the server we join (assets/profiles/*.json). Its body scene, resolved against the
// asset folder and made absolute (a stock rcssserver3d opens the path itself), is the scene
// the agents ask for unless --scene names one.
Result<std::string> sceneFor(const TeamArgs& args, const std::string& assets) {
  if (args.profile.empty()) return args.scene;
  auto profile = sim::loadServerProfile(args.profile);
  if (!profile) return Error{"--profile: " + profile.error().message};
  if (!args.scene.empty()) return args.scene;
  return std::filesystem::absolute(std::filesystem::path(assets) / profile->body.scene).string();
}

Result<std::unique_ptr<agent::Team>> connectTeam(const TeamArgs& args, const std::string& scene) {
  auto config = parseTeamSpec(args.team, args.assets.empty() ? defaultAssetDir() : args.assets);
  if (!config) return Error{"--team: " + config.error().message};
  config->serverProfile = args.profile;  // the kick, drive and catch of the server joined
  if (!args.name.empty()) config->name = args.name;
  config->pollTimeout = std::chrono::milliseconds(2);  // a percept is there or 20 ms away
  const Endpoint server{args.host, args.port};
  const std::size_t count = args.unum > 0 ? 1 : static_cast<std::size_t>(args.players);
  auto ports = connectAgentPorts(server, count, millis(args.connectTimeout_s));
  if (!ports) return ports.error();
  if (args.unum > 0 || !scene.empty()) {
    for (auto& p : *ports) {
      p = std::make_unique<HandshakePort>(std::move(p), HandshakeRewrite{scene, args.unum});
    }
  }
  return agent::Team::create(std::move(config).value(), std::move(ports).value());
}

struct Progress {
  std::int64_t percepts = 0;
  Clock::time_point at = Clock::now();
};

std::int64_t perceptsOf(const agent::Team& team) {
  std::int64_t n = 0;
  for (std::size_t i = 0; i < team.size(); ++i) n += team.worldOf(i).cycle;
  return n;
}

// Each player's trace goes out once, in the cycle it was decided.
Status publishNew(const agent::Team& team, std::vector<Cycle>& published, TeamOutputs& out) {
  const auto traces = team.traces();
  for (std::size_t i = 0; i < traces.size(); ++i) {
    if (traces[i].player.unum == 0 || traces[i].cycle == published[i]) continue;
    published[i] = traces[i].cycle;
    if (Status s = out.publish(traces.subspan(i, 1), traces[i].cycle); !s) return s;
  }
  return Ok{};
}

void printSummary(const TeamArgs& args, const agent::Team& team, const TeamOutputs& out) {
  const agent::WorldModel& w = team.worldOf(0);
  std::cout << "scorpius team: " << team.config().name << ", " << team.size() << " player"
            << (team.size() == 1 ? "" : "s") << " on " << args.host << ":" << args.port << ", side "
            << sideName(team.side()) << ": " << team.decisions() << " decisions, score "
            << w.scoreOwn << ":" << w.scoreTheirs << " at " << w.gameTime_s << " s of game time\n"
            << out.summary();
}

// Plays until --seconds, GameOver, a signal, or the server going away (an error unless the
// game was over).
int playTeam(const TeamArgs& args, agent::Team& team, TeamOutputs& out) {
  StopSignals signals;
  std::vector<Cycle> published(team.size(), -1);
  Progress progress;
  while (!signals.requested()) {
    const Status stepped = team.step();
    const agent::WorldModel& w = team.worldOf(0);
    const bool over = w.playMode == PlayMode::GameOver;
    if (!stepped) {
      if (over) break;
      std::cerr << "scorpius team: " << stepped.error().message << "\n";
      return 1;
    }
    if (Status s = publishNew(team, published, out); !s) {
      std::cerr << "scorpius team: " << s.error().message << "\n";
      return 1;
    }
    if (over || (args.seconds > 0 && team.ready() && w.gameTime_s >= args.seconds)) break;
    const std::int64_t percepts = perceptsOf(team);
    if (percepts != progress.percepts) {
      progress = {percepts, Clock::now()};
    } else if (Clock::now() - progress.at > millis(args.silence_s)) {
      std::cerr << "scorpius team: " << args.host << ":" << args.port << ": no percept for "
                << args.silence_s << " s: the server stopped answering\n";
      return 1;
    }
  }
  return 0;
}

int runTeam(const TeamArgs& args) {
  if (args.unum > 11) {
    std::cerr << "scorpius team: --unum " << args.unum << ": must be 1..11\n";
    return 2;
  }
  auto outputs = outputOptions(args);
  auto out = outputs ? TeamOutputs::open(*outputs) : Result<TeamOutputs>(outputs.error());
  if (!out) {
    std::cerr << "scorpius team: " << out.error().message << "\n";
    return 2;
  }
  auto scene = sceneFor(args, args.assets.empty() ? defaultAssetDir() : args.assets);
  if (!scene) {
    std::cerr << "scorpius team: " << scene.error().message << "\n";
    return 2;
  }
  auto team = connectTeam(args, *scene);
  if (!team) {
    std::cerr << "scorpius team: " << team.error().message << "\n";
    return 1;
  }
  const int code = playTeam(args, **team, *out);
  if (Status s = out->close(); !s) {
    std::cerr << "scorpius team: " << s.error().message << "\n";
    return 1;
  }
  printSummary(args, **team, *out);
  return code;
}

}  // namespace

void addTeamCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<TeamArgs>();
  CLI::App* cmd = app.add_subcommand(
      "team", "Play one team (1..11 players) against a server over TCP (rcssserver3d or serve)");
  cmd->add_option("--host", args->host, "Server address")->capture_default_str();
  cmd->add_option("--port", args->port, "Server agent port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--team", args->team,
                  "scorpius | baseline, with parts off: scorpius:-strategy,-passtype,-dribble,"
                  "-marking,-say")
      ->capture_default_str();
  cmd->add_option("--name", args->name, "Team name on the server (default: from --team)");
  cmd->add_option("--players", args->players, "How many players, numbered 1..N")
      ->check(CLI::Range(1, 11))
      ->capture_default_str();
  cmd->add_option("--unum", args->unum, "Play only the player with this number")
      ->check(CLI::Range(1, 11))
      ->excludes(cmd->get_option("--players"));
  cmd->add_option("--traces-port", args->tracesPort,
                  "Send each decision trace over UDP to a monitor's --traces-port")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--traces-host", args->tracesHost, "The monitor's IPv4 address for traces")
      ->capture_default_str();
  cmd->add_option("--traces", args->traces,
                  "Write the decision traces here (every 10 cycles), for replay --traces");
  cmd->add_option("--roboviz", args->roboviz,
                  "Send the overlays in the RoboViz drawing protocol to HOST:PORT (32769)");
  cmd->add_option("--roboviz-rate", args->robovizRate,
                  "Most RoboViz datagrams sent per second; whole player frames over it are "
                  "dropped and counted (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seconds", args->seconds, "Stop after this much game time (0: play on)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--connect-timeout", args->connectTimeout_s, "Seconds to wait for a connect")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--silence", args->silence_s, "Give up after this many seconds without a percept")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--scene", args->scene,
                  "Body scene to ask for; a stock rcssserver3d needs the absolute path of "
                  "assets/scenes/sphere-agent.rsg (default: the embedded server's sphere)");
  cmd->add_option("--profile", args->profile,
                  "Server profile JSON of the server joined (assets/profiles/); its body scene "
                  "is the default --scene");
  cmd->add_option("--assets", args->assets, "Asset folder (params/, formations/, fuzzy/)");
  cmd->callback([args, &exit] { exit.value = runTeam(*args); });
}

}  // namespace scorpius::cli
