// `scorpius contact-sheet LOG|--seed N --event goal|pass|playmode`: the frames around the K-th
// event, rendered with overlays and laid out in one PNG grid with a time caption under each
// tile. Two passes over the source: the first finds the event, the second (the same log again,
// or the same seeded match, which repeats bit for bit) captures the tiles' frames.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/contact_sheet.h"
#include "monitor/event_finder.h"
#include "monitor/report_render.h"
#include "monitor/report_source.h"
#include "render/png_writer.h"

namespace scorpius::cli {
namespace {

struct SheetArgs {
  std::string event;
  int index = 1;
  double around_s = 2.0;
  std::string grid = "3x3";
  double searchSeconds = 600.0;
  std::string out = "contact_sheet.png";
  ReportSourceArgs source;
  ReportRenderArgs render;
};

std::string fixed(double v, const char* format) {
  char text[48];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

struct FoundEvent {
  MatchEvent event;
  double first_s = 0.0;
  double last_s = 0.0;  // of the frames seen, up to event + around
};

// Pass 1: the K-th event and how far the source reaches on either side of it.
Result<FoundEvent> findEvent(const SheetArgs& args, EventKind kind) {
  auto source = ReportSource::open(args.source, args.searchSeconds);
  if (!source) return source.error();
  ReportSource& s = **source;
  if (kind == EventKind::Pass && !s.hasTraces()) {
    return Error{
        "--event pass: passes are known from decision traces; give --traces FILE "
        "(scorpius match --traces) or use --seed"};
  }
  EventFinder finder(kind);
  FoundEvent found;
  bool seen = false;
  const RunSummary run = s.scan(
      -1.0,
      [&](const Frame& f) {
        if (!seen) found.first_s = f.game.time_s;
        seen = true;
        found.last_s = f.game.time_s;
        const std::size_t wanted = static_cast<std::size_t>(args.index);
        if (finder.events().size() >= wanted) {
          return f.game.time_s <= finder.events()[wanted - 1].time_s + args.around_s;
        }
        finder.observe(
            f, [&] { return s.traces(f); }, s.passesKicked());
        return true;
      },
      std::cerr);
  const std::size_t count = finder.events().size();
  if (count < static_cast<std::size_t>(args.index)) {
    std::string why = s.name() + " has " + std::to_string(count) + " " +
                      std::string(eventKindName(kind)) + " event" + (count == 1 ? "" : "s");
    if (!run.fatal.empty()) why += " (" + run.fatal + ")";
    return Error{"--index " + std::to_string(args.index) + ": " + why};
  }
  found.event = finder.events()[static_cast<std::size_t>(args.index) - 1];
  return found;
}

std::string captionOf(const Frame& f, double event_s) {
  const GameState& g = f.game;
  return "t=" + fixed(g.time_s, "%.2f") + " s (" + fixed(g.time_s - event_s, "%+.2f") + ")  " +
         std::string(playModeName(g.playMode)) + "  " + std::to_string(g.scoreLeft) + ":" +
         std::to_string(g.scoreRight);
}

// Pass 2: the tiles' frames, rendered and captioned.
Result<std::vector<SheetTile>> renderTiles(const SheetArgs& args, const FoundEvent& found,
                                           const TilePlan& plan, ReportRenderer& renderer) {
  auto source = ReportSource::open(args.source, plan.times_s.back() + 1.0);
  if (!source) return source.error();
  const Capture cap = captureAt(**source, plan.times_s, std::cerr);
  std::vector<SheetTile> tiles;
  for (std::size_t i = 0; i < cap.frames.size(); ++i) {
    if (!cap.frames[i])
      return Error{(*source)->name() + ": no frame at t=" + fixed(plan.times_s[i], "%.2f") +
                   " s on the second pass"};
    auto image = renderer.render(*cap.frames[i], (*source)->hasTraces());
    if (!image) return image.error();
    tiles.push_back({std::move(image).value(), captionOf(cap.frames[i]->frame, found.event.time_s),
                     i == plan.eventTile});
  }
  return tiles;
}

int fail(const std::string& message, int code) {
  std::cerr << "scorpius contact-sheet: " << message << "\n";
  return code;
}

int runContactSheet(SheetArgs& args, const CLI::App& cmd) {
  if (Status s = checkReportSource(cmd, args.source); !s) return fail(s.error().message, 2);
  args.source.assetDir = args.render.assetDir;
  auto kind = parseEventKind(args.event);
  if (!kind) return fail(kind.error().message, 2);
  auto grid = parseGrid(args.grid);
  if (!grid) return fail(grid.error().message, 2);
  auto renderer = ReportRenderer::create(args.render);
  if (!renderer) return fail(renderer.error().message, 2);
  const render::RenderOptions& ro = (*renderer)->options();
  const SheetGeometry geometry = sheetGeometry(*grid, ro.width, ro.height);
  if (geometry.width > render::kMaxImageSize_px || geometry.height > render::kMaxImageSize_px) {
    return fail("--size " + args.render.size + " with --grid " + args.grid + " makes a " +
                    std::to_string(geometry.width) + "x" + std::to_string(geometry.height) +
                    " sheet, over " + std::to_string(render::kMaxImageSize_px) + " per side",
                2);
  }
  auto text = TextRaster::open(ro.fontDir / "DejaVuSans.ttf");
  if (!text) return fail(text.error().message, 1);
  auto found = findEvent(args, *kind);
  if (!found) return fail(found.error().message, 1);
  const TilePlan plan = planTiles(found->event.time_s, found->first_s, found->last_s, args.around_s,
                                  grid->columns * grid->rows);
  auto tiles = renderTiles(args, *found, plan, **renderer);
  if (!tiles) return fail(tiles.error().message, 1);
  const std::string from = args.source.embedded
                               ? "seed " + std::to_string(args.source.seed)
                               : std::filesystem::path(args.source.log).filename().string();
  const std::string title = found->event.label + " at t=" + fixed(found->event.time_s, "%.2f") +
                            " s  (" + std::string(eventKindName(*kind)) + " " +
                            std::to_string(args.index) + ", " + from + ")";
  auto sheet = composeContactSheet(*tiles, *grid, title, **text);
  if (!sheet) return fail(sheet.error().message, 1);
  auto png = render::encodePng(*sheet, {.level = 6, .filter = render::PngFilter::Up});
  if (!png) return fail(png.error().message, 1);
  if (Status s = render::writeFileAtomically(args.out, *png); !s) return fail(s.error().message, 1);
  std::cout << "scorpius contact-sheet: " << args.out << " " << sheet->width << "x" << sheet->height
            << ", " << tiles->size() << " tiles from t=" << fixed(plan.times_s.front(), "%.2f")
            << " to " << fixed(plan.times_s.back(), "%.2f") << " s around " << found->event.label
            << " at t=" << fixed(found->event.time_s, "%.2f") << " s\n";
  return 0;
}

}  // namespace

void addContactSheetCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<SheetArgs>();
  CLI::App* cmd = app.add_subcommand(
      "contact-sheet",
      "Render the frames around a goal, pass or play-mode change into one PNG grid");
  cmd->add_option("--event", args->event, "goal | pass | playmode")->required();
  cmd->add_option("--index", args->index, "Which event, 1 = the first")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--around", args->around_s, "Seconds of game time before and after the event")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--grid", args->grid, "Tiles COLUMNSxROWS")->capture_default_str();
  cmd->add_option("--search-seconds", args->searchSeconds,
                  "Embedded match: game seconds to play looking for the event")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--out,-o", args->out, "PNG file to write")->capture_default_str();
  addReportSourceOptions(*cmd, args->source);
  // One legend per tile would fill small tiles: every layer but the legend.
  addReportRenderOptions(*cmd, args->render, "640x360",
                         "strategy,areas,passes,dribble,shoot,ballpath,marking,ownership,say,"
                         "roboviz,focus");
  cmd->callback([args, cmd, &exit] { exit.value = runContactSheet(*args, *cmd); });
}

}  // namespace scorpius::cli
