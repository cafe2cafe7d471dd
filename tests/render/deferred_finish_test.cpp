// Renderer::renderDeferred leaves the CPU passes (render/cpu_passes.h) to a finisher that the
// PNG sink's worker runs a few frames later. The finished frames must be renderInto's, byte
// for byte and alpha included, while the tile caches store, copy and back off over a run of
// frames, and while several frames wait unfinished; and FrameSink must run the finishers one
// at a time in submission order with two encoder threads.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_sink.h"
#include "render/png_writer.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace scorpius::render::testing {
namespace {

using V = Eigen::Vector3d;
namespace fs = std::filesystem;

std::unique_ptr<Renderer> makeRenderer(bool cpuScreen) {
  return makeTestRenderer(CameraKind::Broadcast, cpuScreen);
}

// Frame `i` of a run: ground shapes that move every other frame (the ground pass), a panel
// with text that holds still (its tiles are copied) and a label that moves (its tile backs
// off), over a kick-off whose players carry their numbers.
DrawList overlaysOfFrame(int i) {
  DrawList list;
  const int step = i / 2;  // the ground moves every other frame
  const double shift = 0.4 * step;
  list.setSpace(Space::World);
  list.addConvexPolyFilled({V(-12.3 + shift, -8.1, 0), V(-4.2 + shift, -8.6, 0), V(-4.7, -3.3, 0)},
                           {0.2f, 0.4f, 1.0f, 0.35f});
  list.addDisc(V(6.2, 7.3 - shift, 0), 1.4, {1.0f, 0.9f, 0.1f, 0.5f});
  list.addCone(V(-7.0, 6.0, 0), 0.4 + 0.05 * i, 0.35, 5.0, {0.1f, 1.0f, 0.3f, 0.3f});
  list.addLine(V(2.2, -9.5, 0), V(4.1 + shift, -2.0, 0), {1.0f, 0.2f, 0.2f, 0.8f}, 2.0f);
  list.addText(V(3 + shift, -2, 0), "H7 Position", {0.0f, 0.75f, 1.0f, 1.0f}, 11.0f,
               TextAnchor::Top);
  list.setSpace(Space::Screen);
  list.addConvexPolyFilled({V(10, 10, 0), V(260, 10, 0), V(260, 122, 0), V(10, 122, 0)},
                           {0.05f, 0.07f, 0.1f, 0.72f});
  list.addText(V(18, 30, 0), "Attack", {0.0f, 0.75f, 1.0f, 1.0f}, 15.0f, TextAnchor::Left, true);
  list.addText(V(18, 56, 0), "Careful " + std::to_string(i % 3), {0.9f, 0.9f, 0.9f, 0.9f}, 13.0f,
               TextAnchor::Left, false);
  return list;
}

TEST(DeferredFinish, FinishedFramesAreRenderIntosBytesWithFramesInFlight) {
  const auto now = makeRenderer(true);
  const auto later = makeRenderer(true);
  ASSERT_TRUE(now && later);
  const Frame frame = sphereKickOff();
  constexpr int kFrames = 12;
  constexpr std::size_t kInFlight = 3;  // finished three frames behind, as a sink's queue does
  std::vector<Image> deferred(kFrames);
  std::vector<std::unique_ptr<ImageFinisher>> pending;
  std::size_t finished = 0;
  for (int i = 0; i < kFrames; ++i) {
    const DrawList list = overlaysOfFrame(i);
    auto finisher = later->renderDeferred(frame, list, deferred[static_cast<std::size_t>(i)]);
    ASSERT_TRUE(finisher.ok()) << finisher.error().message;
    ASSERT_NE(*finisher, nullptr);
    pending.push_back(std::move(*finisher));
    if (pending.size() - finished > kInFlight) {
      pending[finished]->finish(deferred[finished]);
      pending[finished].reset();
      ++finished;
    }
  }
  for (; finished < pending.size(); ++finished) pending[finished]->finish(deferred[finished]);
  for (int i = 0; i < kFrames; ++i) {
    Image direct;
    ASSERT_TRUE(now->renderInto(frame, overlaysOfFrame(i), direct).ok());
    EXPECT_TRUE(direct.rgba == deferred[static_cast<std::size_t>(i)].rgba) << "frame " << i;
  }
}

TEST(DeferredFinish, NothingIsLeftWhenGlDrawsEverything) {
  const auto renderer = makeRenderer(false);
  ASSERT_TRUE(renderer);
  const Frame frame = sphereKickOff();
  Image image;
  auto finisher = renderer->renderDeferred(frame, overlaysOfFrame(0), image);
  ASSERT_TRUE(finisher.ok()) << finisher.error().message;
  EXPECT_EQ(*finisher, nullptr);
  auto direct = renderer->render(frame, overlaysOfFrame(0));
  ASSERT_TRUE(direct.ok());
  EXPECT_TRUE(direct->rgba == image.rgba);
}

// Writes its sequence number into pixel (0, 0) and records when it ran.
class RecordingFinisher final : public ImageFinisher {
 public:
  RecordingFinisher(int sequence, std::vector<int>& order, std::mutex& mutex,
                    std::atomic<int>& running)
      : sequence_(sequence), order_(order), mutex_(mutex), running_(running) {}
  void finish(Image& image) override {
    EXPECT_EQ(running_.fetch_add(1), 0);  // one at a time
    // The even ones take longer, so that without the sink's turns the other encoder's odd
    // frame would overtake them.
    if (sequence_ % 2 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(3));
    image.rgba[0] = static_cast<std::uint8_t>(sequence_);
    {
      std::lock_guard lock(mutex_);
      order_.push_back(sequence_);
    }
    running_.fetch_sub(1);
  }

