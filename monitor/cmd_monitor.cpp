// `scorpius monitor --host H --port 3200 --out DIR`: a monitor client of a running rcssserver3d
// (or `scorpius serve`) that renders frames as they arrive and reconnects when the server goes
// away. `--send` passes monitor commands, so scripted runs need no GUI.

#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/live_source.h"
#include "monitor/render_cli_options.h"
#include "monitor/run_report.h"
#include "monitor/stop_signals.h"

namespace scorpius::cli {
namespace {

struct MonitorArgs {
  std::string host = "127.0.0.1";
  int port = 3200;
  double reconnect_s = 30.0;
  double silence_s = 10.0;
  std::vector<std::string> commands;
  RenderCliArgs render;
};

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
  StopSignals signals;
  auto stop = [&] { return signals.requested(); };
  LiveServerSource source(live, stop);
  const auto run = renderStream(source, *options, stop, std::cerr);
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
  addRenderOptions(*cmd, args->render, true);
  cmd->callback([args, &exit] { exit.value = runMonitor(*args); });
}

}  // namespace scorpius::cli
