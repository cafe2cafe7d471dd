// The ground overlays blended on the CPU (RenderOptions::cpuScreenOverlays, the default):
// projected and rasterised by the screen compositor over the pixels that are still bare
// field after GL drew everything else. Checked against llvmpipe drawing the same lists (the
// GL path, cpuScreenOverlays off): filled shapes cover the same pixels, lines the pixels of
// GL's wide lines but for their ends and ties, players stand over the overlays as over baked
// ones, frames stay opaque, a ground shape GL would have to clip goes back to GL whole, and
// ground overlays that hold still are baked as on the GL path.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "render/overlay_tessellator.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace scorpius::render::testing {
namespace {

using V = Eigen::Vector3d;

std::unique_ptr<Renderer> makeRenderer(CameraKind camera, bool cpu, int width = 1280,
                                       int height = 720) {
  return makeTestRenderer(camera, cpu, width, height);
}

Image renderOnce(Renderer& renderer, const Frame& frame, const DrawList& list) {
  auto image = renderer.render(frame, list);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image.ok() ? *image : Image{};
}

// Pixels whose colour differs by more than `tolerance` levels in some channel.
int differingPixels(const Image& a, const Image& b, int tolerance = 0) {
  int n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (std::abs(a.rgba[i + c] - b.rgba[i + c]) > tolerance) {
        ++n;
        break;
      }
    }
  }
  return n;
}

// Translucent filled shapes flat on the grass, away from the players of the kick-off.
DrawList filledGround() {
  DrawList list;
  list.setSpace(Space::World);
  list.addConvexPolyFilled({V(-12.3, -8.1, 0), V(-4.2, -8.6, 0), V(-4.7, -3.3, 0)},
                           {0.2f, 0.4f, 1.0f, 0.35f});
  list.addConvexPolyFilled({V(3.1, -9.2, 0), V(9.4, -9.2, 0), V(9.4, -5.6, 0), V(3.1, -5.6, 0)},
                           {1.0f, 0.3f, 0.8f, 0.25f});
  list.addDisc(V(6.2, 7.3, 0), 1.4, {1.0f, 0.9f, 0.1f, 0.5f});
  list.addCone(V(-7.0, 6.0, 0), 0.4, 0.35, 5.0, {0.1f, 1.0f, 0.3f, 0.3f});
  return list;
}

DrawList groundLines(float width_px) {
  DrawList list;
  list.setSpace(Space::World);
  list.addLine(V(-13.0, -9.0, 0), V(-2.0, -7.3, 0), {1.0f, 1.0f, 1.0f, 0.9f}, width_px);
  list.addLine(V(2.2, -9.5, 0), V(4.1, -2.0, 0), {1.0f, 0.2f, 0.2f, 0.8f}, width_px);
  list.addPolyline({V(5.0, 4.0, 0), V(11.0, 4.5, 0), V(12.0, 8.5, 0)}, {0.2f, 0.6f, 1.0f, 0.7f},
                   width_px, true);
  list.addDisc(V(-6.0, 6.5, 0), 1.2, {1.0f, 1.0f, 0.0f, 0.8f}, false, width_px);
  return list;
}

int tintedPixels(const Image& with, const Image& without) {
  return differingPixels(with, without);
}

// Triangles are rasterised by the same rules on both sides; only the projection's last bits
// differ (the CPU projects in float like the vertex shader, not with its instructions), so a
// pixel centre on an edge may fall either way.
TEST(CpuGround, FilledShapesCoverTheSamePixelsAsGl) {
  const auto cpu = makeRenderer(CameraKind::TopDown, true);
  const auto gl = makeRenderer(CameraKind::TopDown, false);
  ASSERT_TRUE(cpu && gl);
  const Frame frame = sphereKickOff();
  const Image plain = renderOnce(*gl, frame, DrawList{});
  const Image onGl = renderOnce(*gl, frame, filledGround());
  const Image onCpu = renderOnce(*cpu, frame, filledGround());
  const int tinted = tintedPixels(onGl, plain);
  ASSERT_GT(tinted, 20000);  // the shapes are drawn
  EXPECT_LE(differingPixels(onCpu, onGl), 20);
}

// The ground pass takes the read-back bands in chunks of 128 rows: at a height that is a
// multiple of neither 16 nor 128 the last, short chunk is drawn too (the shapes reach the
// bottom rows of this camera's view).
TEST(CpuGround, AnImageOfOddHeightGetsEveryRow) {
  for (const auto& [width, height] : {std::pair{1000, 563}, std::pair{1283, 731}}) {
    const auto cpu = makeRenderer(CameraKind::TopDown, true, width, height);
    const auto gl = makeRenderer(CameraKind::TopDown, false, width, height);
    ASSERT_TRUE(cpu && gl);
    const Frame frame = sphereKickOff();
    DrawList list = filledGround();
    list.addConvexPolyFilled({V(-15, -10, 0), V(15, -10, 0), V(15, 10, 0), V(-15, 10, 0)},
                             {0.9f, 0.9f, 0.9f, 0.2f});  // the whole field, to its last row
    const Image onGl = renderOnce(*gl, frame, list);
    const Image onCpu = renderOnce(*cpu, frame, list);
    // The CPU tinted rows of the last, short chunk.
    Image bare = renderOnce(*cpu, frame, DrawList{});
    Image tail = onCpu;
    const std::size_t lastChunk = static_cast<std::size_t>(height / 128 * 128) * width * 4;
    std::fill(bare.rgba.begin(), bare.rgba.begin() + static_cast<std::ptrdiff_t>(lastChunk), 0);
    std::fill(tail.rgba.begin(), tail.rgba.begin() + static_cast<std::ptrdiff_t>(lastChunk), 0);
    EXPECT_GT(differingPixels(tail, bare), 1000) << width << "x" << height;
    EXPECT_LE(differingPixels(onCpu, onGl), 40) << width << "x" << height;
  }
}

