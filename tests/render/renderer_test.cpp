// Renderer behaviour: bad input gives one clear line, output is deterministic, and the pixels
// put the field where FieldGeometry says (rcssserver3d 0.7.x: 30 x 20 m, penalty area 1.8 x 6).

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/overlay_tessellator.h"
#include "render/renderer.h"
#include "render/scene_labels.h"
#include "test_scenes.h"

namespace scorpius::render::testing {
namespace {

std::string createError(RenderOptions options) {
  auto renderer = Renderer::create(options);
  return renderer.ok() ? std::string("no error") : renderer.error().message;
}

TEST(Renderer, RejectsAbsurdSizesWithOneLine) {
  RenderOptions options = testRenderOptions(CameraKind::TopDown);
  options.width = 0;
  EXPECT_EQ(createError(options), "render: width 0 px is not in 1..16384");
  options.width = 100000;
  EXPECT_EQ(createError(options), "render: width 100000 px is not in 1..16384");
  options.width = 640;
  options.height = -3;
  EXPECT_EQ(createError(options), "render: height -3 px is not in 1..16384");
}

TEST(Renderer, MissingFontNamesTheFile) {
  RenderOptions options = testRenderOptions(CameraKind::TopDown);
  options.fontDir = "/nonexistent/fonts";
  EXPECT_EQ(createError(options), "/nonexistent/fonts/DejaVuSans.ttf: font file not found");
}

TEST(Renderer, MissingModelNamesTheFile) {
  const auto dir = std::filesystem::path(SCORPIUS_BINARY_DIR) / "render-test-empty-assets";
  std::filesystem::create_directories(dir / "models");
  RenderOptions options = testRenderOptions(CameraKind::TopDown);
  options.assetDir = dir;
  EXPECT_EQ(createError(options),
            (dir / "models" / "unit_sphere.obj").string() + ": model file not found");
}

Eigen::Vector3i pixelAt(const Image& image, const Eigen::Vector2f& p) {
  const std::size_t o = image.pixelOffset(static_cast<int>(p.x()), static_cast<int>(p.y()));
  return {image.rgba[o], image.rgba[o + 1], image.rgba[o + 2]};
}

class RendererScene : public ::testing::Test {
 protected:
  void SetUp() override {
    auto created = Renderer::create(testRenderOptions(CameraKind::TopDown));
    ASSERT_TRUE(created.ok()) << created.error().message;
    renderer = std::move(*created);
  }
  Eigen::Vector2f project(const Eigen::Vector3f& world) const {
    const CameraView camera = makeCamera(renderer->options().camera, frame, 1280, 720);
    return *projectToScreen(camera, Viewport{1280, 720}, world);
  }
  std::unique_ptr<Renderer> renderer;
  Frame frame = sphereKickOff();
};

TEST_F(RendererScene, SameFrameGivesIdenticalBytes) {
  auto first = renderer->render(frame, overlaySampler());
  ASSERT_TRUE(first.ok());
  Frame other = frame;
  other.ball.pos_m = Eigen::Vector3d(3.0, 2.0, 0.042);
  ASSERT_TRUE(renderer->render(other, DrawList{}).ok());  // something else in between
  auto second = renderer->render(frame, overlaySampler());
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(first->rgba, second->rgba);
  EXPECT_NE(first->rgba, renderer->render(other, DrawList{})->rgba);
}

// A fixed camera's background is copied from the one saved on its second frame: every frame
// must still be the one a fresh draw gives, and a new camera or field must not reuse it.
TEST_F(RendererScene, SavedBackgroundGivesTheDrawnFrameAndFollowsCameraAndField) {
  const auto renderThrice = [&](const Frame& f) {
    std::vector<std::vector<std::uint8_t>> images;
    for (int i = 0; i < 3; ++i) images.push_back(renderer->render(f, DrawList{})->rgba);
    EXPECT_EQ(images[0], images[1]);  // drawn, drawn and saved
    EXPECT_EQ(images[0], images[2]);  // copied from the saved background
    // With overlays the second frame also bakes the unchanged ground overlays into the saved
    // background (ground_overlays_test.cpp compares that with the first); the third copies it.
    std::vector<std::vector<std::uint8_t>> withOverlays;
    for (int i = 0; i < 3; ++i) withOverlays.push_back(renderer->render(f, overlaySampler())->rgba);
    EXPECT_EQ(withOverlays[1], withOverlays[2]);
    EXPECT_NE(withOverlays[2], images[0]);
    return withOverlays[2];
  };
  const auto topDown = renderThrice(frame);
  Frame smallField = frame;
  smallField.field.length_m = 20.0;  // other markings (the top view also zooms in)
  const auto small = renderThrice(smallField);
  EXPECT_NE(small, topDown);
  renderer->setCamera(CameraKind::Broadcast);
  const auto broadcast = renderThrice(frame);
  EXPECT_NE(broadcast, topDown);
  renderer->setCamera(CameraKind::TopDown);
  EXPECT_EQ(renderThrice(frame), topDown);
}

TEST_F(RendererScene, TopDownPutsMarkingsAndTeamsWhereTheGeometrySays) {
  auto image = renderer->render(frame, DrawList{});
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, 1280);
  EXPECT_EQ(image->height, 720);
  // The penalty area's inner line at x = -15 + 1.8 and the halfway line are painted white.
  for (const Eigen::Vector3f& onLine :
       {Eigen::Vector3f(-13.2f, 1.0f, 0.0f), Eigen::Vector3f(0.0f, 6.0f, 0.0f)}) {
    const Eigen::Vector3i c = pixelAt(*image, project(onLine));
    EXPECT_GT(c.minCoeff(), 200) << onLine.transpose();
  }
  const Eigen::Vector3i grass = pixelAt(*image, project({-12.5f, 1.0f, 0.0f}));
  EXPECT_GT(grass.y(), grass.x() + 40);  // green, 0.7 m inside the penalty area
  // matLeft (0, 0.75, 1) and matRight (1, 0, 0.75): left goalkeeper at (-14, 0), right at (14, 0).
  const Eigen::Vector3i left = pixelAt(*image, project({-14.0f, -0.1f, 0.44f}));
  const Eigen::Vector3i right = pixelAt(*image, project({14.0f, -0.1f, 0.44f}));
  EXPECT_GT(left.z(), left.x() + 80);
  EXPECT_GT(right.x(), right.y() + 80);
}

TEST_F(RendererScene, RendersIntoTheSameImageAgain) {
  Image image;
  ASSERT_TRUE(renderer->renderInto(frame, DrawList{}, image).ok());
  const auto first = image.rgba;
  ASSERT_TRUE(renderer->renderInto(frame, DrawList{}, image).ok());
  EXPECT_EQ(first, image.rgba);
}

TEST(Renderer, MsaaIsRealAndDiffersFromTheDefault) {
  RenderOptions options = testRenderOptions(CameraKind::Broadcast);
  options.width = 320;
  options.height = 180;
  auto plain = Renderer::create(options);
  options.msaa = true;
  auto msaa = Renderer::create(options);
  ASSERT_TRUE(plain.ok() && msaa.ok());
  auto a = (*plain)->render(sphereKickOff(), DrawList{});
  auto b = (*msaa)->render(sphereKickOff(), DrawList{});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(b->width, 320);
  EXPECT_NE(a->rgba, b->rgba);  // edges are smoothed: 4 coverage samples per pixel
  // The saved background is multisampled too: the third frame (copied) equals the first.
  ASSERT_TRUE((*msaa)->render(sphereKickOff(), DrawList{}).ok());
  EXPECT_EQ((*msaa)->render(sphereKickOff(), DrawList{})->rgba, b->rgba);
}

TEST(SceneLabels, ClockIsMinutesAndSecondsOfGameTime) {
  EXPECT_EQ(formatClock(0.0), "00:00");
  EXPECT_EQ(formatClock(6.76), "00:06");  // the fixture's last game time, message 299
  EXPECT_EQ(formatClock(312.46), "05:12");
  EXPECT_EQ(formatClock(600.0), "10:00");  // a 0.7.x half lasts 300 s; extra time keeps counting
}

}  // namespace
}  // namespace scorpius::render::testing
