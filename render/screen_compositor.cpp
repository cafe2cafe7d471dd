#include "render/screen_compositor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "render/convex_fan.h"
#include "render/raster_edges.h"
#include "render/span_blend.h"

namespace scorpius::render {
namespace {

using blend::blendRow;
using blend::mul255;
using blend::sameColour;
using blend::Source8;
using blend::sourceOf;
using blend::SpanColour;
using blend::spanColourOf;
using blend::Tables;
using blend::toUnorm8;
using raster::Edge;
using raster::firstPixelAfter;
using raster::firstPixelFrom;
using raster::FixedPoint;
using raster::floorDiv;
using raster::kHalfPixel;
using raster::kSubpixel;
using raster::outsideRows;
using raster::Rows;
using raster::snap;
using raster::Span;

// glBlendFuncSeparate(SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ONE, ONE_MINUS_SRC_ALPHA) on one pixel.
void blendPixel(std::uint8_t* p, const Source8& s, unsigned a) {
  if (a == 0) return;  // src * 0 + dst * 1 = dst
  if (a == 255) {      // src * 1 + dst * 0 (screen_blend.h: mul255's identities), the bulk of text
    p[0] = static_cast<std::uint8_t>(s.r);
    p[1] = static_cast<std::uint8_t>(s.g);
    p[2] = static_cast<std::uint8_t>(s.b);
    p[3] = 255;
    return;
  }
  const unsigned keep = 255U - a;
  p[0] = static_cast<std::uint8_t>(std::min(255U, mul255(s.r, a) + mul255(p[0], keep)));
  p[1] = static_cast<std::uint8_t>(std::min(255U, mul255(s.g, a) + mul255(p[1], keep)));
  p[2] = static_cast<std::uint8_t>(std::min(255U, mul255(s.b, a) + mul255(p[2], keep)));
  p[3] = static_cast<std::uint8_t>(std::min(255U, a + mul255(p[3], keep)));
}

bool samePoint(const UnlitVertex& a, const UnlitVertex& b) {
  return a.x == b.x && a.y == b.y && a.u == b.u && a.v == b.v;
}

// The six vertices FontAtlas::appendText writes per glyph: (x0,y0) (x1,y0) (x1,y1) (x0,y0)
// (x1,y1) (x0,y1) with the texel rectangle's corners, all of one colour.
bool isGlyphQuad(const UnlitVertex* q) {
  for (int i = 1; i < 6; ++i) {
    if (!sameColour(q[0], q[i])) return false;
  }
  return samePoint(q[0], q[3]) && samePoint(q[2], q[4]) && q[1].y == q[0].y && q[1].x == q[2].x &&
         q[5].x == q[0].x && q[5].y == q[2].y && q[1].v == q[0].v && q[1].u == q[2].u &&
         q[5].u == q[0].u && q[5].v == q[2].v && q[0].x < q[2].x && q[0].y < q[2].y;
}

}  // namespace

namespace blend {

const Tables::Alpha& Tables::glyphAlpha(float alpha) {
  for (const auto& [key, table] : alphas) {
    if (key == alpha) return table;
  }
  // The textured program's alpha: v_colour.a * texel, in float, then stored as unorm8.
  Alpha table{};
  for (unsigned t = 0; t < 256; ++t)
    table[t] =
        static_cast<std::uint8_t>(toUnorm8(alpha * (static_cast<float>(t) * (1.0f / 255.0f))));
  alphas.emplace_back(alpha, table);
  return alphas.back().second;
}

void Tables::trim() {
  if (alphas.size() > kMaxEntries) alphas.clear();
}

}  // namespace blend

namespace {

void drawGlyphQuad(const UnlitVertex* q, const FontAtlas::Coverage& atlas, Tables& tables,
                   Rows rows, Image& image) {
  if (outsideRows(q[0].y, q[2].y, rows)) return;
  const std::int64_t fx0 = snap(q[0].x), fy0 = snap(q[0].y);
  const std::int64_t fx1 = snap(q[2].x), fy1 = snap(q[2].y);
  // Pixel centres in [x0, x1) x (y0, y1]: the two triangles' union under the fill rule.
  const std::int64_t px0 = std::max<std::int64_t>(0, firstPixelFrom(fx0));
  const std::int64_t px1 = std::min<std::int64_t>(image.width, firstPixelFrom(fx1));
  const std::int64_t py0 = std::max<std::int64_t>(rows.begin, firstPixelAfter(fy0));
  const std::int64_t py1 = std::min<std::int64_t>(rows.end, firstPixelAfter(fy1));
  if (py0 >= py1) return;
  const long tx0 = std::lround(q[0].u * static_cast<float>(atlas.width));
  const long ty0 = std::lround(q[0].v * static_cast<float>(atlas.height));
  const Source8 s = sourceOf(q[0]);
  const Tables::Alpha& alphaOf = tables.glyphAlpha(q[0].a);
  for (std::int64_t py = py0; py < py1; ++py) {
    const std::int64_t ty = ty0 + floorDiv(py * kSubpixel + kHalfPixel - fy0, kSubpixel);
    if (ty < 0 || ty >= atlas.height) continue;
    const std::uint8_t* row = atlas.texels.data() + ty * atlas.width;
    std::uint8_t* out = image.rgba.data() + image.pixelOffset(0, static_cast<int>(py));
    // The texel column moves one per pixel from the first pixel's.
    std::int64_t tx = tx0 + floorDiv(px0 * kSubpixel + kHalfPixel - fx0, kSubpixel);
    for (std::int64_t px = px0; px < px1; ++px, ++tx) {
      if (tx < 0 || tx >= atlas.width) continue;
      blendPixel(out + px * 4, s, alphaOf[row[tx]]);
    }
  }
}

void drawTriangle(const UnlitVertex& va, const UnlitVertex& vb, const UnlitVertex& vc, Rows rows,
                  Image& image, bool onFieldOnly = false) {
  if (outsideRows(std::min({va.y, vb.y, vc.y}), std::max({va.y, vb.y, vc.y}), rows)) return;
  FixedPoint a{snap(va.x), snap(va.y)}, b{snap(vb.x), snap(vb.y)}, c{snap(vc.x), snap(vc.y)};
  const std::int64_t area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (area == 0) return;  // degenerate: GL draws nothing
  if (area < 0) std::swap(b, c);
  const std::int64_t minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
  const std::int64_t minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
  const std::int64_t px0 = std::max<std::int64_t>(0, firstPixelFrom(minX));
  const std::int64_t px1 = std::min<std::int64_t>(image.width, firstPixelFrom(maxX) + 1);
  const std::int64_t py0 = std::max<std::int64_t>(rows.begin, firstPixelFrom(minY));
  const std::int64_t py1 = std::min<std::int64_t>(rows.end, firstPixelFrom(maxY) + 1);
  if (py0 >= py1 || toUnorm8(va.a) == 0) return;  // src * 0 + dst * 1 = dst
  Edge e0(a, b, py0), e1(b, c, py0), e2(c, a, py0);
  const SpanColour colour = spanColourOf(va);
  for (std::int64_t py = py0; py < py1; ++py) {
    Span span{px0, px1};
    e0.clip(span);
    e1.clip(span);
    e2.clip(span);
    e0.next();
    e1.next();
    e2.next();
    if (span.begin >= span.end) continue;
    blendRow(image, py, span, colour, onFieldOnly);
  }
}

}  // namespace

bool canCompositeScreenRanges(const VertexBatch& batch, const FontAtlas& fonts) {
  const auto& vertices = batch.vertices(Space::Screen);
  for (const DrawRange& range : batch.ranges()) {
    if (range.space != Space::Screen || range.count == 0) continue;
    if (range.mode != GL_TRIANGLES) return false;
    const UnlitVertex* v = vertices.data() + range.first;
    if (range.texture != 0) {
      if (fonts.coverageOf(range.texture) == nullptr || range.count % 6 != 0) return false;
      for (GLsizei i = 0; i < range.count; i += 6) {
        if (!isGlyphQuad(v + i)) return false;
      }
      continue;
    }
    if (range.count % 3 != 0) return false;
    for (GLsizei i = 0; i < range.count; i += 3) {
      if (!sameColour(v[i], v[i + 1]) || !sameColour(v[i], v[i + 2])) return false;
    }
  }
  return true;
}

namespace {

constexpr int kBucketRows = 16;                   // the renderer's read-back band
constexpr int kMaxBuckets = 16384 / kBucketRows;  // the largest image (kMaxImageSize_px)

// The buckets [first, last] whose rows a primitive spanning [minY, maxY] may touch (with
// outsideRows' margin of one pixel); false when it lies wholly above the image or has NaNs.
bool bucketsOf(float minY, float maxY, int& first, int& last) {
  if (!(minY <= maxY) || maxY < -1.0f) return false;  // NaN or above row 0
  const float lo = std::max(0.0f, minY - 1.0f) / kBucketRows;
  const float hi = std::min(static_cast<float>(kMaxBuckets - 1), (maxY + 1.0f) / kBucketRows);
  first = std::min(kMaxBuckets - 1, static_cast<int>(lo));
  last = static_cast<int>(hi);
  return true;
}

// Columns [x0, x1) a primitive spanning [minX, maxX] may touch; every column for NaNs.
std::pair<int, int> columnsOf(float minX, float maxX) {
  constexpr int kMaxColumns = 16384;  // the largest image (kMaxImageSize_px)
  constexpr auto kMax = static_cast<float>(kMaxColumns);
  if (!(minX <= maxX)) return {0, kMaxColumns};
  const float lo = std::clamp(std::floor(minX) - 1.0f, 0.0f, kMax);
  const float hi = std::clamp(std::ceil(maxX) + 2.0f, 0.0f, kMax);
  return {static_cast<int>(lo), static_cast<int>(hi)};
}

}  // namespace

ScreenCompositor::ScreenCompositor(const VertexBatch& batch, const FontAtlas& fonts,
                                   ScreenTileCache* cache)
    : tables_(cache != nullptr ? &cache->tables() : &ownTables_), cache_(cache) {
  build(batch, fonts, false);
}

ScreenCompositor::ScreenCompositor(const VertexBatch& batch, const FontAtlas& fonts,
                                   ScreenTileCache* cache, OnFieldOnly /*tag*/)
    : tables_(cache != nullptr ? &cache->tables() : &ownTables_), cache_(cache) {
  onFieldOnly_ = true;
  build(batch, fonts, cache == nullptr);
}

void ScreenCompositor::addPrimitive(const Primitive& p, float minY, float maxY) {
  int first = 0, last = 0;
  if (!bucketsOf(minY, maxY, first, last)) return;
  if (buckets_.size() <= static_cast<std::size_t>(last)) buckets_.resize(last + 1);
  const auto index = static_cast<std::uint32_t>(primitives_.size());
  for (int b = first; b <= last; ++b) buckets_[b].push_back(index);
  primitives_.push_back(p);
}

void ScreenCompositor::build(const VertexBatch& batch, const FontAtlas& fonts, bool mergeFans) {
  const auto& vertices = batch.vertices(Space::Screen);
  for (const DrawRange& range : batch.ranges()) {
    if (range.space != Space::Screen || range.count == 0) continue;
    const UnlitVertex* v = vertices.data() + range.first;
    const FontAtlas::Coverage* atlas =
        range.texture != 0 ? fonts.coverageOf(range.texture) : nullptr;
    const int step = atlas != nullptr ? 6 : 3;
    for (GLsizei i = 0; i + step <= range.count;) {
      const UnlitVertex* p = v + i;
      if (atlas != nullptr) {
        const auto [x0, x1] = columnsOf(p[0].x, p[2].x);
        addPrimitive({p, atlas, x0, x1}, p[0].y, p[2].y);
        i += step;
        continue;
      }
      const std::size_t fan =
          mergeFans ? fanLength(p, static_cast<std::size_t>(range.count - i) / 3) : 1;
      const auto pointsBefore = static_cast<std::uint32_t>(polygonPoints_.size());
      const bool merged = fan > 1 && appendFanPolygon(p, fan, polygonPoints_);
      const std::size_t triangles = merged ? fan : 1;
      float minX = p[0].x, maxX = p[0].x, minY = p[0].y, maxY = p[0].y;
      for (std::size_t k = 0; k < 3 * triangles; ++k) {
        minX = std::min(minX, p[k].x), maxX = std::max(maxX, p[k].x);
        minY = std::min(minY, p[k].y), maxY = std::max(maxY, p[k].y);
      }
      const auto [x0, x1] = columnsOf(minX, maxX);
      Primitive primitive{p, nullptr, x0, x1};
      if (merged) {
        primitive.polygonFirst = pointsBefore;
        primitive.polygonSize = static_cast<std::uint32_t>(polygonPoints_.size()) - pointsBefore;
      }
      addPrimitive(primitive, minY, maxY);
      i += static_cast<GLsizei>(3 * triangles);
    }
  }
}

ScreenCompositor::~ScreenCompositor() = default;

void ScreenCompositor::appendKey(const Primitive& p, ScreenTileCache::Key& key) {
  const auto append = [&key](const void* data, std::size_t bytes) {
    const auto* b = static_cast<const std::uint8_t*>(data);
    key.insert(key.end(), b, b + bytes);
  };
  const auto atlasId = reinterpret_cast<std::uintptr_t>(p.atlas);  // identity, not contents
  append(&atlasId, sizeof atlasId);
  // What the drawing reads: a glyph quad is its first and third vertices (isGlyphQuad), a
  // triangle its three.
  if (p.atlas != nullptr) {
    append(&p.v[0], sizeof(UnlitVertex));
    append(&p.v[2], sizeof(UnlitVertex));
  } else {
    append(p.v, 3 * sizeof(UnlitVertex));
  }
}

void ScreenCompositor::drawPrimitive(const Primitive& p, Image& image, int rowBegin, int rowEnd) {
  const Rows rows{rowBegin, rowEnd};
  if (p.atlas != nullptr) {
    drawGlyphQuad(p.v, *p.atlas, *tables_, rows, image);
  } else {
    if (p.polygonSize > 0) {
      const std::span<const FixedPoint> polygon(polygonPoints_.data() + p.polygonFirst,
                                                p.polygonSize);
      drawConvexPolygon(polygon, spanColourOf(p.v[0]), rows, image, onFieldOnly_);
    } else {
      drawTriangle(p.v[0], p.v[1], p.v[2], rows, image, onFieldOnly_);
    }
  }
}

void ScreenCompositor::drawBandCached(Image& image, int bucket, int rowBegin, int rowEnd) {
  const std::vector<std::uint32_t>& list = buckets_[bucket];
  ScreenTileCache::Scratch& scratch = cache_->scratch();
  auto& byColumn = scratch.byColumn;
  auto& clusters = scratch.clusters;
  auto& members = scratch.members;
  auto& key = scratch.key;
  // Clusters: runs of primitives whose columns overlap, so no pixel is in two of them and
  // each tile keeps its primitives' drawing order.
  byColumn.assign(list.begin(), list.end());
  std::sort(byColumn.begin(), byColumn.end(), [&](std::uint32_t a, std::uint32_t b) {
    return primitives_[a].x0 < primitives_[b].x0;
  });
  clusters.clear();
  for (const std::uint32_t i : byColumn) {
    const int x0 = std::min(primitives_[i].x0, image.width);
    const int x1 = std::min(primitives_[i].x1, image.width);
    if (x0 >= x1) continue;  // wholly right of the image
    if (clusters.empty() || x0 >= clusters.back().second) {
      clusters.emplace_back(x0, x1);
    } else {
      clusters.back().second = std::max(clusters.back().second, x1);
    }
  }
  if (members.size() < clusters.size()) members.resize(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) members[c].clear();
  for (const std::uint32_t i : list) {  // ascending: drawing order
    const int x0 = primitives_[i].x0;
    if (x0 >= std::min(primitives_[i].x1, image.width)) continue;  // as in the clusters
    const auto at =
        std::upper_bound(clusters.begin(), clusters.end(), x0,
                         [](int x, const std::pair<int, int>& c) { return x < c.first; });
    members[static_cast<std::size_t>(at - clusters.begin()) - 1].push_back(i);
  }
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    ScreenTileCache::Use use = ScreenTileCache::Use::Draw;
    if (!cache_->skipping(bucket, c)) {
      key.clear();
      for (const std::uint32_t i : members[c]) appendKey(primitives_[i], key);
      const PixelRect rect{clusters[c].first, clusters[c].second, rowBegin, rowEnd};
      use = cache_->restore(bucket, c, rect, key, image);
    }
    if (use == ScreenTileCache::Use::Copied) continue;
    for (const std::uint32_t i : members[c]) drawPrimitive(primitives_[i], image, rowBegin, rowEnd);
    if (use == ScreenTileCache::Use::DrawAndStore) cache_->store(bucket, c, image);
  }
}

void ScreenCompositor::drawRows(Image& image, int rowBegin, int rowEnd) {
  const int begin = std::max(0, rowBegin), end = std::min(image.height, rowEnd);
  if (begin >= end || buckets_.empty()) return;
  const int first = begin / kBucketRows;
  const int last = std::min((end - 1) / kBucketRows, static_cast<int>(buckets_.size()) - 1);
  if (first > last) return;
  if (cache_ != nullptr && first == last && begin == first * kBucketRows &&
      end == std::min(image.height, begin + kBucketRows)) {
    drawBandCached(image, first, begin, end);
    return;
  }
  const std::vector<std::uint32_t>* visit = &buckets_[first];
  if (last > first) {  // each primitive once, in drawing order
    merged_.clear();
    for (int b = first; b <= last; ++b)
      merged_.insert(merged_.end(), buckets_[b].begin(), buckets_[b].end());
    std::sort(merged_.begin(), merged_.end());
    merged_.erase(std::unique(merged_.begin(), merged_.end()), merged_.end());
    visit = &merged_;
  }
  for (const std::uint32_t i : *visit) drawPrimitive(primitives_[i], image, begin, end);
}

}  // namespace scorpius::render
