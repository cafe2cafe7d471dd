// Ground overlays baked into the still-camera background (render/ground_overlays.h) when GL
// draws them (RenderOptions::cpuScreenOverlays off, or msaa): which commands form the ground
// prefix, and what the renderer draws once they are baked: the same overlay pixels as drawing
// them after the players, except that players stand over them and that lines at grazing
// angles are whole (no depth fight with the grass); a change of any ground command is drawn
// at once. The CPU's ground overlays, the default, are tested in cpu_ground_test.cpp.

#include <gtest/gtest.h>

#include "render/ground_overlays.h"
#include "render/overlay_tessellator.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace scorpius::render {
namespace {

using testing::overlaySampler;
using testing::sphereKickOff;
using V = Eigen::Vector3d;

// The GL path, which bakes: the CPU path (the default) never does.
RenderOptions testRenderOptions(CameraKind camera) {
  RenderOptions options = testing::testRenderOptions(camera);
  options.cpuScreenOverlays = false;
  return options;
}

DrawList mixedList() {
  DrawList list;
  list.setLayer(20);
  list.setSpace(Space::World);
  list.addLine(V(0, 0, 0.5), V(1, 0, 0.5), {});  // raised: ends the prefix (layer 20)
  list.addDisc(V(3, 0, 0), 0.5, {});             // on the ground but after the raised line
  list.setLayer(10);
  list.addConvexPolyFilled({V(0, 0, 0), V(2, 0, 0), V(2, 1, 0)}, {});
  list.addText(V(0, 0, 0), "label", {});  // world text is drawn in the screen pass
  list.setSpace(Space::Screen);
  list.addDisc(V(10, 10, 0), 4, {});
  list.setSpace(Space::World);
  list.addCone(V(1, 1, 0), 0.0, 0.3, 4.0, {});
  return list;
}

TEST(GroundPrefix, EndsAtTheFirstRaisedWorldShapeInDrawOrder) {
  const DrawList list = mixedList();
  const GroundPrefix prefix = findGroundPrefix(list);
  ASSERT_EQ(prefix.ordered.size(), 6U);
  // Layer 10 first (poly, text, screen disc, cone), then layer 20 (line, disc).
  EXPECT_TRUE(std::holds_alternative<ConvexPolyFilled>(prefix.ordered[0]->shape));
  EXPECT_TRUE(std::holds_alternative<Line>(prefix.ordered[4]->shape));
  EXPECT_EQ(prefix.ground, (std::vector<std::size_t>{0, 3}));  // the poly and the cone
}

TEST(GroundPrefix, CountsTheCommandsEqualToThePreviousFrame) {
  const DrawList list = mixedList();
  const GroundPrefix prefix = findGroundPrefix(list);
  std::vector<DrawCmd> previous = groundCopies(prefix, 2);
  EXPECT_EQ(commonGroundCount(prefix, previous), 2U);
  previous[1].source.check = "another label";  // the source does not change a drawing
  EXPECT_EQ(commonGroundCount(prefix, previous), 2U);
  std::get<Cone>(previous[1].shape).length = 4.5;
  EXPECT_EQ(commonGroundCount(prefix, previous), 1U);
  previous[0].rgba.a = 0.5f;
  EXPECT_EQ(commonGroundCount(prefix, previous), 0U);
  EXPECT_EQ(commonGroundCount(prefix, {}), 0U);
}

int differingPixels(const Image& a, const Image& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] ||
        a.rgba[i + 2] != b.rgba[i + 2]) {
      ++n;
    }
  }
  return n;
}

Eigen::Vector3i pixel(const Image& image, const Eigen::Vector2f& at) {
  const std::size_t o = image.pixelOffset(static_cast<int>(at.x()), static_cast<int>(at.y()));
  return {image.rgba[o], image.rgba[o + 1], image.rgba[o + 2]};
}

