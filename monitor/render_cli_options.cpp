#include "monitor/render_cli_options.h"

#include <charconv>
#include <cstdlib>

#ifndef SCORPIUS_ASSET_DIR
#error "SCORPIUS_ASSET_DIR must be defined by the build"
#endif

namespace scorpius::cli {
namespace {

Result<std::pair<int, int>> parseSize(const std::string& text) {
  const auto x = text.find('x');
  int w = 0;
  int h = 0;
  const char* end = text.data() + text.size();
  const bool ok = x != std::string::npos &&
                  std::from_chars(text.data(), text.data() + x, w).ptr == text.data() + x &&
                  std::from_chars(text.data() + x + 1, end, h).ptr == end;
  if (!ok) return Error{"--size: expected WIDTHxHEIGHT such as 1280x720, got '" + text + "'"};
  if (w < 1 || h < 1 || w > render::kMaxImageSize_px || h > render::kMaxImageSize_px) {
    return Error{"--size: " + text + " is out of range (each side 1.." +
                 std::to_string(render::kMaxImageSize_px) + " pixels)"};
  }
  return std::pair{w, h};
}

}  // namespace

std::string defaultAssetDir() {
  if (const char* env = std::getenv("SCORPIUS_ASSETS"); env != nullptr && *env != '\0') return env;
  return SCORPIUS_ASSET_DIR;
}

void addRenderOptions(CLI::App& cmd, RenderCliArgs& args, bool outRequired) {
  auto* out = cmd.add_option("--out,-o", args.out, "Folder for the PNG frames and index.jsonl");
  if (outRequired) out->required();
  cmd.add_option("--size", args.size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd.add_option("--camera", args.camera, "top | broadcast | goal-left | goal-right | ball")
      ->capture_default_str();
  cmd.add_flag("--msaa", args.msaa, "4x multisampling (about 3x slower)");
  cmd.add_option(
         "--png-level", args.pngLevel,
         "Compression 0-9 on zlib's scale: 0 stores, 1-3 ISA-L (fastest), 4-9 libdeflate (smaller)")
      ->check(CLI::Range(0, 9))
      ->capture_default_str();
  cmd.add_option("--encoders", args.encoderThreads, "PNG encoder threads")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  cmd.add_option("--every", args.every, "Render every Nth frame")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--from", args.from_s, "First game time to render (s)");
  cmd.add_option("--to", args.to_s, "Last game time to render (s)");
  cmd.add_flag("--events", args.events, "Render only frames with a goal or play-mode change");
  cmd.add_option("--max-frames", args.maxFrames, "Stop after this many frames");
  cmd.add_option("--assets", args.assetDir,
                 "Asset folder: models, rule bases, formations, params (default: $SCORPIUS_ASSETS "
                 "or the source tree's assets/)");
}

Result<RenderRunOptions> toRunOptions(const RenderCliArgs& args) {
  RenderRunOptions o;
  auto size = parseSize(args.size);
  if (!size) return size.error();
  o.render.width = size->first;
  o.render.height = size->second;
  auto camera = render::parseCameraKind(args.camera);
  if (!camera) return Error{"--camera: " + camera.error().message};
  o.render.camera = *camera;
  o.render.msaa = args.msaa;
  o.render.assetDir = args.assetDir.empty() ? defaultAssetDir() : args.assetDir;
  if (Status s = render::validateRenderOptions(o.render); !s) return s.error();
  o.sink.dir = args.out;
  o.sink.png.level = args.pngLevel;
  o.sink.encoderThreads = args.encoderThreads;
  o.selection.every = args.every;
  if (args.from_s >= 0.0) o.selection.from_s = args.from_s;
  if (args.to_s >= 0.0) o.selection.to_s = args.to_s;
  if (o.selection.from_s && o.selection.to_s && *o.selection.to_s < *o.selection.from_s) {
    return Error{"--to must not be before --from"};
  }
  o.selection.eventsOnly = args.events;
  if (args.maxFrames > 0) o.selection.maxFrames = args.maxFrames;
  return o;
}

}  // namespace scorpius::cli
