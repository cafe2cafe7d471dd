// Golden images: every camera on the sphere kick-off scene, and a hand-built DrawList of every
// overlay primitive, each rendered many times in one process (start-up is 130-150 ms).

#include <gtest/gtest.h>

#include "golden_support.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace scorpius::render::testing {
namespace {

std::unique_ptr<Renderer> makeRenderer() {
  auto renderer = Renderer::create(testRenderOptions(CameraKind::Broadcast));
  EXPECT_TRUE(renderer.ok()) << (renderer.ok() ? "" : renderer.error().message);
  return renderer.ok() ? std::move(*renderer) : nullptr;
}

TEST(RenderGolden, SphereKickOffFromEveryCamera) {
  auto renderer = makeRenderer();
  ASSERT_NE(renderer, nullptr);
  const Frame frame = sphereKickOff();
  for (std::size_t i = 0; i < kCameraNames.size(); ++i) {
    SCOPED_TRACE(kCameraNames[i]);
    renderer->setCamera(static_cast<CameraKind>(i));
    auto image = renderer->render(frame, DrawList{});
    ASSERT_TRUE(image.ok()) << image.error().message;
    expectMatchesGolden(*image, "spheres_kickoff_" + std::string(kCameraNames[i]));
  }
}

TEST(RenderGolden, OverlayPrimitives) {
  auto renderer = makeRenderer();
  ASSERT_NE(renderer, nullptr);
  const Frame frame = sphereKickOff();
  for (const CameraKind camera : {CameraKind::TopDown, CameraKind::Broadcast}) {
    SCOPED_TRACE(cameraName(camera));
    renderer->setCamera(camera);
    auto image = renderer->render(frame, overlaySampler());
    ASSERT_TRUE(image.ok()) << image.error().message;
    expectMatchesGolden(*image, "overlays_" + std::string(cameraName(camera)));
  }
}

}  // namespace
}  // namespace scorpius::render::testing
