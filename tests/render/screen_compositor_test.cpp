// The CPU screen compositor (render/screen_compositor.h) against llvmpipe itself: the same
// frame rendered with the screen overlays drawn by GL and blended on the CPU must match, for
// panels on whole and on half pixels (where the fill rule decides), text of every size and
// colour, discs and cones; a screen line, which only GL draws, sends the whole pass to GL.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "render/renderer.h"
#include "test_scenes.h"

namespace scorpius::render::testing {
namespace {

using V = Eigen::Vector3d;

std::unique_ptr<Renderer> makeRenderer(bool cpu) {
  return makeTestRenderer(CameraKind::TopDown, cpu);
}

Image renderWith(Renderer& renderer, const Frame& frame, const DrawList& list, CameraKind camera) {
  renderer.setCamera(camera);
  auto image = renderer.render(frame, list);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image.ok() ? *image : Image{};
}

struct Difference {
  int pixels = 0;    // pixels with any channel different
  int maxDelta = 0;  // largest channel difference
};

Difference differenceOf(const Image& a, const Image& b) {
  Difference d;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int delta = 0;
    for (std::size_t c = 0; c < 3; ++c)
      delta = std::max(delta, std::abs(a.rgba[i + c] - b.rgba[i + c]));
    d.pixels += delta > 0 ? 1 : 0;
    d.maxDelta = std::max(d.maxDelta, delta);
  }
  return d;
}

// Screen panels as the overlay layers draw them: rectangles on whole, half and odd fractions
// of pixels, bars, text in the theme's colours at 11-15 px (regular and bold), a disc, a cone.
DrawList screenPanels() {
  DrawList list;
  list.setSpace(Space::Screen);
  list.setLayer(3);
  list.addConvexPolyFilled({V(10, 10, 0), V(260, 10, 0), V(260, 122, 0), V(10, 122, 0)},
                           {0.05f, 0.07f, 0.1f, 0.72f});
  list.addConvexPolyFilled(
      {V(20.5, 30.5, 0), V(120.5, 30.5, 0), V(120.5, 42.5, 0), V(20.5, 42.5, 0)},
      {1.0f, 1.0f, 1.0f, 0.15f});
  list.addConvexPolyFilled(
      {V(20.25, 50.7, 0), V(97.3, 50.7, 0), V(97.3, 61.9, 0), V(20.25, 61.9, 0)},
      {0.0f, 0.75f, 1.0f, 1.0f});
  list.addConvexPolyFilled({V(140, 40, 0), V(200, 70, 0), V(150, 110, 0)},
                           {0.9f, 0.3f, 0.2f, 0.5f});
  list.addDisc(V(230, 60, 0), 6.0, {0.3f, 0.9f, 0.3f, 1.0f});
  list.addCone(V(230, 100, 0), 0.5, 0.4, 25.0, {1.0f, 0.85f, 0.1f, 0.35f});
  const Rgba colours[] = {{1, 1, 1, 1},
                          {0.3f, 0.9f, 0.3f, 1},
                          {1.0f, 0.35f, 0.2f, 0.9f},
                          {1.0f, 0.95f, 0.3f, 1},
                          {0.75f, 0.75f, 0.75f, 0.6f}};
  for (int i = 0; i < 5; ++i) {
    const double y = 140.5 + 24.0 * i;
    list.addConvexPolyFilled(
        {V(10, y - 10, 0), V(300, y - 10, 0), V(300, y + 10, 0), V(10, y + 10, 0)},
        {0.05f, 0.07f, 0.1f, 0.72f});
    list.addText(V(16, y, 0), "Careful 0.80 GoodToGoal ball: ours (1) Wq", colours[i],
                 11.0f + static_cast<float>(i), TextAnchor::Left, i % 2 == 1);
  }
  list.setSpace(Space::World);  // a world label: its glyphs are screen quads too
  list.addText(V(3, -2, 0), "H7 Position", {0.0f, 0.75f, 1.0f, 1.0f}, 11.0f, TextAnchor::Top);
  return list;
}

TEST(ScreenCompositor, MatchesLlvmpipeForPanelsTextDiscsAndCones) {
  const Frame frame = sphereKickOff();
  const auto glRenderer = makeRenderer(false), cpuRenderer = makeRenderer(true);
  ASSERT_TRUE(glRenderer && cpuRenderer);
  for (const CameraKind camera : {CameraKind::Broadcast, CameraKind::TopDown}) {
    const DrawList list = screenPanels();
    const Image gl = renderWith(*glRenderer, frame, list, camera);
    const Image cpu = renderWith(*cpuRenderer, frame, list, camera);
    EXPECT_TRUE(cpuRenderer->lastScreenOverlaysOnCpu());
    EXPECT_FALSE(glRenderer->lastScreenOverlaysOnCpu());
    const Image none = renderWith(*cpuRenderer, frame, {}, camera);
    // The panels are really drawn (tens of thousands of pixels change) ...
    EXPECT_GT(differenceOf(none, gl).pixels, 20000);
    // ... and the CPU draws the same ones.
    const Difference d = differenceOf(gl, cpu);

    EXPECT_LE(d.maxDelta, 1) << "pixels differing: " << d.pixels;
    EXPECT_LE(d.pixels, 200) << "max delta " << d.maxDelta;
  }
}

TEST(ScreenCompositor, ScreenLineLeavesThePassToGlBitForBit) {
  const Frame frame = sphereKickOff();
  DrawList list = screenPanels();
  list.setSpace(Space::Screen);
  list.addLine(V(20, 300, 0), V(200, 310, 0), {1, 1, 0, 1}, 3.0f);
  const auto glRenderer = makeRenderer(false), cpuRenderer = makeRenderer(true);
  ASSERT_TRUE(glRenderer && cpuRenderer);
  const Image gl = renderWith(*glRenderer, frame, list, CameraKind::TopDown);
  const Image cpu = renderWith(*cpuRenderer, frame, list, CameraKind::TopDown);
  EXPECT_FALSE(cpuRenderer->lastScreenOverlaysOnCpu());
  EXPECT_EQ(gl.rgba, cpu.rgba);
}

}  // namespace
}  // namespace scorpius::render::testing
