#pragma once
// Screen-space overlays drawn on the CPU into the read-back image, after the GL frame.
//
// Why: llvmpipe pays about 5-10 ns for each translucent pixel it fills (a blended colour or a
// textured glyph quad), and the screen overlays (strategy panels, legend, ownership lines and
// every label's glyph quads) are large translucent panels with text on them: about a third of
// the overlay cost of a 720p frame. On the CPU the same blend is a few integer operations on a
// pixel that is already in the cache after the row flip.
//
// The result is the frame GL would have drawn: the same triangles, covered by the same pixel
// centres (vertices snapped to llvmpipe's 1/256 px grid, its top-left rule in GL's y-up
// window coordinates, so a bottom edge of the image's rows is inside), the same colour
// conversion and 8-bit blend (src * a + dst * (1 - a), alpha: a + dst_a * (1 - a)), in the
// same order. Only what can be drawn exactly is accepted: triangle ranges of one colour per
// triangle and glyph quads of the font atlas; anything else (wide lines on screen, colour
// gradients) leaves the whole screen pass to GL.

#include <cstdint>
#include <memory>
#include <vector>

#include "render/font_atlas.h"
#include "render/image.h"
#include "render/raster_edges.h"
#include "render/screen_blend.h"
#include "render/screen_tiles.h"
#include "render/vertex_batch.h"

namespace scorpius::render {

// True when every Screen range of `batch` is drawn exactly by ScreenCompositor.
[[nodiscard]] bool canCompositeScreenRanges(const VertexBatch& batch, const FontAtlas& fonts);

// Blends the Screen ranges of `batch`, in order, into an image (rows top first, as read
// back), a band of rows at a time: the renderer draws each band just after copying it out of
// the read-back buffer, while its cache lines are still warm (one pass over panels scattered
// across the 3.7 MB image was mostly cache misses). Each pixel lies in one band, so the
// blending order per pixel is the commands' order, as in one pass.
class ScreenCompositor {
 public:
  // With `cache` (kept by the renderer across frames, outliving the compositor) the blend
  // tables are reused and bands drawn by drawRows(image, 16 * k, 16 * k + 16) copy the tiles
  // whose primitives and underlying pixels did not change (render/screen_tiles.h).
  ScreenCompositor(const VertexBatch& batch, const FontAtlas& fonts,
                   ScreenTileCache* cache = nullptr);
  // Drawing only on the pixels whose alpha is still 0, and leaving it 0: the ground overlays,
  // under whatever GL drew over the field after the renderer drew sky, grass and markings
  // with alpha 0 (players, ball, goals and nets all write alpha), as if they had been drawn
  // on the grass before them. The renderer then sets every alpha to 255.
  struct OnFieldOnly {};
  ScreenCompositor(const VertexBatch& batch, const FontAtlas& fonts, ScreenTileCache* cache,
                   OnFieldOnly tag);
  ~ScreenCompositor();
  ScreenCompositor(const ScreenCompositor&) = delete;
  ScreenCompositor& operator=(const ScreenCompositor&) = delete;

  // Draws rows [rowBegin, rowEnd) of every Screen range into `image`.
  void drawRows(Image& image, int rowBegin, int rowEnd);

  // One glyph quad (atlas set), one triangle or, for the ground pass, one fan of triangles
  // merged into a convex polygon (polygonSize points from polygonFirst, render/convex_fan.h)
  // of the Screen ranges, with the columns [x0, x1) its pixels may lie in (one pixel of
  // margin for snapping). `v` is its first vertex: the colour.
  struct Primitive {
    const UnlitVertex* v = nullptr;
    const FontAtlas::Coverage* atlas = nullptr;
    int x0 = 0, x1 = 0;
    std::uint32_t polygonFirst = 0, polygonSize = 0;
  };

 private:
  // The primitives and buckets of `batch`; `mergeFans` for the ground pass, which has no
  // tile cache (whose keys hold a triangle's three vertices).
  void build(const VertexBatch& batch, const FontAtlas& fonts, bool mergeFans);
  void addPrimitive(const Primitive& p, float minY, float maxY);
  void drawPrimitive(const Primitive& p, Image& image, int rowBegin, int rowEnd);
  // One 16-row bucket through the tile cache: its primitives in clusters of overlapping
  // columns, each cluster one tile.
  void drawBandCached(Image& image, int bucket, int rowBegin, int rowEnd);
  // Appends the bytes `p`'s drawing depends on to a tile's key.
  static void appendKey(const Primitive& p, ScreenTileCache::Key& key);

  blend::Tables ownTables_;  // without a cache
  blend::Tables* tables_;
  ScreenTileCache* cache_;
  std::vector<Primitive> primitives_;  // in drawing order
  // Per 16-row bucket of the image, the indices (ascending) of the primitives that may reach
  // it: a band of rows visits only its own few instead of every label's quads (45 bands x
  // 1,500 quads of tests per 720p frame).
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::vector<std::uint32_t> merged_;  // a call spanning buckets: their union, in order
  std::vector<raster::FixedPoint> polygonPoints_;
  bool onFieldOnly_ = false;
};

}  // namespace scorpius::render