// Ribbons of the rounded width across the minor axis, as GL's wide lines; what differs is
// the ends (GL's diamond rule) and ties on pixel centres.
TEST(CpuGround, LinesCoverThePixelsOfGlWideLines) {
  const Frame frame = sphereKickOff();
  for (const float width : {1.0f, 1.5f, 3.0f}) {
    const auto cpu = makeRenderer(CameraKind::TopDown, true);
    const auto gl = makeRenderer(CameraKind::TopDown, false);
    ASSERT_TRUE(cpu && gl);
    const Image plain = renderOnce(*gl, frame, DrawList{});
    const Image onGl = renderOnce(*gl, frame, groundLines(width));
    const Image onCpu = renderOnce(*cpu, frame, groundLines(width));
    const int line = tintedPixels(onGl, plain);
    ASSERT_GT(line, 500) << width;
    EXPECT_LE(differingPixels(onCpu, onGl), line / 20) << width;  // at most 5 %
  }
}

// From the broadcast camera an area under a midfielder's feet: the player is drawn whole over
// it, the grass around is tinted as GL tints it when the area is baked in the background.
// (Near a goal the net's translucent strands would differ: GL draws them over a baked area,
// the CPU leaves the pixels GL drew a strand on untinted.)
TEST(CpuGround, PlayersStandOverGroundOverlays) {
  const auto cpu = makeRenderer(CameraKind::Broadcast, true);
  const auto gl = makeRenderer(CameraKind::Broadcast, false);
  ASSERT_TRUE(cpu && gl);
  const Frame frame = sphereKickOff();
  const Eigen::Vector3d at = frame.players.at(6).pos_m;
  ASSERT_LT(std::abs(at.x()), 8.0);  // well away from both goals
  DrawList area;
  area.setSpace(Space::World);
  area.addConvexPolyFilled({V(at.x() - 2, at.y() - 2, 0), V(at.x() + 2, at.y() - 2, 0),
                            V(at.x() + 2, at.y() + 2, 0), V(at.x() - 2, at.y() + 2, 0)},
                           {1.0f, 0.0f, 1.0f, 0.6f});
  const Image none = renderOnce(*cpu, frame, DrawList{});
  const Image onCpu = renderOnce(*cpu, frame, area);
  renderOnce(*gl, frame, area);
  const Image baked = renderOnce(*gl, frame, area);  // the second frame of a still camera
  const RenderOptions options = testRenderOptions(CameraKind::Broadcast);
  const CameraView camera = makeCamera(options.camera, frame, options.width, options.height);
  const Viewport viewport{options.width, options.height};
  const auto body = projectToScreen(camera, viewport, at.cast<float>());
  const auto grass = projectToScreen(camera, viewport, (at + V(1.5, 1.5, 0)).cast<float>());
  ASSERT_TRUE(body && grass);
  const auto pixel = [](const Image& image, const Eigen::Vector2f& p) {
    const std::size_t o = image.pixelOffset(static_cast<int>(p.x()), static_cast<int>(p.y()));
    return Eigen::Vector3i(image.rgba[o], image.rgba[o + 1], image.rgba[o + 2]);
  };
  EXPECT_EQ(pixel(onCpu, *body), pixel(none, *body));
  EXPECT_NE(pixel(onCpu, *grass), pixel(none, *grass));
  EXPECT_EQ(pixel(onCpu, *grass), pixel(baked, *grass));
  EXPECT_LE(differingPixels(onCpu, baked), 20);
}

// The field is drawn with alpha 0 to tell it apart; the frame that comes out is opaque, with
// and without overlays, on the first and on a restored background.
TEST(CpuGround, FramesAreOpaque) {
  const auto cpu = makeRenderer(CameraKind::Broadcast, true);
  ASSERT_TRUE(cpu);
  const Frame frame = sphereKickOff();
  for (int i = 0; i < 3; ++i) {
    for (const DrawList& list : {DrawList{}, overlaySampler()}) {
      const Image image = renderOnce(*cpu, frame, list);
      ASSERT_FALSE(image.rgba.empty());
      int transparent = 0;
      for (std::size_t p = 3; p < image.rgba.size(); p += 4) transparent += image.rgba[p] != 255;
      EXPECT_EQ(transparent, 0) << "frame " << i;
    }
  }
}

