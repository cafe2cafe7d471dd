// `scorpius snapshot LOG|--seed N --at T`: one frame at game time T with every overlay, at a
// report's resolution, as one PNG written atomically. From a log (with --traces for overlays)
// or from an embedded match played without rendering up to T.

#include <cstdio>
#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/report_render.h"
#include "monitor/report_source.h"
#include "render/png_writer.h"

namespace scorpius::cli {
namespace {

struct SnapshotArgs {
  double at_s = 0.0;
  std::string out = "snapshot.png";
  ReportSourceArgs source;
  ReportRenderArgs render;
};

std::string secondsText(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", t);
  return text;
}

// The frame at T, or why there is none: before the source's first frame or after its end.
Result<CapturedFrame> frameAt(ReportSource& source, double at_s) {
  Capture cap = captureAt(source, {at_s}, std::cerr);
  const std::string where = source.name();
  const std::string fatal = cap.summary.fatal.empty() ? "" : " (" + cap.summary.fatal + ")";
  if (!cap.lastTime_s) return Error{where + ": no frame could be decoded" + fatal};
  if (*cap.lastTime_s < at_s - 1e-3) {  // the source ended before T
    return Error{"--at " + secondsText(at_s) + ": " + where +
                 " ends at t=" + secondsText(*cap.lastTime_s) + " s" + fatal};
  }
  if (!cap.frames.front()) {
    return Error{"--at " + secondsText(at_s) + ": " + where +
                 " starts at t=" + secondsText(cap.firstTime_s.value_or(*cap.lastTime_s)) + " s"};
  }
  return std::move(*cap.frames.front());
}

int runSnapshot(SnapshotArgs& args, const CLI::App& cmd) {
  if (Status s = checkReportSource(cmd, args.source); !s) {
    std::cerr << "scorpius snapshot: " << s.error().message << "\n";
    return 2;
  }
  args.source.assetDir = args.render.assetDir;
  auto renderer = ReportRenderer::create(args.render);
  if (!renderer) {
    std::cerr << "scorpius snapshot: " << renderer.error().message << "\n";
    return 2;
  }
  auto source = ReportSource::open(args.source, args.at_s + 1.0);
  if (!source) {
    std::cerr << "scorpius snapshot: " << source.error().message << "\n";
    return args.source.embedded ? 2 : 1;
  }
  auto frame = frameAt(**source, args.at_s);
  if (!frame) {
    std::cerr << "scorpius snapshot: " << frame.error().message << "\n";
    return 1;
  }
  auto image = (*renderer)->render(*frame, (*source)->hasTraces());
  if (!image) {
    std::cerr << "scorpius snapshot: " << image.error().message << "\n";
    return 1;
  }
  auto png = render::encodePng(*image, {.level = 6, .filter = render::PngFilter::Up});
  if (!png) {
    std::cerr << "scorpius snapshot: " << png.error().message << "\n";
    return 1;
  }
  if (Status s = render::writeFileAtomically(args.out, *png); !s) {
    std::cerr << "scorpius snapshot: " << s.error().message << "\n";
    return 1;
  }
  const GameState& g = frame->frame.game;
  std::cout << "scorpius snapshot: " << args.out << " " << image->width << "x" << image->height
            << " t=" << g.time_s << " s frame " << frame->frame.index << " "
            << playModeName(g.playMode) << " " << g.scoreLeft << ":" << g.scoreRight << ", "
            << frame->traces.size() << " traces\n";
  return 0;
}

}  // namespace

void addSnapshotCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<SnapshotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "snapshot", "Render the frame at game time T with all overlays, at high resolution");
  cmd->add_option("--at", args->at_s, "Game time of the frame (s): the last frame at or before it")
      ->required()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out,-o", args->out, "PNG file to write")->capture_default_str();
  addReportSourceOptions(*cmd, args->source);
  addReportRenderOptions(*cmd, args->render, "2560x1440");
  cmd->callback([args, cmd, &exit] { exit.value = runSnapshot(*args, *cmd); });
}

}  // namespace scorpius::cli
