// Render benchmark (run as `scripts/bench render`): frames per second at 1280x720 and
// 1920x1080 for render only (draw + readback), PNG encode only (level 3 + UP, one thread), and
// the whole pipeline (render + encode on FrameSink worker threads + atomic write to a temp
// folder), on 22 moving sphere agents, the ball and ~250 overlay primitives. The baseline,
// measured in the same run, is the same work done serially on one thread. The bound is
// min(render, encode x encoder threads); the target is whole >= 90% of it.
// Figures are medians of 5 alternating rounds of N/5 frames each.
// Usage: bench_render [--frames N] [--threads T]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_sink.h"
#include "render/osmesa_context.h"
#include "render/png_writer.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace {

using namespace scorpius;
using namespace scorpius::render;
using Clock = std::chrono::steady_clock;

struct Figures {
  int width = 0, height = 0;
  double render = 0, encode = 0, whole = 0, serial = 0, bound = 0, ratio = 0;
  double pngKiB = 0;
  double cpuPerWall = 0;  // whole pipeline: process CPU seconds per wall second
  // Whole pipeline, CPU milliseconds per frame: the render (main) thread and everything else
  // (the encoders). Against 1000 / render and 1000 / encode they show how much each stage
  // slows down when both run at once (shared caches and memory bandwidth).
  double renderThreadMs = 0, encoderThreadsMs = 0;
  double renderAloneMs = 0, encodeAloneMs = 0;  // the same, CPU per frame of render / encode only
};

// Every frame differs: players drift and the overlays turn with the frame number.
Frame movingFrame(const Frame& base, int i) {
  Frame frame = base;
  frame.index = base.index + static_cast<std::uint64_t>(i);
  frame.game.time_s = base.game.time_s + 0.02 * i;
  for (std::size_t p = 0; p < frame.players.size(); ++p) {
    const double a = 0.05 * i + static_cast<double>(p);
    frame.players[p].pos_m += Eigen::Vector3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0.0);
  }
  frame.ball.pos_m = Eigen::Vector3d(2.0 * std::sin(0.03 * i), std::cos(0.03 * i), 0.042);
  return frame;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// CPU seconds of the whole process (all threads): CPU / wall near 2 means both stages ran at
// once; near 1 means the scheduler gave the process one core's worth, whatever its threads.
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

bool check(const Status& status) {
  if (status.ok()) return true;
  std::fprintf(stderr, "bench_render: %s\n", status.error().message.c_str());
  std::exit(1);
}

Figures measure(int width, int height, int frames, int threads, const std::filesystem::path& tmp) {
  RenderOptions options = testing::testRenderOptions(CameraKind::Broadcast);
  options.width = width;
  options.height = height;
  auto created = Renderer::create(options);
  if (!created) check(created.error());
  Renderer& renderer = **created;
  const Frame base = testing::sphereKickOff();
  std::vector<Frame> scene;
  std::vector<DrawList> overlays;
  for (int i = 0; i < frames; ++i) {
    scene.push_back(movingFrame(base, i));
    overlays.push_back(testing::busyOverlays(scene.back(), 0.05 * i));
  }
  Image image;
  for (int i = 0; i < 5; ++i) check(renderer.renderInto(scene[0], overlays[0], image));  // JIT
  // The four figures are taken in alternating short rounds and reported as medians, so a load
  // change on a shared machine hits all of them alike instead of skewing the ratio.
  constexpr int kRounds = 5;
  const int perRound = std::max(4, frames / kRounds);
  std::vector<double> render, encode, serial, whole, cpuPerWall, renderMs, encoderMs;
  std::vector<double> renderAloneMs, encodeAloneMs;
  std::size_t bytes = 0, encoded = 0;
  // One sink for all rounds, as a monitor streams into one: each round is timed from the first
  // submit until its last frame is written (drain), so it sees the sink's steady state (spare
  // images reused, workers running) rather than start-up.
  FrameSinkOptions sinkOptions;
  sinkOptions.dir = tmp / ("whole_" + std::to_string(width));
  sinkOptions.encoderThreads = threads;
  auto createdSink = FrameSink::create(sinkOptions);
  if (!createdSink) check(createdSink.error());
  FrameSink& sink = **createdSink;
  for (int round = 0; round < kRounds; ++round) {
    const int first = round * perRound % frames;
    const auto frameAt = [&](int k) { return static_cast<std::size_t>((first + k) % frames); };
    double cpu0 = threadCpuSeconds();
    auto start = Clock::now();
    for (int k = 0; k < perRound; ++k) {
      check(renderer.renderInto(scene[frameAt(k)], overlays[frameAt(k)], image));
    }
    render.push_back(perRound / seconds(start));
    renderAloneMs.push_back(1e3 * (threadCpuSeconds() - cpu0) / perRound);
    cpu0 = threadCpuSeconds();
    start = Clock::now();
    for (int k = 0; k < perRound; ++k) {
      auto png = encodePng(image);
      if (!png) check(png.error());
      bytes += png->size();
      ++encoded;
    }
    encode.push_back(perRound / seconds(start));
    encodeAloneMs.push_back(1e3 * (threadCpuSeconds() - cpu0) / perRound);
    const auto serialDir = tmp / ("serial_" + std::to_string(width));
    std::filesystem::create_directories(serialDir);
    start = Clock::now();
    for (int k = 0; k < perRound; ++k) {
      check(renderer.renderInto(scene[frameAt(k)], overlays[frameAt(k)], image));
      auto png = encodePng(image);
      if (!png) check(png.error());
      check(writeFileAtomically(serialDir / FrameSink::fileNameFor(frameAt(k)), *png));
    }
    serial.push_back(perRound / seconds(start));
    const double cpuStart = processCpuSeconds(), mainStart = threadCpuSeconds();
    start = Clock::now();
    for (int k = 0; k < perRound; ++k) {
      const Frame& frame = scene[frameAt(k)];
      Image frameImage = sink.takeSpareImage();
      check(renderer.renderInto(frame, overlays[frameAt(k)], frameImage));
      check(sink.submit(std::move(frameImage),
                        FrameInfo{frame.index, frame.game.time_s, 1, "PlayOn", 2, 1}));
    }
    check(sink.drain());
    const double wall = seconds(start);
    whole.push_back(perRound / wall);
    const double cpu = processCpuSeconds() - cpuStart, mainCpu = threadCpuSeconds() - mainStart;
    cpuPerWall.push_back(cpu / wall);
    renderMs.push_back(1e3 * mainCpu / perRound);
    encoderMs.push_back(1e3 * (cpu - mainCpu) / perRound);
  }
  check(sink.finish());
  Figures f{width, height};
  f.render = median(render);
  f.encode = median(encode);
  f.serial = median(serial);
  f.whole = median(whole);
  f.cpuPerWall = median(cpuPerWall);
  f.renderThreadMs = median(renderMs);
  f.encoderThreadsMs = median(encoderMs);
  f.renderAloneMs = median(renderAloneMs);
  f.encodeAloneMs = median(encodeAloneMs);
  f.pngKiB = static_cast<double>(bytes) / static_cast<double>(encoded) / 1024.0;
  f.bound = std::min(f.render, f.encode * threads);
  f.ratio = f.whole / f.bound;
  return f;
}

