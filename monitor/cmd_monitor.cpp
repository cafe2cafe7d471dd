// `scorpius monitor --host H --port 3200 --out DIR`: a monitor client of a running rcssserver3d
// (or `scorpius serve`) that renders frames as they arrive and reconnects when the server goes
// away. `--send` passes monitor commands, so scripted runs need no GUI.

#include <iostream>
#include <memory>
#include <optional>

#include "monitor/commands.h"
#include "monitor/live_source.h"
#include "monitor/overlay_setup.h"
#include "monitor/render_cli_options.h"
#include "monitor/roboviz_receiver.h"
#include "monitor/run_report.h"
#include "monitor/stop_signals.h"
#include "monitor/trace_receiver.h"

namespace scorpius::cli {
namespace {

struct MonitorArgs {
  std::string host = "127.0.0.1";
  int port = 3200;
  double reconnect_s = 30.0;
  double silence_s = 10.0;
  std::vector<std::string> commands;
  int tracesPort = 0;   // 0: no trace receiver
  int robovizPort = 0;  // 0: no RoboViz receiver
  double robovizRate = kDefaultMaxDatagramsPerSecond;
  std::size_t maxMessageBytes = protocol::kDefaultMaxFrameBytes;
  RenderCliArgs render;
  OverlayCliArgs overlays;
};

// Receivers for what agents send beside the server: decision traces and RoboViz drawings.
struct LiveOverlayFeeds {
  std::optional<TraceReceiver> traces;
  std::optional<RoboVizReceiver> roboviz;
  TraceTimeline timeline;
};

Status openFeeds(const MonitorArgs& args, LiveOverlayFeeds& feeds) {
  if (args.tracesPort > 0) {
    auto r = TraceReceiver::open({"127.0.0.1", args.tracesPort});
    if (!r) return Error{"--traces-port: " + r.error().message};
    feeds.traces.emplace(std::move(r).value());
  }
  if (args.robovizPort > 0) {
    UdpReceiverOptions options{"127.0.0.1", args.robovizPort};
    options.maxDatagramsPerSecond = args.robovizRate;
    auto r = RoboVizReceiver::open(options);
    if (!r) return Error{"--roboviz-port: " + r.error().message};
    feeds.roboviz.emplace(std::move(r).value());
  }
  return Ok{};
}

OverlayBuilder liveOverlays(OverlaySetup setup, LiveOverlayFeeds& feeds) {
  if (!feeds.traces && !feeds.roboviz) return {};  // a plain server view: nothing to overlay
  OverlayInputs inputs;
  if (feeds.traces) {
    inputs.traces = [&feeds](const Frame& f) {
      if (auto got = feeds.traces->poll()) {
        for (DecisionTrace& t : *got) feeds.timeline.add(std::move(t));
      }
      feeds.timeline.forgetBefore(f.game.time_s - 5.0);
      return feeds.timeline.latestAt(f.game.time_s);
    };
  }
  if (feeds.roboviz) {
    inputs.roboviz = [&feeds] {
      (void)feeds.roboviz->poll();
      for (const std::string& line : feeds.roboviz->takeLog()) {
        std::cerr << "scorpius monitor: warning: " << line << "\n";
      }
      return feeds.roboviz->snapshot();
    };
  }
  return makeOverlayBuilder(std::move(setup), inputs);
}

int runMonitor(const MonitorArgs& args) {
  auto options = toRunOptions(args.render);
  if (!options) {
    std::cerr << "scorpius monitor: " << options.error().message << "\n";
    return 2;
  }
  LiveOptions live;
  live.endpoint = {args.host, args.port};
  live.reconnectFor = std::chrono::milliseconds(static_cast<long>(args.reconnect_s * 1000));
  live.silenceTimeout = std::chrono::milliseconds(static_cast<long>(args.silence_s * 1000));
  live.commands = args.commands;
  live.maxMessageBytes = args.maxMessageBytes;
  auto setup = toOverlaySetup(args.overlays, options->render.width, options->render.height);
  if (!setup) {
    std::cerr << "scorpius monitor: " << setup.error().message << "\n";
    return 2;
  }
  LiveOverlayFeeds feeds;
  if (Status s = openFeeds(args, feeds); !s) {
    std::cerr << "scorpius monitor: " << s.error().message << "\n";
    return 1;
  }
  const OverlayBuilder overlays = liveOverlays(std::move(setup).value(), feeds);
  StopSignals signals;
  auto stop = [&] { return signals.requested(); };
  LiveServerSource source(live, stop);
  const auto run = renderStream(source, *options, stop, std::cerr, overlays);
  return reportRun("monitor", run, args.render.out, std::cout, std::cerr);
}

}  // namespace

void addMonitorCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<MonitorArgs>();
  CLI::App* cmd = app.add_subcommand(
      "monitor", "Connect to a running rcssserver3d as a monitor client and render its frames");
  cmd->add_option("--host", args->host, "Server host")->capture_default_str();
  cmd->add_option("--port", args->port, "Server monitor port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--reconnect", args->reconnect_s,
                  "Seconds to keep reconnecting after the server goes away")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--silence", args->silence_s, "Seconds without data before reconnecting")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--send", args->commands,
                  "Monitor command sent after connecting, e.g. '(kickOff Left)', "
                  "'(playMode PlayOn)', '(dropBall)', '(ball (pos 0 0 0.1)(vel 1 0 0))', "
                  "'(agent (team Left)(unum 1)(pos -1 -1 0.4))', '(reqfullstate)'; repeatable");
  cmd->add_option("--traces-port", args->tracesPort,
                  "Receive our agents' decision traces on this UDP port (e.g. 32770)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--roboviz-port", args->robovizPort,
                  "Receive RoboViz drawings on this UDP port (RoboViz uses 32769)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--roboviz-rate", args->robovizRate,
                  "RoboViz datagrams per second kept (burst: one second's worth); the rest are "
                  "dropped, counted and logged; 0 = no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-message-bytes", args->maxMessageBytes,
                  "Largest monitor message accepted; a longer length prefix drops the connection "
                  "(the monitor reconnects)")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 31))
      ->capture_default_str();
  addRenderOptions(*cmd, args->render, true);
  addOverlayOptions(*cmd, args->overlays);
  cmd->callback([args, &exit] { exit.value = runMonitor(*args); });
}

}  // namespace scorpius::cli
