// The screen compositor's tile cache (render/screen_tiles.h): a frame composited through the
// cache, after frames that filled it, must hold the bytes a compositor without a cache draws,
// whether the tiles are copied (nothing changed), partly redrawn (a label changed, a pixel
// under a panel changed) or all forgotten (another image size); and the copies must really
// happen, or the cache saves nothing.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "render/camera.h"
#include "render/font_atlas.h"
#include "render/osmesa_context.h"
#include "render/overlay_tessellator.h"
#include "render/screen_compositor.h"
#include "render/screen_tiles.h"
#include "test_scenes.h"

namespace scorpius::render::testing {
namespace {

using V = Eigen::Vector3d;

// A strategy panel and a legend as the overlay layers draw them, and a world label.
DrawList panels(const std::string& chosen) {
  DrawList list;
  list.setSpace(Space::Screen);
  list.addConvexPolyFilled({V(10, 10, 0), V(260, 10, 0), V(260, 122, 0), V(10, 122, 0)},
                           {0.05f, 0.07f, 0.1f, 0.72f});
  list.addConvexPolyFilled(
      {V(100.5, 50.5, 0), V(170.5, 50.5, 0), V(170.5, 61.5, 0), V(100.5, 61.5, 0)},
      {0.0f, 0.75f, 1.0f, 1.0f});
  list.addText(V(18, 30, 0), chosen, {0.0f, 0.75f, 1.0f, 1.0f}, 15.0f, TextAnchor::Left, true);
  list.addText(V(18, 56, 0), "Careful 0.35", {0.9f, 0.9f, 0.9f, 0.9f}, 13.0f, TextAnchor::Left,
               false);
  list.addConvexPolyFilled({V(10, 250, 0), V(330, 250, 0), V(330, 340, 0), V(10, 340, 0)},
                           {0.02f, 0.1f, 0.05f, 0.8f});
  for (int i = 0; i < 5; ++i) {
    const double y = 262.0 + 16.0 * i;
    list.addConvexPolyFilled({V(20, y - 5, 0), V(30, y - 5, 0), V(30, y + 5, 0), V(20, y + 5, 0)},
                             {0.3f + 0.1f * static_cast<float>(i), 0.9f, 0.3f, 1.0f});
    list.addText(V(36, y, 0), "secure pass " + std::to_string(i), {1, 1, 1, 1}, 12.0f,
                 TextAnchor::Left, false);
  }
  list.setSpace(Space::World);  // a world label: its glyphs are screen quads too
  list.addText(V(3, -2, 0), "H7 Position", {0.0f, 0.75f, 1.0f, 1.0f}, 11.0f, TextAnchor::Top);
  return list;
}

// A frame under the overlays that is not flat.
Image background(int width, int height) {
  return patternedImage(width, height, 255);
}

struct Fixture {
  std::unique_ptr<GlContext> context;  // the font atlas uploads its textures
  std::unique_ptr<FontAtlas> fonts;