void print(const Figures& f, int threads) {
  std::printf(
      "%dx%d  render %.1f fps   encode %.1f fps (%.0f KiB/frame)   whole %.1f fps   "
      "serial baseline %.1f fps\n",
      f.width, f.height, f.render, f.encode, f.pngKiB, f.whole, f.serial);
  std::printf(
      "%dx%d  bound min(render, encode x %d) = %.1f fps   whole / bound = %.1f %%   CPU/wall while "
      "whole %.2f\n",
      f.width, f.height, threads, f.bound, 100.0 * f.ratio, f.cpuPerWall);
  std::printf(
      "%dx%d  while whole, CPU per frame: render thread %.2f ms (alone %.2f), encoder threads "
      "%.2f ms (alone %.2f)\n",
      f.width, f.height, f.renderThreadMs, f.renderAloneMs, f.encoderThreadsMs, f.encodeAloneMs);
}

std::string json(const Figures& f) {
  char text[768];
  std::snprintf(
      text, sizeof text,
      "\"%dp\":{\"render_fps\":%.1f,\"encode_fps\":%.1f,\"whole_fps\":%.1f,"
      "\"baseline_serial_fps\":%.1f,\"bound_fps\":%.1f,\"whole_over_bound\":%.3f,"
      "\"png_kib\":%.1f,\"whole_cpu_per_wall\":%.2f,\"whole_render_thread_ms\":%.2f,"
      "\"whole_encoder_threads_ms\":%.2f,\"render_alone_ms\":%.2f,\"encode_alone_ms\":%.2f}",
      f.height, f.render, f.encode, f.whole, f.serial, f.bound, f.ratio, f.pngKiB, f.cpuPerWall,
      f.renderThreadMs, f.encoderThreadsMs, f.renderAloneMs, f.encodeAloneMs);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 150, threads = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--frames") frames = std::max(10, std::atoi(argv[i + 1]));
    if (flag == "--threads") threads = std::max(1, std::atoi(argv[i + 1]));
  }
  prepareMesaEnvironment();  // LP_NUM_THREADS=0 unless set: see osmesa_context.h
  const char* lp = std::getenv("LP_NUM_THREADS");
  // tmpfs when there is one: the figure is about rendering and encoding, and an fsync on this
  // VM's disk alone costs tens of milliseconds (docs/performance.md).
  char dirTemplate[] = "/dev/shm/scorpius-bench-render-XXXXXX";
  if (!std::filesystem::is_directory("/dev/shm"))
    std::snprintf(dirTemplate, sizeof dirTemplate, "/tmp/scorpius-bench-render-XXXXXX");
  if (mkdtemp(dirTemplate) == nullptr) return 1;
  const std::filesystem::path tmp = dirTemplate;
  std::printf(
      "render benchmark: %d frames per figure, %d encoder thread(s), LP_NUM_THREADS=%s, "
      "output in %s\n",
      frames, threads, lp, tmp.c_str());
  const Figures hd = measure(1280, 720, frames, threads, tmp);
  print(hd, threads);
  const Figures fhd = measure(1920, 1080, frames, threads, tmp);
  print(fhd, threads);
  std::filesystem::remove_all(tmp);
  // The machine's load while measuring: on a shared 2-core host it moves every figure.
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  std::printf("load average (1 min) %.2f\n", load);
  std::printf(
      "{\"bench\":\"render\",\"frames\":%d,\"encoder_threads\":%d,"
      "\"lp_num_threads\":\"%s\",\"load_average\":%.2f,%s,%s}\n",
      frames, threads, lp, load, json(hd).c_str(), json(fhd).c_str());
  return 0;
}
