#include "render/field_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/palette.h"

namespace scorpius::render {
namespace {

using V = Eigen::Vector3f;
constexpr int kStripes = 12;            // mown stripes across the field length
constexpr float kGrassMargin_m = 9.0f;  // grass beyond the border lines, to the image edges
constexpr float kThinLine_px = 1.5f;

void rect(VertexBatch& batch, float x0, float y0, float x1, float y1, const Rgba& c) {
  batch.addQuad(V(x0, y0, 0), V(x1, y0, 0), V(x1, y1, 0), V(x0, y1, 0), c);
}

// A painted segment: quads of width w along a-b, on the ground, in pieces of at most 1 m:
// one long sliver triangle that reaches behind a close camera rasterises with visible steps.
void segmentQuad(VertexBatch& batch, const V& a, const V& b, float w) {
  const V dir = (b - a).normalized();
  const V side = V(-dir.y(), dir.x(), 0.0f) * (w / 2.0f);
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm())));
  for (int i = 0; i < pieces; ++i) {
    const V p = a + (b - a) * (static_cast<float>(i) / static_cast<float>(pieces));
    const V q = a + (b - a) * (static_cast<float>(i + 1) / static_cast<float>(pieces));
    batch.addQuad(p - side, q - side, q + side, p + side, palette::kLine);
  }
}

std::vector<std::pair<V, V>> markingSegments(const FieldGeometry& f) {
  const auto hl = static_cast<float>(f.halfLength()), hw = static_cast<float>(f.halfWidth());
  const auto pl = static_cast<float>(f.penaltyLength_m),
             pw = static_cast<float>(f.penaltyWidth_m) / 2;
  std::vector<std::pair<V, V>> s = {
      {V(-hl, -hw, 0), V(hl, -hw, 0)}, {V(hl, -hw, 0), V(hl, hw, 0)}, {V(hl, hw, 0), V(-hl, hw, 0)},
      {V(-hl, hw, 0), V(-hl, -hw, 0)}, {V(0, -hw, 0), V(0, hw, 0)},  // halfway line
  };
  for (const float side : {-1.0f, 1.0f}) {  // penalty areas: 1.8 deep, 6.0 wide
    const float goalLine = side * hl, inner = side * (hl - pl);
    s.push_back({V(goalLine, -pw, 0), V(inner, -pw, 0)});
    s.push_back({V(inner, -pw, 0), V(inner, pw, 0)});
    s.push_back({V(inner, pw, 0), V(goalLine, pw, 0)});
  }
  return s;
}

std::vector<V> circle(float radius, int n) {
  std::vector<V> points;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    points.emplace_back(radius * static_cast<float>(std::cos(a)),
                        radius * static_cast<float>(std::sin(a)), 0.0f);
  }
  return points;
}

}  // namespace

void appendGrass(const FieldGeometry& field, VertexBatch& batch) {
  const auto hl = static_cast<float>(field.halfLength()),
             hw = static_cast<float>(field.halfWidth());
  batch.begin(GL_TRIANGLES, Space::World);
  const float ol = hl + kGrassMargin_m, ow = hw + kGrassMargin_m;
  rect(batch, -ol, -ow, ol, -hw, palette::kGrassOutside);  // surround: four bands
  rect(batch, -ol, hw, ol, ow, palette::kGrassOutside);
  rect(batch, -ol, -hw, -hl, hw, palette::kGrassOutside);
  rect(batch, hl, -hw, ol, hw, palette::kGrassOutside);
  const float stripe = 2.0f * hl / kStripes;
  for (int i = 0; i < kStripes; ++i) {
    const float x0 = -hl + stripe * static_cast<float>(i);
    rect(batch, x0, -hw, x0 + stripe, hw, i % 2 == 0 ? palette::kGrassLight : palette::kGrassDark);
  }
}

void appendMarkings(const FieldGeometry& field, VertexBatch& batch) {
  const auto w = static_cast<float>(field.lineWidth_m);
  const auto segments = markingSegments(field);
  const auto ring = circle(static_cast<float>(field.centreCircleRadius_m), 96);
  batch.begin(GL_TRIANGLES, Space::World);
  for (const auto& [a, b] : segments) segmentQuad(batch, a, b, w);
  for (std::size_t i = 0; i < ring.size(); ++i)
    segmentQuad(batch, ring[i], ring[(i + 1) % ring.size()], w);
  const auto spot = circle(0.1f, 24);  // centre spot, 0.2 m across
  for (std::size_t i = 0; i < spot.size(); ++i) {
    batch.add(V::Zero(), palette::kLine);
    batch.add(spot[i], palette::kLine);
    batch.add(spot[(i + 1) % spot.size()], palette::kLine);
  }
  batch.begin(GL_LINES, Space::World, kThinLine_px);
  for (const auto& [a, b] : segments) {
    batch.add(a, palette::kLine);
    batch.add(b, palette::kLine);
  }
  batch.begin(GL_LINE_LOOP, Space::World, kThinLine_px);
  for (const auto& p : ring) batch.add(p, palette::kLine);
}

void appendNets(const FieldGeometry& field, VertexBatch& batch) {
  const auto hl = static_cast<float>(field.halfLength());
  const auto gw = static_cast<float>(field.goalWidth_m) / 2,
             gd = static_cast<float>(field.goalDepth_m);
  const auto gh = static_cast<float>(field.goalHeight_m);
  for (const float side : {-1.0f, 1.0f}) {
    const float front = side * hl, back = side * (hl + gd);
    batch.begin(GL_TRIANGLES, Space::World);
    batch.addQuad(V(back, -gw, 0), V(back, gw, 0), V(back, gw, gh), V(back, -gw, gh),
                  palette::kNet);
    batch.addQuad(V(front, -gw, 0), V(back, -gw, 0), V(back, -gw, gh), V(front, -gw, gh),
                  palette::kNet);
    batch.addQuad(V(front, gw, 0), V(back, gw, 0), V(back, gw, gh), V(front, gw, gh),
                  palette::kNet);
    batch.addQuad(V(front, -gw, gh), V(back, -gw, gh), V(back, gw, gh), V(front, gw, gh),
                  palette::kNet);
    batch.begin(GL_LINES, Space::World, 1.0f);
    constexpr float kMesh_m = 0.15f;
    for (float y = -gw; y <= gw + 1e-3f; y += kMesh_m) {  // vertical cords on back, roof cords
      batch.add(V(back, y, 0), palette::kNetCord);
      batch.add(V(back, y, gh), palette::kNetCord);
      batch.add(V(front, y, gh), palette::kNetCord);
      batch.add(V(back, y, gh), palette::kNetCord);
    }
    for (float z = 0.0f; z <= gh + 1e-3f; z += kMesh_m) {  // horizontal cords round the back
      batch.add(V(front, -gw, z), palette::kNetCord);
      batch.add(V(back, -gw, z), palette::kNetCord);
      batch.add(V(back, -gw, z), palette::kNetCord);
      batch.add(V(back, gw, z), palette::kNetCord);
      batch.add(V(back, gw, z), palette::kNetCord);
      batch.add(V(front, gw, z), palette::kNetCord);
    }
  }
}

}  // namespace scorpius::render
