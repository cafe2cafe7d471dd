// Fans merged into convex polygons (render/convex_fan.h) against the same triangles drawn one
// by one: the ground pass (OnFieldOnly, no tile cache) merges, the plain compositor does not,
// and on a field of alpha 0 both must give the same colour bytes for discs, cones, ribbon
// quads and polygons on whole, half and odd sub-pixel positions, in bands of rows or whole.
// Fans that would not cover the same pixels are left as triangles.

#include "render/convex_fan.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "render/font_atlas.h"
#include "render/osmesa_context.h"
#include "render/screen_compositor.h"
#include "test_scenes.h"

namespace scorpius::render {
namespace {

const Rgba kColour{0.95f, 0.55f, 0.15f, 0.4f};

// A field of alpha 0 with varied colours, as the renderer leaves it for the ground pass.
Image field(int width, int height) {
  return testing::patternedImage(width, height, 0);
}

void addFan(VertexBatch& batch, const Eigen::Vector3f& hub,
            const std::vector<Eigen::Vector3f>& rim) {
  batch.begin(GL_TRIANGLES, Space::Screen);
  for (std::size_t i = 0; i + 1 < rim.size(); ++i) {
    batch.add(hub, kColour);
    batch.add(rim[i], kColour);
    batch.add(rim[i + 1], kColour);
  }
}

std::vector<Eigen::Vector3f> circle(float cx, float cy, float r, int segments, float sweep,
                                    bool closed) {
  std::vector<Eigen::Vector3f> rim;
  for (int i = 0; i <= segments; ++i) {
    // A closed rim ends on its first point exactly, as the tessellator's does.
    const float a = (closed && i == segments) ? 0.0f : sweep * static_cast<float>(i) / segments;
    rim.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a), 0.0f);
  }
  return rim;
}

struct Fixture {
  std::unique_ptr<GlContext> context;  // the font atlas uploads its textures
  std::unique_ptr<FontAtlas> fonts;
};

Fixture makeFixture() {
  Fixture f;
  auto context = createOsMesaContext(16, 16);
  EXPECT_TRUE(context.ok()) << context.error().message;
  if (context.ok()) f.context = std::move(*context);
  auto fonts = FontAtlas::create(testing::testRenderOptions(CameraKind::TopDown).fontDir);
  EXPECT_TRUE(fonts.ok()) << fonts.error().message;
  if (fonts.ok()) f.fonts = std::move(*fonts);
  return f;
}

int colourDifferences(const Image& a, const Image& b) {
  int differ = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    differ +=
        (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2])
            ? 1
            : 0;
  }
  return differ;
}

