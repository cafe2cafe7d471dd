// `scorpius replay FILE --out DIR`: renders a recorded sparkmonitor.log (plain or .gz) or a
// fixture capture into PNG frames, streaming in constant memory.

#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/file_source.h"
#include "monitor/overlay_setup.h"
#include "monitor/render_cli_options.h"
#include "monitor/run_report.h"
#include "monitor/stop_signals.h"
#include "monitor/trace_receiver.h"
#include "monitor/video_writer.h"
#include "protocol/trace_codec.h"

namespace scorpius::cli {
namespace {

struct ReplayArgs {
  std::string file;
  std::string traces;
  RenderCliArgs render;
  OverlayCliArgs overlays;
  VideoCliArgs video;
};

// Overlays from a trace file written beside the log (`scorpius match --traces`), aligned to
// each frame by game time; none without a trace file.
Result<OverlayBuilder> replayOverlays(const ReplayArgs& args, const RenderRunOptions& options) {
  if (args.traces.empty()) return OverlayBuilder{};
  auto traces = protocol::readTraceFile(args.traces);
  if (!traces) return traces.error();
  auto setup = toOverlaySetup(args.overlays, options.render.width, options.render.height);
  if (!setup) return setup.error();
  auto timeline = std::make_shared<TraceTimeline>();
  for (DecisionTrace& t : *traces) timeline->add(std::move(t));
  OverlayInputs inputs;
  inputs.traces = [timeline](const Frame& f) { return timeline->latestAt(f.game.time_s); };
  return makeOverlayBuilder(std::move(setup).value(), inputs);
}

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
  auto overlays = replayOverlays(args, *options);
  if (!overlays) {
    std::cerr << "scorpius replay: " << overlays.error().message << "\n";
    return 1;
  }
  if (!videoPossible(args.video, "replay", std::cerr)) return 1;
  StopSignals signals;
  const auto run = renderStream(
      **source, *options, [&] { return signals.requested(); }, std::cerr, *overlays);
  const int code = reportRun("replay", run, args.render.out, std::cout, std::cerr);
  if (code != 0) return code;
  return writeRunVideo(args.video, args.render.out, "replay", std::cout, std::cerr);
}

}  // namespace

void addReplayCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Render a recorded sparkmonitor.log (plain or .gz) or a capture into PNG frames");
  cmd->add_option("file", args->file, "sparkmonitor.log, .log.gz or a fixture capture")->required();
  cmd->add_option("--traces", args->traces,
                  "Decision-trace file of the same match (scorpius match --traces) to overlay");
  addRenderOptions(*cmd, args->render, true);
  addOverlayOptions(*cmd, args->overlays);
  addVideoOptions(*cmd, args->video);
  cmd->callback([args, &exit] { exit.value = runReplay(*args); });
}

}  // namespace scorpius::cli
