// Tessellation: each primitive becomes the vertices its meaning demands, in layer order.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/overlay_tessellator.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace scorpius::render {
namespace {

using V = Eigen::Vector3d;

class Tessellation : public ::testing::Test {
 protected:
  void SetUp() override {
    // Text needs the glyph atlas, which needs a GL context: a small renderer provides one.
    RenderOptions options = testing::testRenderOptions(CameraKind::TopDown);
    options.width = 64;
    options.height = 36;
    auto created = Renderer::create(options);
    ASSERT_TRUE(created.ok()) << created.error().message;
    renderer = std::move(*created);
    auto atlas = FontAtlas::create(options.fontDir);
    ASSERT_TRUE(atlas.ok());
    fonts = std::move(*atlas);
    camera = makeCamera(CameraKind::TopDown, testing::sphereKickOff(), 1280, 720);
  }
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<FontAtlas> fonts;
  CameraView camera;
  VertexBatch batch;
};

TEST_F(Tessellation, ConeFanSpansItsAngleAtItsLength) {
  DrawList list;
  list.addCone(V(2, 1, 0), std::numbers::pi / 2, 0.3, 5.0, {1, 1, 0, 0.5f});
  tessellateOverlays(list, camera, {1280, 720}, *fonts, batch);
  ASSERT_EQ(batch.ranges().size(), 1U);
  EXPECT_EQ(batch.ranges()[0].mode, static_cast<GLenum>(GL_TRIANGLES));  // the fan as a list
  const auto& v = batch.vertices(Space::World);
  ASSERT_EQ(v.size() % 3, 0U);
  for (std::size_t i = 0; i < v.size(); i += 3) {  // every triangle starts at the apex
    EXPECT_FLOAT_EQ(v[i].x, 2.0f);
    EXPECT_FLOAT_EQ(v[i].y, 1.0f);
    EXPECT_FLOAT_EQ(v[i].z, kOverlayLift_m);  // ground overlays sit 1 cm above the grass
  }
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (i % 3 == 0) continue;
    const double dx = v[i].x - 2.0, dy = v[i].y - 1.0;
    EXPECT_NEAR(std::hypot(dx, dy), 5.0, 1e-5);
    EXPECT_LE(std::abs(std::atan2(dy, dx) - std::numbers::pi / 2), 0.3 + 1e-6);
  }
  EXPECT_NEAR(std::atan2(v[1].y - 1.0, v[1].x - 2.0), std::numbers::pi / 2 - 0.3, 1e-6);
}

TEST_F(Tessellation, LayersDrawInAscendingOrderWithTheirWidths) {
  DrawList list;
  list.setLayer(5);
  list.addLine(V(0, 0, 0), V(1, 0, 0), {1, 0, 0, 1}, 4.0f);
  list.setLayer(1);
  list.addDisc(V(0, 0, 0), 2.0, {0, 1, 0, 1}, false, 2.5f);
  tessellateOverlays(list, camera, {1280, 720}, *fonts, batch);
  ASSERT_EQ(batch.ranges().size(), 2U);
  EXPECT_EQ(batch.ranges()[0].mode, static_cast<GLenum>(GL_LINES));  // layer 1 first
  EXPECT_FLOAT_EQ(batch.ranges()[0].lineWidth_px, 2.5f);
  EXPECT_EQ(batch.ranges()[0].count % 2, 0);  // the outline as closed segments
  EXPECT_EQ(batch.ranges()[1].mode, static_cast<GLenum>(GL_LINES));
  EXPECT_FLOAT_EQ(batch.ranges()[1].lineWidth_px, 4.0f);
}

TEST_F(Tessellation, ConsecutiveCommandsOfOneStyleShareADrawCall) {
  DrawList list;
  list.addDisc(V(0, 0, 0), 1.0, {1, 0, 0, 0.5f});
  list.addCone(V(1, 0, 0), 0.0, 0.4, 3.0, {0, 1, 0, 0.5f});
  list.addLine(V(0, 0, 0), V(1, 0, 0), {1, 1, 1, 1}, 2.0f);
  list.addPolyline({V(0, 0, 0), V(1, 1, 0), V(2, 0, 0)}, {1, 1, 1, 1}, 2.0f);
  list.addLine(V(0, 0, 0), V(1, 0, 0), {1, 1, 1, 1}, 3.0f);  // another width: a new draw
  list.addConvexPolyFilled({V(0, 0, 0), V(1, 0, 0), V(1, 1, 0)}, {0, 0, 1, 0.5f});
  tessellateOverlays(list, camera, {1280, 720}, *fonts, batch);
  ASSERT_EQ(batch.ranges().size(), 4U);
  EXPECT_EQ(batch.ranges()[0].mode, static_cast<GLenum>(GL_TRIANGLES));  // disc + cone
  EXPECT_EQ(batch.ranges()[1].mode, static_cast<GLenum>(GL_LINES));      // line + polyline
  EXPECT_EQ(batch.ranges()[1].count, 2 + 4);
  EXPECT_FLOAT_EQ(batch.ranges()[2].lineWidth_px, 3.0f);
  EXPECT_EQ(batch.ranges()[3].count, 3);  // drawn after the lines, as listed
}