TEST(ConvexFan, MergedFansBlendTheTrianglesPixels) {
  Fixture f = makeFixture();
  ASSERT_TRUE(f.context && f.fonts);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> at(20.0f, 300.0f), radius(0.8f, 60.0f);
  std::uniform_int_distribution<int> segments(3, 48), steps(0, 7);
  VertexBatch batch;
  for (int i = 0; i < 60; ++i) {
    // Centres on whole, half and odd sub-pixel positions.
    const float cx = std::floor(at(rng)) + 0.125f * static_cast<float>(steps(rng));
    const float cy = std::floor(at(rng)) + 0.125f * static_cast<float>(steps(rng));
    const float r = radius(rng);
    const int n = segments(rng);
    if (i % 3 == 0) {  // a disc: the hub inside, the rim closed
      addFan(batch, {cx, cy, 0}, circle(cx, cy, r, n, 2 * std::numbers::pi_v<float>, true));
    } else if (i % 3 == 1) {  // a cone: the hub a vertex
      addFan(batch, {cx, cy, 0}, circle(cx, cy, r, n, 1.3f, false));
    } else {  // a thin ribbon quad, as a ground line's segment
      const Eigen::Vector3f a(cx, cy, 0), b(cx + r, cy + 0.6f * r, 0), off(-0.9f, 1.4f, 0);
      batch.begin(GL_TRIANGLES, Space::Screen);
      batch.addQuad(a, b, b + off, a + off, kColour);
    }
  }
  // Nearly every shape becomes one polygon (a rare one may snap non-convex and stay
  // triangles), walked as the compositor walks its ranges.
  int polygons = 0;
  std::vector<raster::FixedPoint> points;
  for (const DrawRange& range : batch.ranges()) {
    const UnlitVertex* v = batch.vertices(Space::Screen).data() + range.first;
    const auto triangles = static_cast<std::size_t>(range.count) / 3;
    for (std::size_t t = 0; t < triangles;) {
      const std::size_t fan = fanLength(v + 3 * t, triangles - t);
      const bool merged = fan > 1 && appendFanPolygon(v + 3 * t, fan, points);
      polygons += merged ? 1 : 0;
      t += merged ? fan : 1;
    }
  }
  EXPECT_GE(polygons, 55);
  EXPECT_LE(polygons, 60);
  const Image under = field(360, 340);
  Image merged = under, banded = under, separate = under;
  ScreenCompositor(batch, *f.fonts, nullptr, ScreenCompositor::OnFieldOnly{})
      .drawRows(merged, 0, merged.height);
  ScreenCompositor bands(batch, *f.fonts, nullptr, ScreenCompositor::OnFieldOnly{});
  for (int row = 0; row < banded.height; row += 16) bands.drawRows(banded, row, row + 16);
  ScreenCompositor(batch, *f.fonts).drawRows(separate, 0, separate.height);
  ASSERT_GT(colourDifferences(under, separate), 20000);  // the shapes are drawn
  EXPECT_EQ(colourDifferences(merged, separate), 0);
  EXPECT_EQ(colourDifferences(banded, separate), 0);
}

UnlitVertex vertex(float x, float y) {
  UnlitVertex v{};
  v.x = x;
  v.y = y;
  v.r = kColour.r;
  v.g = kColour.g;
  v.b = kColour.b;
  v.a = kColour.a;
  return v;
}

// Triangles (hub, rim[i], rim[i + 1]) as VertexBatch writes a fan.
std::vector<UnlitVertex> fanVertices(UnlitVertex hub, const std::vector<UnlitVertex>& rim) {
  std::vector<UnlitVertex> v;
  for (std::size_t i = 0; i + 1 < rim.size(); ++i) v.insert(v.end(), {hub, rim[i], rim[i + 1]});
  return v;
}

TEST(ConvexFan, FansThatWouldCoverOtherPixelsStayTriangles) {
  std::vector<raster::FixedPoint> points;
  // A square as a fan from a corner: merged, four points.
  const auto square = fanVertices(vertex(0, 0), {vertex(10, 0), vertex(10, 10), vertex(0, 10)});
  EXPECT_EQ(fanLength(square.data(), 2), 2U);
  EXPECT_TRUE(appendFanPolygon(square.data(), 2, points));
  EXPECT_EQ(points.size(), 4U);
  // A reflex rim vertex (an arrow head): convex fan triangles, not a convex polygon.
  points.clear();
  const auto arrow = fanVertices(vertex(0, 0), {vertex(10, 0), vertex(3, 3), vertex(0, 10)});
  EXPECT_FALSE(appendFanPolygon(arrow.data(), 2, points));
  EXPECT_TRUE(points.empty());
  // A degenerate triangle (collinear) and triangles turning both ways.
  const auto flat = fanVertices(vertex(0, 0), {vertex(5, 0), vertex(10, 0), vertex(10, 10)});
  EXPECT_FALSE(appendFanPolygon(flat.data(), 2, points));
  const auto bowtie = fanVertices(vertex(0, 0), {vertex(10, 0), vertex(10, 10), vertex(20, 0)});
  EXPECT_FALSE(appendFanPolygon(bowtie.data(), 2, points));
  EXPECT_TRUE(points.empty());
  // fanLength stops at another colour or another hub.
  auto twoColours = square;
  for (std::size_t i = 3; i < 6; ++i) twoColours[i].r = 0.1f;
  EXPECT_EQ(fanLength(twoColours.data(), 2), 1U);
  auto twoHubs = square;
  twoHubs[3].x = 1;
  EXPECT_EQ(fanLength(twoHubs.data(), 2), 1U);
}

}  // namespace
}  // namespace scorpius::render