 private:
  int sequence_;
  std::vector<int>& order_;
  std::mutex& mutex_;
  std::atomic<int>& running_;
};

TEST(DeferredFinish, TheSinkFinishesInSubmissionOrderWithTwoEncoders) {
  const fs::path dir = fs::path(SCORPIUS_BINARY_DIR) / "render-test-tmp" / "deferred-sink";
  fs::remove_all(dir);
  FrameSinkOptions options;
  options.dir = dir;
  options.encoderThreads = 2;
  options.fsyncEachFile = false;
  auto sink = FrameSink::create(options);
  ASSERT_TRUE(sink.ok()) << sink.error().message;
  std::vector<int> order;
  std::mutex mutex;
  std::atomic<int> running{0};
  constexpr int kFrames = 24;
  for (int i = 0; i < kFrames; ++i) {
    Image image{64, 48, std::vector<std::uint8_t>(std::size_t{64} * 48 * 4, 255)};
    auto finisher = std::make_unique<RecordingFinisher>(i, order, mutex, running);
    FrameInfo info;
    info.cycle = static_cast<std::uint64_t>(i);
    // Every third frame has nothing to finish: it must still take its turn.
    std::unique_ptr<ImageFinisher> job;
    if (i % 3 != 2) job = std::move(finisher);
    ASSERT_TRUE((*sink)->submit(std::move(image), info, std::move(job)).ok());
  }
  ASSERT_TRUE((*sink)->finish().ok());
  std::vector<int> expected;
  for (int i = 0; i < kFrames; ++i) {
    if (i % 3 != 2) expected.push_back(i);
  }
  EXPECT_EQ(order, expected);
  for (const int i : {0, 1, 2, 22}) {  // the finisher's pixel is in the written file
    auto decoded = decodePng(dir / FrameSink::fileNameFor(static_cast<std::uint64_t>(i)));
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    EXPECT_EQ(decoded->rgba[0], i % 3 == 2 ? 255 : i) << "frame " << i;
  }
}

}  // namespace
}  // namespace scorpius::render::testing
