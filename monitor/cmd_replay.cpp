// `scorpius replay FILE --out DIR`: renders a recorded sparkmonitor.log (plain or .gz) or a
// fixture capture into PNG frames, streaming in constant memory.

#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/file_source.h"
#include "monitor/render_cli_options.h"
#include "monitor/run_report.h"
#include "monitor/stop_signals.h"

namespace scorpius::cli {
namespace {

struct ReplayArgs {
  std::string file;
  RenderCliArgs render;
};

int runReplay(const ReplayArgs& args) {
  auto options = toRunOptions(args.render);
  if (!options) {
    std::cerr << "scorpius replay: " << options.error().message << "\n";
    return 2;
  }
  auto source = openFileSource(args.file);
  if (!source) {
    std::cerr << "scorpius replay: " << source.error().message << "\n";
    return 1;
  }
  StopSignals signals;
  const auto run = renderStream(**source, *options, [&] { return signals.requested(); },
                                std::cerr);
  return reportRun("replay", run, args.render.out, std::cout, std::cerr);
}

}  // namespace

void addReplayCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Render a recorded sparkmonitor.log (plain or .gz) or a capture into PNG frames");
  cmd->add_option("file", args->file, "sparkmonitor.log, .log.gz or a fixture capture")
      ->required();
  addRenderOptions(*cmd, args->render, true);
  cmd->callback([args, &exit] { exit.value = runReplay(*args); });
}

}  // namespace scorpius::cli