  VertexBatch batchOf(const DrawList& list, int width, int height) {
    const Frame frame = sphereKickOff();
    const CameraView camera = makeCamera(CameraKind::TopDown, frame, width, height);
    VertexBatch batch;
    tessellateOverlays(list, camera, {width, height}, *fonts, batch);
    return batch;
  }
  // Without a cache, in one call: the reference.
  Image drawn(const VertexBatch& batch, Image image) {
    ScreenCompositor(batch, *fonts).drawRows(image, 0, image.height);
    return image;
  }
  // Through the cache, in the renderer's bands of 16 rows.
  Image cached(ScreenTileCache& cache, const VertexBatch& batch, Image image) {
    cache.beginFrame(image.width, image.height);
    ScreenCompositor compositor(batch, *fonts, &cache);
    for (int row = 0; row < image.height; row += 16) compositor.drawRows(image, row, row + 16);
    return image;
  }
};

Fixture makeFixture() {
  Fixture f;
  auto context = createOsMesaContext(16, 16);
  EXPECT_TRUE(context.ok()) << context.error().message;
  if (context.ok()) f.context = std::move(*context);
  auto fonts = FontAtlas::create(testRenderOptions(CameraKind::TopDown).fontDir);
  EXPECT_TRUE(fonts.ok()) << fonts.error().message;
  if (fonts.ok()) f.fonts = std::move(*fonts);
  return f;
}

TEST(ScreenTileCache, CopiedAndRedrawnTilesGiveTheBytesOfDrawing) {
  Fixture f = makeFixture();
  ASSERT_TRUE(f.context && f.fonts);
  ScreenTileCache cache;
  const VertexBatch attack = f.batchOf(panels("Attack"), 640, 360);
  ASSERT_TRUE(canCompositeScreenRanges(attack, *f.fonts));
  const Image under = background(640, 360);
  const Image expected = f.drawn(attack, under);
  ASSERT_NE(expected.rgba, under.rgba);  // the panels are drawn

  // First frame: every tile drawn and stored.
  EXPECT_EQ(f.cached(cache, attack, under).rgba, expected.rgba);
  const std::uint64_t tiles = cache.misses();
  EXPECT_GT(tiles, 10U);  // two panels, text, a label: bands of 16 rows, clusters per band
  EXPECT_EQ(cache.hits(), 0U);

  // The same again: every tile copied.
  EXPECT_EQ(f.cached(cache, attack, under).rgba, expected.rgba);
  EXPECT_EQ(cache.hits(), tiles);
  EXPECT_EQ(cache.misses(), tiles);

  // One pixel under the legend changed: only its tile is drawn again.
  Image changed = under;
  changed.rgba[changed.pixelOffset(200, 300)] ^= 0x40;
  EXPECT_EQ(f.cached(cache, attack, changed).rgba, f.drawn(attack, changed).rgba);
  EXPECT_EQ(cache.misses(), tiles + 1);
  EXPECT_EQ(cache.hits(), 2 * tiles - 1);

  // Another chosen strategy: the bands of its text are redrawn, the legend is copied.
  const VertexBatch careful = f.batchOf(panels("Careful"), 640, 360);
  const std::uint64_t hitsBefore = cache.hits(), missesBefore = cache.misses();
  EXPECT_EQ(f.cached(cache, careful, changed).rgba, f.drawn(careful, changed).rgba);
  EXPECT_GT(cache.misses(), missesBefore);
  EXPECT_GT(cache.hits(), hitsBefore);
}

TEST(ScreenTileCache, TilesThatChangeEveryFrameBackOffFromStoring) {
  Fixture f = makeFixture();
  ASSERT_TRUE(f.context && f.fonts);
  ScreenTileCache cache;
  const VertexBatch batch = f.batchOf(panels("Attack"), 640, 360);
  Image other = background(640, 360);
  for (auto& byte : other.rgba) byte = static_cast<std::uint8_t>(byte ^ 0x11);
  const Image unders[2] = {background(640, 360), other};
  const Image expected[2] = {f.drawn(batch, unders[0]), f.drawn(batch, unders[1])};
  std::uint64_t tiles = 0;
  for (int frame = 1; frame <= 20; ++frame) {
    EXPECT_EQ(f.cached(cache, batch, unders[frame % 2]).rgba, expected[frame % 2].rgba) << frame;
    if (frame == 1) tiles = cache.misses();
  }
  // Every tile changes every frame: stored in frames 1, 3, 6, 11 and 20 (after drawing 1, 2,
  // 4 and 8 frames unstored), compared and found changed in frames 2, 4, 7 and 12.
  EXPECT_EQ(cache.hits(), 0U);
  EXPECT_EQ(cache.misses(), 20 * tiles);
  EXPECT_EQ(cache.unstored(), 15 * tiles);
}

TEST(ScreenTileCache, AnotherFrameSizeForgetsTheTiles) {
  Fixture f = makeFixture();
  ASSERT_TRUE(f.context && f.fonts);
  ScreenTileCache cache;
  const VertexBatch small = f.batchOf(panels("Attack"), 640, 360);
  EXPECT_EQ(f.cached(cache, small, background(640, 360)).rgba,
            f.drawn(small, background(640, 360)).rgba);
  // The same batch over a wider frame: the same columns and rows, but nothing is copied.
  const std::uint64_t hits = cache.hits();
  EXPECT_EQ(f.cached(cache, small, background(960, 540)).rgba,
            f.drawn(small, background(960, 540)).rgba);
  EXPECT_EQ(cache.hits(), hits);
}

}  // namespace
}  // namespace scorpius::render::testing
