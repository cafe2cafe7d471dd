// `scorpius match`: the main job. An embedded match, both teams in-process, rendered to PNG
// frames (every K cycles) with the sparkmonitor log and a result summary.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/connected_match.h"
#include "monitor/embedded_match.h"
#include "monitor/match_report.h"
#include "monitor/overlay_setup.h"
#include "monitor/progress_bar.h"
#include "monitor/render_cli_options.h"
#include "monitor/run_report.h"
#include "monitor/sim_setup.h"
#include "monitor/stop_signals.h"
#include "monitor/video_writer.h"
#include "render/png_writer.h"

namespace scorpius::cli {
namespace {

struct MatchArgs {
  double seconds = 600.0;
  std::uint64_t seed = 1;
  std::string left = "scorpius";
  std::string right = "baseline";
  std::string profile;
  std::string log;
  std::string resultJson;
  std::string traces;
  std::string connect;  // HOST:PORT of a running server; empty: the embedded match
  std::string roboviz;  // HOST:PORT to send our agents' overlays to (RoboViz protocol)
  double robovizRate = kDefaultRoboVizSendRate;  // datagrams per second; 0: no limit
  bool noRender = false;
  RenderCliArgs render;
  OverlayCliArgs overlays;
  VideoCliArgs video;
};

Result<MatchConfig> matchConfig(const MatchArgs& args) {
  auto config = embeddedMatchConfig({.profile = args.profile,
                                     .seed = args.seed,
                                     .seconds = args.seconds,
                                     .left = args.left,
                                     .right = args.right,
                                     .assetDir = args.render.assetDir});
  if (!config) return config.error();
  MatchConfig c = std::move(config).value();
  c.logPath = args.log;
  c.tracePath = args.traces;
  if (!args.roboviz.empty()) {
    auto to = parseEndpoint(args.roboviz, "--roboviz");
    if (!to) return to.error();
    c.roboviz = std::move(to).value();
  }
  c.robovizLimit.datagramsPerSecond = args.robovizRate;
  if (!args.connect.empty()) return c;  // the server writes the log
  // Without frames, a trace file or RoboViz nothing reads the traces' ball paths.
  if (args.noRender && c.tracePath.empty() && !c.roboviz) {
    c.left.ballPathsInTraces = c.right.ballPathsInTraces = false;
  }
  if (c.logPath.empty() && !args.render.out.empty()) {
    c.logPath = (std::filesystem::path(args.render.out) / "sparkmonitor.log").string();
  }
  return c;
}

std::string scoreLine(const EmbeddedMatch& m) {
  const auto& ref = m.state().referee;
  return "t=" + std::to_string(static_cast<int>(m.gameTime_s())) + " s  " +
         std::to_string(ref.scoreLeft) + ":" + std::to_string(ref.scoreRight);
}

Status playWithoutRendering(EmbeddedMatch& match, StopSignals& signals, ProgressBar& bar,
                            double seconds) {
  while (!match.finished() && !signals.requested()) {
    if (Status s = match.step(); !s) return s;
    bar.update(match.gameTime_s(), seconds, scoreLine(match));
  }
  return Ok{};
}

int finishMatch(EmbeddedMatch& match, const MatchArgs& args) {
  if (Status s = match.closeLog(); !s) {
    std::cerr << "scorpius match: " << s.error().message << "\n";
    return 1;
  }
  printMatchSummary(match, args.seed, std::cout);
  if (match.roboviz() != nullptr) std::cout << roboVizSummary(*match.roboviz());
  if (!args.resultJson.empty()) {
    const std::string json = matchResultJson(match, args.seed);
    const std::vector<std::uint8_t> bytes(json.begin(), json.end());
    if (Status s = render::writeFileAtomically(args.resultJson, bytes); !s) {
      std::cerr << "scorpius match: " << s.error().message << "\n";
      return 1;
    }
  }
  return 0;
}

// --connect: both teams over TCP to a running server; nothing is rendered here (the server's
// monitor port shows the match to `scorpius monitor`).
int runConnectedMatch(const MatchArgs& args) {
  if (!args.render.out.empty()) {
    std::cerr << "scorpius match: --out: with --connect, watch with scorpius monitor on the "
                 "server's monitor port\n";
    return 2;
  }
  auto server = parseEndpoint(args.connect, "--connect");
  auto config = server ? matchConfig(args) : Result<MatchConfig>(server.error());
  if (!config) {
    std::cerr << "scorpius match: " << config.error().message << "\n";
    return 2;
  }
  ConnectOptions options;
  options.server = *server;
  auto match = ConnectedMatch::create(*config, options);
  if (!match) {
    std::cerr << "scorpius match: " << match.error().message << "\n";
    return 1;
  }
  StopSignals signals;
  ProgressBar bar(std::cerr, stderrIsTerminal());
  ConnectedMatch& m = **match;
  while (!m.finished() && !signals.requested()) {
    if (Status s = m.step(); !s) {
      bar.finish();
      std::cerr << "scorpius match: " << s.error().message << "\n";
      return 1;
    }
    bar.update(m.gameTime_s(), args.seconds, "t=" + std::to_string(int(m.gameTime_s())) + " s");
  }
  bar.finish();
  if (Status s = m.close(); !s) {
    std::cerr << "scorpius match: " << s.error().message << "\n";
    return 1;
  }
  printConnectedSummary(m, args.seed, std::cout);
  if (args.resultJson.empty()) return 0;
  const std::string json = connectedResultJson(m, args.seed);
  const std::vector<std::uint8_t> bytes(json.begin(), json.end());
  if (Status s = render::writeFileAtomically(args.resultJson, bytes); !s) {
    std::cerr << "scorpius match: " << s.error().message << "\n";
    return 1;
  }
  return 0;
}

int runMatch(const MatchArgs& args) {
  if (!args.connect.empty()) return runConnectedMatch(args);
  if (!args.noRender && args.render.out.empty()) {
    std::cerr << "scorpius match: --out DIR is required unless --no-render is given\n";
    return 2;
  }
  if (!args.noRender && !videoPossible(args.video, "match", std::cerr)) return 1;
  Result<RenderRunOptions> options = RenderRunOptions{};
  if (!args.noRender) options = toRunOptions(args.render);
  if (!options) {
    std::cerr << "scorpius match: " << options.error().message << "\n";
    return 2;
  }
  auto config = matchConfig(args);
  if (!config) {
    std::cerr << "scorpius match: " << config.error().message << "\n";
    return 2;
  }
  if (!args.render.out.empty()) std::filesystem::create_directories(args.render.out);
  auto match = EmbeddedMatch::create(*config);
  if (!match) {
    std::cerr << "scorpius match: " << match.error().message << "\n";
    return 1;
  }
  StopSignals signals;
  ProgressBar bar(std::cerr, stderrIsTerminal());
  if (args.noRender) {
    if (Status s = playWithoutRendering(**match, signals, bar, args.seconds); !s) {
      bar.finish();
      std::cerr << "scorpius match: " << s.error().message << "\n";
      return 1;
    }
    bar.finish();
    return finishMatch(**match, args);
  }
  auto overlaySetup = toOverlaySetup(args.overlays, options->render.width, options->render.height);
  if (!overlaySetup) {
    std::cerr << "scorpius match: " << overlaySetup.error().message << "\n";
    return 2;
  }
  EmbeddedMatch& m = **match;
  OverlayInputs inputs;
  inputs.traces = [&m](const Frame&) {
    TraceRefs all;
    for (const Side side : {Side::Left, Side::Right}) {
      for (const DecisionTrace& t : m.traces(side)) all.push_back(&t);
    }
    return all;
  };
  const OverlayBuilder overlays = makeOverlayBuilder(std::move(overlaySetup).value(), inputs);
  EmbeddedMatchSource source(m);
  options->stopAtGameOver = true;
  auto stop = [&] {
    bar.update((*match)->gameTime_s(), args.seconds, scoreLine(**match));
    return signals.requested();
  };
  const auto run = renderStream(source, *options, stop, std::cerr, overlays);
  bar.finish();
  const int code = reportRun("match", run, args.render.out, std::cout, std::cerr);
  const int done = finishMatch(**match, args);
  if (code == 0 && done == 0)
    return writeRunVideo(args.video, args.render.out, "match", std::cout, std::cerr);
  return code != 0 ? code : done;
}

}  // namespace

void addMatchCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<MatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "match", "Play an embedded match (both teams in-process) and render it to PNG frames");
  cmd->add_option("--seconds", args->seconds, "Game seconds to play (600 = two halves)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every random draw")->capture_default_str();
  cmd->add_option("--left", args->left,
                  "Left team: scorpius | baseline, with parts off: "
                  "scorpius:-strategy,-passtype,-dribble,-marking,-say")
      ->capture_default_str();
  cmd->add_option("--right", args->right, "Right team: scorpius | baseline")->capture_default_str();
  cmd->add_option("--profile", args->profile, "Server profile JSON (default: embedded)");
  cmd->add_option("--log", args->log, "sparkmonitor.log to write (default: OUT/sparkmonitor.log)");
  cmd->add_option("--traces", args->traces,
                  "Write the decision traces here (every 10 cycles), for replay --traces");
  cmd->add_option("--result-json", args->resultJson, "Write the result summary as JSON here");
  cmd->add_flag("--no-render", args->noRender, "Play without rendering frames");
  cmd->add_option("--connect", args->connect,
                  "Play both teams over TCP against a running server (HOST:PORT, e.g. a "
                  "`scorpius serve --seed N`, which then gives the embedded match of seed N)");
  cmd->add_option("--roboviz", args->roboviz,
                  "Send our agents' overlays in the RoboViz drawing protocol (HOST:PORT, "
                  "RoboViz listens on 32769)");
  cmd->add_option("--roboviz-rate", args->robovizRate,
                  "Most RoboViz datagrams sent per second; whole player frames over it are "
                  "dropped and counted (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  args->render.every = 10;  // 0.2 s of game time per frame, the log recorder's step
  addRenderOptions(*cmd, args->render, false);
  addOverlayOptions(*cmd, args->overlays);
  addVideoOptions(*cmd, args->video);
  cmd->callback([args, &exit] { exit.value = runMatch(*args); });
}

}  // namespace scorpius::cli