// The top view looks straight down, so no overlay fragment fails the depth test today: the
// baked frame must be the drawn one, pixel for pixel (every overlay kind, both spaces).
TEST(GroundBackground, BakedOverlaysGiveTheDrawnFrameSeenFromAbove) {
  auto renderer = Renderer::create(testRenderOptions(CameraKind::TopDown));
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const Frame frame = sphereKickOff();
  auto drawn = (*renderer)->render(frame, overlaySampler());   // first frame: nothing saved
  auto baked = (*renderer)->render(frame, overlaySampler());   // baked and saved
  auto copied = (*renderer)->render(frame, overlaySampler());  // copied
  ASSERT_TRUE(drawn.ok() && baked.ok() && copied.ok());
  EXPECT_EQ(differingPixels(*drawn, *baked), 0);
  EXPECT_EQ(baked->rgba, copied->rgba);
}

// A changed ground command is drawn in the very next frame: the frames after a change equal
// those of a renderer that only ever saw the new list.
TEST(GroundBackground, AChangedGroundCommandIsDrawnAtOnce) {
  auto renderer = Renderer::create(testRenderOptions(CameraKind::Broadcast));
  auto fresh = Renderer::create(testRenderOptions(CameraKind::Broadcast));
  ASSERT_TRUE(renderer.ok() && fresh.ok());
  const Frame frame = sphereKickOff();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE((*renderer)->render(frame, overlaySampler()).ok());
  DrawList moved;
  moved.setSpace(Space::World);
  moved.addConvexPolyFilled({V(-12, -8, 0), V(-4, -8, 0), V(-4, -3, 0), V(-12, -3, 0)},
                            {0.3f, 0.3f, 1.0f, 0.25f});
  moved.append(overlaySampler());  // a new first command: nothing baked matches any more
  auto first = (*renderer)->render(frame, moved);
  auto freshFirst = (*fresh)->render(frame, moved);
  ASSERT_TRUE(first.ok() && freshFirst.ok());
  EXPECT_EQ(first->rgba, freshFirst->rgba);
  auto second = (*renderer)->render(frame, moved);
  auto freshSecond = (*fresh)->render(frame, moved);
  ASSERT_TRUE(second.ok() && freshSecond.ok());
  EXPECT_EQ(second->rgba, freshSecond->rgba);
  EXPECT_NE(second->rgba, first->rgba);  // this one holds the baked overlays
}

// From the broadcast camera, today's pass draws a ground overlay under a player's feet and
// loses fragments of thin lines to the grass depth; baked, the player stands over a filled
// area with its own colours and the changed pixels are few.
TEST(GroundBackground, PlayersStandOverBakedAreas) {
  const RenderOptions options = testRenderOptions(CameraKind::Broadcast);
  auto renderer = Renderer::create(options);
  auto plain = Renderer::create(options);
  ASSERT_TRUE(renderer.ok() && plain.ok());
  const Frame frame = sphereKickOff();
  const Eigen::Vector3d at = frame.players.front().pos_m;
  DrawList area;
  area.setSpace(Space::World);
  area.addConvexPolyFilled({V(at.x() - 2, at.y() - 2, 0), V(at.x() + 2, at.y() - 2, 0),
                            V(at.x() + 2, at.y() + 2, 0), V(at.x() - 2, at.y() + 2, 0)},
                           {1.0f, 0.0f, 1.0f, 0.6f});
  auto drawn = (*renderer)->render(frame, area);
  auto baked = (*renderer)->render(frame, area);
  auto none = (*plain)->render(frame, DrawList{});
  ASSERT_TRUE(drawn.ok() && baked.ok() && none.ok());
  const CameraView camera = makeCamera(options.camera, frame, options.width, options.height);
  const Viewport viewport{options.width, options.height};
  const auto body = projectToScreen(camera, viewport, at.cast<float>());  // sphere centre
  const auto grass = projectToScreen(camera, viewport, (at + V(1.5, 1.5, 0)).cast<float>());
  ASSERT_TRUE(body && grass);
  EXPECT_EQ(pixel(*baked, *body), pixel(*none, *body));    // the player, untinted
  EXPECT_NE(pixel(*baked, *grass), pixel(*none, *grass));  // the area on the grass
  EXPECT_EQ(pixel(*baked, *grass), pixel(*drawn, *grass));
  EXPECT_LT(differingPixels(*drawn, *baked), 2000);  // feet and depth-fight seams only
}

}  // namespace
}  // namespace scorpius::render