// A ground polygon reaching behind the camera would need GL's clipper: that frame's ground
// overlays are drawn by GL, the frame GL alone draws.
TEST(CpuGround, AShapeBehindTheCameraIsLeftToGl) {
  const auto cpu = makeRenderer(CameraKind::Broadcast, true);
  const auto gl = makeRenderer(CameraKind::Broadcast, false);
  ASSERT_TRUE(cpu && gl);
  const Frame frame = sphereKickOff();
  DrawList list;
  list.setSpace(Space::World);
  list.addConvexPolyFilled({V(-3, -2, 0), V(3, -2, 0), V(0, -400, 0)}, {0.3f, 0.3f, 1.0f, 0.4f});
  const Image onCpu = renderOnce(*cpu, frame, list);
  const Image onGl = renderOnce(*gl, frame, list);
  EXPECT_EQ(onCpu.rgba, onGl.rgba);
}

// A screen-space line (RoboViz draws them) sends the screen pass, the player numbers with it,
// back to GL; the ground overlays then go to GL too, under the numbers' translucent edges:
// the frame GL alone draws.
TEST(CpuGround, AScreenPassOnGlTakesTheGroundWithIt) {
  const auto cpu = makeRenderer(CameraKind::Broadcast, true);
  const auto gl = makeRenderer(CameraKind::Broadcast, false);
  ASSERT_TRUE(cpu && gl);
  const Frame frame = sphereKickOff();
  DrawList list = filledGround();
  for (const Player& p : frame.players)  // under every number's disc
    list.addDisc(V(p.pos_m.x(), p.pos_m.y(), 0), 0.9, {0.2f, 0.9f, 0.3f, 0.5f});
  list.setSpace(Space::Screen);
  list.addLine(V(20, 20, 0), V(300, 40, 0), {1.0f, 1.0f, 1.0f, 1.0f}, 2.0f);
  const Image onCpu = renderOnce(*cpu, frame, list);
  EXPECT_FALSE(cpu->lastScreenOverlaysOnCpu());
  const Image onGl = renderOnce(*gl, frame, list);
  EXPECT_EQ(differingPixels(onCpu, onGl, 0), 0);
}

// Ground overlays that all held still since the last frame are baked by GL into the still
// camera's background and copied from then on; the first change goes back to the CPU, giving
// the frame a fresh renderer gives.
TEST(CpuGround, StillGroundIsBakedAndAChangeGoesBackToTheCpu) {
  const auto renderer = makeRenderer(CameraKind::Broadcast, true);
  const auto fresh = makeRenderer(CameraKind::Broadcast, true);
  ASSERT_TRUE(renderer && fresh);
  const Frame frame = sphereKickOff();
  const Image first = renderOnce(*renderer, frame, filledGround());   // on the CPU
  const Image baked = renderOnce(*renderer, frame, filledGround());   // baked and saved
  const Image copied = renderOnce(*renderer, frame, filledGround());  // copied
  EXPECT_EQ(baked.rgba, copied.rgba);
  // Filled shapes cover the same pixels both ways; far from the camera GL's perspective
  // interpolation of a constant vertex colour can round it one level apart.
  EXPECT_LE(differingPixels(first, baked, 1), 20);
  DrawList moved = filledGround();
  moved.addDisc(V(-9.0, 2.0, 0), 0.8, {1.0f, 0.5f, 0.0f, 0.6f});
  const Image changed = renderOnce(*renderer, frame, moved);
  EXPECT_EQ(changed.rgba, renderOnce(*fresh, frame, moved).rgba);
  EXPECT_NE(changed.rgba, copied.rgba);
}

TEST(CpuGround, GroundOnScreenRefusesAVertexBehindTheCamera) {
  const RenderOptions options = testRenderOptions(CameraKind::Broadcast);
  const Frame frame = sphereKickOff();
  const CameraView camera = makeCamera(options.camera, frame, options.width, options.height);
  auto fonts = FontAtlas::create(options.fontDir);
  ASSERT_TRUE(fonts.ok()) << fonts.error().message;
  DrawList near, behind;
  near.setSpace(Space::World);
  near.addLine(V(-1, 0, 0), V(1, 0, 0), {}, 1.5f);
  behind.setSpace(Space::World);
  behind.addConvexPolyFilled({V(-3, -2, 0), V(3, -2, 0), V(0, -400, 0)}, {});
  VertexBatch scratch, out;
  const Viewport viewport{options.width, options.height};
  std::vector<const DrawCmd*> commands{&near.commands().front()};
  ASSERT_TRUE(tessellateGroundOnScreen(commands, camera, viewport, **fonts, scratch, out));
  EXPECT_EQ(out.vertices(Space::Screen).size(), 6U);  // one ribbon: two triangles
  commands = {&behind.commands().front()};
  VertexBatch out2;
  EXPECT_FALSE(tessellateGroundOnScreen(commands, camera, viewport, **fonts, scratch, out2));
}

}  // namespace
}  // namespace scorpius::render::testing