// World and screen ranges are drawn in separate passes, so a screen label between two world
// outlines (the areas layer: outline, label, outline, label...) must not split either pass.
TEST_F(Tessellation, ScreenCommandsInBetweenDoNotSplitWorldRanges) {
  DrawList list;
  for (int i = 0; i < 3; ++i) {
    list.setSpace(Space::World);
    list.addLine(V(i, 0, 0), V(i, 1, 0), {1, 1, 1, 1}, 1.5f);
    list.setSpace(Space::Screen);
    list.addText(V(10.0 * i, 10, 0), "7", {1, 1, 1, 1}, 12.0f);
  }
  list.setSpace(Space::World);
  list.addDisc(V(0, 0, 0), 1.0, {1, 0, 0, 0.5f});            // triangles: a new world range
  list.addLine(V(0, 0, 0), V(2, 0, 0), {1, 1, 1, 1}, 1.5f);  // after the disc: another one
  tessellateOverlays(list, camera, {1280, 720}, *fonts, batch);
  ASSERT_EQ(batch.ranges().size(), 4U);
  const auto& r = batch.ranges();
  EXPECT_EQ(r[0].space, Space::World);
  EXPECT_EQ(r[0].count, 3 * 2);  // the three lines, one draw call
  EXPECT_EQ(r[1].space, Space::Screen);
  EXPECT_EQ(r[1].count, 3 * 6);  // the three labels, one draw call
  EXPECT_EQ(r[2].mode, static_cast<GLenum>(GL_TRIANGLES));
  EXPECT_EQ(r[3].mode, static_cast<GLenum>(GL_LINES));
  EXPECT_EQ(r[3].first, 3 * 2 + r[2].count);  // world vertices in command order
  EXPECT_EQ(batch.vertices(Space::Screen).size(), 3U * 6U);
  // The first line's vertices come first, the disc's hub right after the three lines.
  EXPECT_FLOAT_EQ(batch.vertices(Space::World)[0].x, 0.0f);
  EXPECT_FLOAT_EQ(batch.vertices(Space::World)[4].x, 2.0f);
}

TEST_F(Tessellation, WorldCirclesGetAsManySegmentsAsTheyArePixelsInRadius) {
  const auto segmentsOf = [&](double radius_m) {
    DrawList list;
    list.addDisc(V(0, 0, 0), radius_m, {1, 1, 1, 1}, false, 1.0f);
    batch.clear();
    tessellateOverlays(list, camera, {1280, 720}, *fonts, batch);
    return batch.ranges().at(0).count / 2;
  };
  const double pxPerMetre = camera.pixelsPerMetreAtUnitDistance;  // top view: orthographic
  EXPECT_EQ(segmentsOf(4.0 / pxPerMetre), 12);   // a 4 px ring still looks round with 12
  EXPECT_EQ(segmentsOf(30.0 / pxPerMetre), 30);  // one segment per pixel of radius
  EXPECT_EQ(segmentsOf(9.15), 48);               // the centre circle size: the old fixed 48
}

TEST_F(Tessellation, CentredTextIsCentredOnItsAnchor) {
  DrawList list;
  list.setSpace(Space::Screen);
  list.addText(V(400, 300, 0), "Goal", {1, 1, 1, 1}, 20.0f, TextAnchor::Centre);
  tessellateOverlays(list, camera, {1280, 720}, *fonts, batch);
  ASSERT_EQ(batch.vertices(Space::Screen).size(), 4U * 6U);  // one quad per glyph
  EXPECT_TRUE(batch.vertices(Space::World).empty());
  float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
  for (const auto& v : batch.vertices(Space::Screen)) {
    minX = std::min(minX, v.x), maxX = std::max(maxX, v.x);
    minY = std::min(minY, v.y), maxY = std::max(maxY, v.y);
  }
  EXPECT_NEAR((minX + maxX) / 2, 400.0f, 2.0f);
  EXPECT_NEAR((minY + maxY) / 2, 300.0f, 4.0f);
  EXPECT_EQ(batch.ranges()[0].space, Space::Screen);
}

TEST_F(Tessellation, WorldTextIsPlacedAtItsProjectedPoint) {
  DrawList list;
  list.addText(V(0, 0, 0), "o", {1, 1, 1, 1}, 14.0f, TextAnchor::Centre);
  tessellateOverlays(list, camera, {1280, 720}, *fonts, batch);
  const auto centre = projectToScreen(camera, {1280, 720}, Eigen::Vector3f::Zero());
  ASSERT_TRUE(centre);
  ASSERT_FALSE(batch.vertices(Space::Screen).empty());
  EXPECT_NEAR(batch.vertices(Space::Screen)[0].x, centre->x(), 8.0f);
  EXPECT_EQ(batch.ranges()[0].space, Space::Screen);
}

}  // namespace
}  // namespace scorpius::render
