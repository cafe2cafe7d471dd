// Nao goldens from the real capture (fixtures README 1.2): message 120 holds six Nao robots
// (three per side) standing in BeforeKickOff after their beams; message 299 is the last one,
// in PlayOn at game time 6.76 with the score 2:1 set by the trainer.

#include <gtest/gtest.h>

#include <map>

#include "golden_support.h"
#include "protocol/capture_reader.h"
#include "protocol/monitor_decoder.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace scorpius::render::testing {
namespace {

std::map<std::uint64_t, Frame> framesAt(const std::vector<std::uint64_t>& wanted) {
  auto capture = protocol::readMonitorCapture(std::string(SCORPIUS_FIXTURE_DIR) +
                                              "/rcssserver3d-monitor-sample.txt");
  EXPECT_TRUE(capture.ok()) << (capture.ok() ? "" : capture.error().message);
  std::map<std::uint64_t, Frame> frames;
  if (!capture.ok()) return frames;
  protocol::MonitorDecoder decoder;
  for (const auto& message : capture->messages) {
    const Status decoded = decoder.decode(message.payload);
    EXPECT_TRUE(decoded.ok()) << message.index << ": "
                              << (decoded.ok() ? "" : decoded.error().message);
    for (const std::uint64_t index : wanted) {
      if (message.index == index) frames[index] = decoder.frame();
    }
  }
  return frames;
}

TEST(RenderGolden, NaoRobotsFromTheRealCapture) {
  const auto frames = framesAt({120, 299});
  ASSERT_EQ(frames.size(), 2U);
  const Frame& before = frames.at(120);
  ASSERT_EQ(before.players.size(), 6U);
  EXPECT_EQ(before.players[0].kind, BodyKind::Nao);
  EXPECT_EQ(before.game.playMode, PlayMode::BeforeKickOff);
  EXPECT_EQ(frames.at(299).game.scoreLeft, 2);
  auto renderer = Renderer::create(testRenderOptions(CameraKind::Broadcast));
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  for (const auto& [index, frame] : frames) {
    for (const CameraKind camera : {CameraKind::TopDown, CameraKind::Broadcast,
                                    CameraKind::BehindLeftGoal, CameraKind::BallFollow}) {
      SCOPED_TRACE(std::to_string(index) + " " + std::string(cameraName(camera)));
      (*renderer)->setCamera(camera);
      auto image = (*renderer)->render(frame, DrawList{});
      ASSERT_TRUE(image.ok()) << image.error().message;
      expectMatchesGolden(
          *image, "nao_msg" + std::to_string(index) + "_" + std::string(cameraName(camera)));
    }
  }
}

}  // namespace
}  // namespace scorpius::render::testing
