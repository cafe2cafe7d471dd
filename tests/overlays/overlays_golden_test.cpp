// Golden images: every layer alone, all together, the focus view, and a RoboViz datagram set,
// rendered by the real Renderer (top-down camera, 960x540) over the hand-built scene.

#include <gtest/gtest.h>

#include "golden_support.h"
#include "monitor/roboviz_receiver.h"
#include "overlay_scene.h"
#include "overlays/build_overlays.h"
#include "render/renderer.h"
#include "roboviz_samples.h"

namespace scorpius::overlays::testing {
namespace {

constexpr int kWidth = 960, kHeight = 540;

// tests/golden/overlays/<name>.png; failures as <build>/golden-failures/overlays_<name>_*.png.
const render::testing::GoldenFolder kGoldens{
    std::filesystem::path(SCORPIUS_SOURCE_DIR) / "tests" / "golden" / "overlays", "overlays_"};

class OverlayGolden : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    render::RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.camera = render::CameraKind::TopDown;
    options.assetDir = SCORPIUS_ASSET_DIR;
    auto r = render::Renderer::create(options);
    ASSERT_TRUE(r.ok()) << r.error().message;
    renderer_ = std::move(*r).release();
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }

  static OverlayOptions options(LayerSet layers) {
    OverlayOptions o;
    o.layers = layers;
    o.viewportWidth = kWidth;
    o.viewportHeight = kHeight;
    o.actualBallPath = overlayActualPath();
    return o;
  }
  static void check(const OverlayOptions& o, const RoboVizScene& roboviz, const std::string& name) {
    ASSERT_NE(renderer_, nullptr);
    const auto traces = overlayTraces();
    const Frame frame = overlayFrame();
    const render::DrawList list = buildOverlays(frame, traces, roboviz, o, defaultTheme());
    auto image = renderer_->render(frame, list);
    ASSERT_TRUE(image.ok()) << image.error().message;
    render::testing::expectMatchesGolden(*image, name, kGoldens);
  }

  static render::Renderer* renderer_;
};
render::Renderer* OverlayGolden::renderer_ = nullptr;

TEST_F(OverlayGolden, EachLayerAloneWithItsLegend) {
  for (const Layer layer : kAllLayers) {
    if (layer == Layer::RoboViz || layer == Layer::Focus || layer == Layer::Legend) continue;
    SCOPED_TRACE(layerName(layer));
    check(options(LayerSet::only(layer).with(Layer::Legend)), {}, std::string(layerName(layer)));
  }
}

TEST_F(OverlayGolden, AllLayersTogether) {
  check(options(LayerSet::all()), {}, "all");
}

TEST_F(OverlayGolden, FocusOnLeftTen) {
  OverlayOptions o = options(LayerSet::all());
  o.focusUnum = 10;
  o.focusSide = Side::Left;
  check(o, {}, "focus_left10");
}

// At 640x360 the text cannot shrink with the frame (it would stop being legible), so the panels
// must make room for it: nothing may overlap (build_overlays_test checks the boxes).
TEST_F(OverlayGolden, AllLayersAt640x360) {
  render::RenderOptions ro;
  ro.width = 640;
  ro.height = 360;
  ro.camera = render::CameraKind::TopDown;
  ro.assetDir = SCORPIUS_ASSET_DIR;
  auto renderer = render::Renderer::create(ro);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  OverlayOptions o;
  o.viewportWidth = 640;
  o.viewportHeight = 360;
  o.actualBallPath = overlayActualPath();
  const Frame frame = overlayFrame();
  const render::DrawList list = buildOverlays(frame, overlayTraces(), {}, o, defaultTheme());
  auto image = (*renderer)->render(frame, list);
  ASSERT_TRUE(image.ok()) << image.error().message;
  render::testing::expectMatchesGolden(*image, "all_640x360", kGoldens);
}

TEST_F(OverlayGolden, RoboVizDatagramSet) {
  auto receiver = cli::RoboVizReceiver::open({"127.0.0.1", 0});
  ASSERT_TRUE(receiver.ok());
  for (const Bytes& d : everyShapeDatagrams()) receiver->feed(d);
  receiver->feed(referenceTriangle());  // in set L.01.cone: never swapped, so never drawn
  EXPECT_EQ(receiver->counters().droppedDatagrams, 0U);
  const RoboVizScene scene = receiver->snapshot();
  EXPECT_EQ(scene.shapes.size(), 15U);  // 10 in L.07.*, 5 in L.10.*
  EXPECT_EQ(scene.agentTexts.size(), 2U);
  check(options(LayerSet::only(Layer::RoboViz)), scene, "roboviz");
}

}  // namespace
}  // namespace scorpius::overlays::testing
