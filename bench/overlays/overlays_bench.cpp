// Overlay benchmark: buildOverlays per frame with every layer for 22 players; render only
// (build + Renderer::renderInto at 1280x720) with and without overlays; and the full pipeline
// (build + render on this thread, PNG encode + atomic write on a FrameSink worker, as the
// monitor streams) with and without overlays, in alternating rounds so load drift hits both.
// The target (issue 7) is the full pipeline with overlays at >= 90 % of the one without.
// It also prints CPU time per frame (thread clock, less sensitive to the machine's load than
// frames per second) of render and of PNG encode, without and with overlays.
// Usage: bench_overlays [--frames N] [--layers all|strategy,areas,...] [--png DIR] (writes the
// last frame without and with overlays as DIR/plain.png and DIR/overlays.png, to look at)
// [--gl-screen on] (screen overlays drawn by GL instead of RenderOptions::cpuScreenOverlays).
// Frame sizes: "png_kib_plain" and "png_kib_overlays" (the last frame of each, default options).
// Ends with one line of JSON.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <time.h>

#include "overlay_scene.h"
#include "overlays/build_overlays.h"
#include "render/frame_sink.h"
#include "render/png_writer.h"
#include "render/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace scorpius;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Moves the ball a little each frame so no two frames are the same.
Frame frameAt(const Frame& base, int i) {
  Frame f = base;
  f.ball.pos_m.x() += 0.01 * (i % 50);
  f.game.time_s += 0.02 * i;
  return f;
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Median thread CPU milliseconds of a PngEncoder kept across frames like the sink's worker
// keeps one (the sink's default options), over `repeats` runs after a first one.
double encodeCpuMs(const render::Image& image, int repeats) {
  std::vector<double> ms;
  render::PngEncoder encoder;
  if (!encoder.encode(image)) std::exit(1);
  for (int i = 0; i < repeats; ++i) {
    const double c0 = threadCpuSeconds();
    if (!encoder.encode(image)) std::exit(1);
    ms.push_back(1e3 * (threadCpuSeconds() - c0));
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

struct PipelineInputs {
  render::Renderer& renderer;
  const Frame& base;
  const std::vector<DecisionTrace>& traces;
  const overlays::OverlayOptions& options;
  const overlays::Theme& theme;
};

// Frames per second of `frames` frames through render + FrameSink (one encoder thread) into
// `dir`; with or without the overlays, which are built per frame like the monitor does, and
// with the CPU passes on the sink's worker (Renderer::renderDeferred), as the monitor runs them.
double pipelineFps(const PipelineInputs& in, int first, int frames, bool withOverlays,
                   const std::filesystem::path& dir) {
  render::FrameSinkOptions sinkOptions;
  sinkOptions.dir = dir;
  auto sink = render::FrameSink::create(sinkOptions);
  if (!sink) {
    std::fprintf(stderr, "bench_overlays: %s\n", sink.error().message.c_str());
    std::exit(1);
  }
  const auto start = Clock::now();
  for (int i = first; i < first + frames; ++i) {
    const Frame f = frameAt(in.base, i);
    const render::DrawList list =
        withOverlays ? overlays::buildOverlays(f, in.traces, {}, in.options, in.theme)
                     : render::DrawList{};
    render::Image image = (*sink)->takeSpareImage();
    auto finisher = in.renderer.renderDeferred(f, list, image);  // as the monitor's loop does
    if (!finisher) std::exit(1);
    const render::FrameInfo info{static_cast<std::uint64_t>(i), f.game.time_s, 1, "PlayOn", 1, 0};
    if (!(*sink)->submit(std::move(image), info, std::move(*finisher))) std::exit(1);
  }
  if (!(*sink)->finish()) std::exit(1);
  return frames / seconds(Clock::now() - start);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 120;
  std::string layers = "all";
  std::string pngDir;
  bool glScreen = false;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--frames") frames = std::max(10, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--layers") layers = argv[i + 1];
    if (std::string(argv[i]) == "--png") pngDir = argv[i + 1];
    if (std::string(argv[i]) == "--gl-screen") glScreen = std::string(argv[i + 1]) == "on";
  }
  auto layerSet = overlays::parseLayers(layers);
  if (!layerSet) {
    std::fprintf(stderr, "bench_overlays: %s\n", layerSet.error().message.c_str());
    return 2;
  }
  const Frame base = overlays::testing::overlayFrame();
  const auto traces = overlays::testing::overlayTraces();
  const overlays::Theme theme = overlays::defaultTheme();
  overlays::OverlayOptions options;
  options.actualBallPath = overlays::testing::overlayActualPath();
  options.layers = *layerSet;

  // 1. buildOverlays alone.
  const int builds = frames * 50;
  std::size_t commands = 0;
  const auto b0 = Clock::now();
  for (int i = 0; i < builds; ++i) {
    commands += overlays::buildOverlays(frameAt(base, i), traces, {}, options, theme).size();
  }
  const double build_us = seconds(Clock::now() - b0) / builds * 1e6;
  commands /= static_cast<std::size_t>(builds);

  // 2. The pipeline with and without overlays, interleaved so load drift hits both alike.
  render::RenderOptions ro;
  ro.width = 1280;
  ro.height = 720;
  ro.camera = render::CameraKind::Broadcast;
  ro.assetDir = SCORPIUS_ASSET_DIR;
  ro.cpuScreenOverlays = !glScreen;
  // One renderer per stream, as a monitor has: each keeps its own still-camera background
  // (with the unchanged ground overlays in it), which alternating lists would invalidate.
  auto renderer = render::Renderer::create(ro);
  auto rendererWith = render::Renderer::create(ro);
  if (!renderer || !rendererWith) {
    std::fprintf(stderr, "bench_overlays: %s\n",
                 (renderer ? rendererWith : renderer).error().message.c_str());
    return 1;
  }
  render::Image image, imageWith;
  Clock::duration plain{}, withOverlays{};
  std::vector<double> cpuPlain, cpuWith;
  for (int i = 0; i < frames; ++i) {
    const Frame f = frameAt(base, i);
    const double c0 = threadCpuSeconds();
    const auto t0 = Clock::now();
    if (!(*renderer)->renderInto(f, render::DrawList{}, image)) return 1;
    const auto t1 = Clock::now();
    const double c1 = threadCpuSeconds();
    const render::DrawList list = overlays::buildOverlays(f, traces, {}, options, theme);
    if (!(*rendererWith)->renderInto(f, list, imageWith)) return 1;
    const auto t2 = Clock::now();
    const double c2 = threadCpuSeconds();
    plain += t1 - t0;
    withOverlays += t2 - t1;
    cpuPlain.push_back(c1 - c0);
    cpuWith.push_back(c2 - c1);
  }
  const double fpsPlain = frames / seconds(plain), fpsOverlays = frames / seconds(withOverlays);
  const double ratio = fpsOverlays / fpsPlain;
  const double renderMsPlain = 1e3 * median(cpuPlain), renderMsWith = 1e3 * median(cpuWith);
  const double encodeMsPlain = encodeCpuMs(image, 9), encodeMsWith = encodeCpuMs(imageWith, 9);
  const double kibPlain = static_cast<double>(render::encodePng(image)->size()) / 1024.0;
  const double kibWith = static_cast<double>(render::encodePng(imageWith)->size()) / 1024.0;
  if (!pngDir.empty()) {
    for (const auto& [name, img] : {std::pair{"plain.png", &image}, {"overlays.png", &imageWith}}) {
      auto bytes = render::encodePng(*img);
      if (!bytes || !render::writeFileAtomically(std::filesystem::path(pngDir) / name, *bytes)) {
        std::fprintf(stderr, "bench_overlays: cannot write %s in %s\n", name, pngDir.c_str());
        return 1;
      }
    }
  }

  // 3. The full pipeline, in 5 alternating rounds; medians.
  char dirTemplate[] = "/dev/shm/scorpius-bench-overlays-XXXXXX";
  if (!std::filesystem::is_directory("/dev/shm"))
    std::snprintf(dirTemplate, sizeof dirTemplate, "/tmp/scorpius-bench-overlays-XXXXXX");
  if (mkdtemp(dirTemplate) == nullptr) return 1;
  const std::filesystem::path tmp = dirTemplate;
  const PipelineInputs inputs{**renderer, base, traces, options, theme};
  const PipelineInputs inputsWith{**rendererWith, base, traces, options, theme};
  std::vector<double> pipePlain, pipeOverlays;
  const int perRound = std::max(4, frames / 5);
  for (int round = 0; round < 5; ++round) {
    pipePlain.push_back(pipelineFps(inputs, round * perRound, perRound, false, tmp / "plain"));
    pipeOverlays.push_back(pipelineFps(inputsWith, round * perRound, perRound, true, tmp / "with"));
  }
  std::filesystem::remove_all(tmp);
  const double pipelinePlain = median(pipePlain), pipelineOverlays = median(pipeOverlays);
  const double pipelineRatio = pipelineOverlays / pipelinePlain;
  double load = 0.0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = 0.0;
    std::fclose(f);
  }
  std::printf("buildOverlays: %.1f us per frame, %zu commands (22 players, all layers)\n", build_us,
              commands);
  std::printf(
      "render only 1280x720 broadcast: %.1f fps without overlays, %.1f fps with (%.0f %%)\n",
      fpsPlain, fpsOverlays, 100.0 * ratio);
  std::printf(
      "full pipeline (render + PNG encode on 1 sink worker): %.1f fps without overlays, %.1f fps "
      "with (%.0f %%, target 90 %%)\n",
      pipelinePlain, pipelineOverlays, 100.0 * pipelineRatio);
  std::printf(
      "CPU per frame (thread clock, medians): render %.2f ms without overlays, %.2f ms with; PNG "
      "encode "
      "%.2f ms without, %.2f ms with\n",
      renderMsPlain, renderMsWith, encodeMsPlain, encodeMsWith);
  std::printf("PNG frame: %.1f KiB without overlays, %.1f KiB with\n", kibPlain, kibWith);
  std::printf("load average (1 min) %.2f, %d frames\n", load, frames);
  std::printf(
      "{\"bench\":\"overlays\",\"build_us\":%.1f,\"commands\":%zu,\"fps_plain\":%.1f,"
      "\"fps_overlays\":%.1f,\"ratio\":%.3f,\"pipeline_fps_plain\":%.1f,"
      "\"pipeline_fps_overlays\":%.1f,\"pipeline_ratio\":%.3f,\"target_ratio\":0.9,"
      "\"render_cpu_ms_plain\":%.2f,\"render_cpu_ms_overlays\":%.2f,\"encode_cpu_ms_plain\":%.2f,"
      "\"encode_cpu_ms_overlays\":%.2f,\"png_kib_plain\":%.1f,\"png_kib_overlays\":%.1f,"
      "\"screen_on_cpu\":%s,\"frames\":%d,\"load\":%.2f}\n",
      build_us, commands, fpsPlain, fpsOverlays, ratio, pipelinePlain, pipelineOverlays,
      pipelineRatio, renderMsPlain, renderMsWith, encodeMsPlain, encodeMsWith, kibPlain, kibWith,
      (*rendererWith)->lastScreenOverlaysOnCpu() ? "true" : "false", frames, load);
  return 0;
}
