#include "render/convex_fan.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>

namespace scorpius::render {
namespace {

using raster::Edge;
using raster::FixedPoint;

bool samePosition(const UnlitVertex& a, const UnlitVertex& b) {
  return a.x == b.x && a.y == b.y;
}

FixedPoint snapped(const UnlitVertex& v) {
  return {raster::snap(v.x), raster::snap(v.y)};
}

bool operator==(const FixedPoint& a, const FixedPoint& b) {
  return a.x == b.x && a.y == b.y;
}

// Twice the signed area of (a, b, c), as drawTriangle computes it.
std::int64_t turn(const FixedPoint& a, const FixedPoint& b, const FixedPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Products of two differences stay below 2^63 for coordinates below 2^30 (4 million px).
bool smallEnough(const FixedPoint& p) {
  constexpr std::int64_t kLimit = std::int64_t{1} << 30;
  return std::abs(p.x) < kLimit && std::abs(p.y) < kLimit;
}

// Every turn non-negative and the edges' vertical direction changing sign exactly twice: a
// convex polygon that goes round once.
bool convexOnce(const std::vector<FixedPoint>& p, std::size_t first) {
  const std::size_t n = p.size() - first;
  int changes = 0, lastSign = 0, firstSign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const FixedPoint& a = p[first + i];
    const FixedPoint& b = p[first + (i + 1) % n];
    const FixedPoint& c = p[first + (i + 2) % n];
    if (turn(a, b, c) < 0) return false;
    const std::int64_t dy = b.y - a.y;
    if (dy == 0) continue;
    const int sign = dy > 0 ? 1 : -1;
    if (firstSign == 0) firstSign = sign;
    if (lastSign != 0 && sign != lastSign) ++changes;
    lastSign = sign;
  }
  if (lastSign != firstSign) ++changes;  // closing the loop
  return changes == 2;
}

// Storage for an edge that is set up only when a row first reaches it.
union EdgeSlot {
  EdgeSlot() {}  // NOLINT(modernize-use-equals-default): leaves `edge` unconstructed
  Edge edge;
};

// The edges of one side of a convex polygon, from its top vertex to its bottom one, each set
// up on the first row it spans and stepped on every later row it spans.
class Chain {
 public:
  Chain(std::span<const FixedPoint> polygon, std::size_t top, std::size_t bottom, int step)
      : polygon_(polygon) {
    const std::size_t n = polygon.size();
    for (std::size_t k = top; k != bottom; k = (k + n + static_cast<std::size_t>(step)) % n) {
      const std::size_t next = (k + n + static_cast<std::size_t>(step)) % n;
      // The forward chain's edges run top to bottom, the backward chain's bottom to top, as
      // the polygon's order has them (the interior on each edge's positive side).
      from_[count_] = step > 0 ? k : next;
      firstRow_[count_] = raster::firstPixelFrom(std::min(polygon[k].y, polygon[next].y));
      lastRow_[count_] = raster::firstPixelAfter(std::max(polygon[k].y, polygon[next].y)) - 1;
      ++count_;
    }
  }
  // Narrows `span` by every edge that spans row `py`; rows must come in increasing order.
  void clip(std::int64_t py, raster::Span& span) {
    while (current_ < count_ && lastRow_[current_] < py) ++current_;
    for (std::size_t j = current_; j < count_ && firstRow_[j] <= py; ++j) {
      if (j < built_) {
        slots_[j].edge.next();
      } else {
        const std::size_t k = from_[j];
        std::construct_at(&slots_[j].edge, polygon_[k], polygon_[(k + 1) % polygon_.size()], py);
        built_ = j + 1;
      }
      slots_[j].edge.clip(span);
    }
  }

 private:
  std::span<const FixedPoint> polygon_;
  std::array<EdgeSlot, kMaxFanPoints> slots_;
  std::array<std::size_t, kMaxFanPoints> from_;                 // NOLINT: the first count_ are set
  std::array<std::int64_t, kMaxFanPoints> firstRow_, lastRow_;  // NOLINT: likewise
  std::size_t count_ = 0, current_ = 0, built_ = 0;
};

}  // namespace

std::size_t fanLength(const UnlitVertex* v, std::size_t available) {
  const std::size_t most = std::min(available, kMaxFanPoints - 2);
  std::size_t n = 1;
  while (n < most) {
    const UnlitVertex* next = v + 3 * n;
    const UnlitVertex* previous = next - 3;
    if (!blend::sameColour(next[0], v[0]) || !samePosition(next[0], v[0]) ||
        !samePosition(next[1], previous[2]))
      break;
    ++n;
  }
  return n;
}

bool appendFanPolygon(const UnlitVertex* v, std::size_t triangles,
                      std::vector<FixedPoint>& points) {
  if (triangles < 2 || triangles > kMaxFanPoints - 2) return false;
  const FixedPoint hub = snapped(v[0]);
  std::array<FixedPoint, kMaxFanPoints> rim;  // NOLINT: the first triangles + 1 are set
  rim[0] = snapped(v[1]);
  for (std::size_t k = 0; k < triangles; ++k) rim[k + 1] = snapped(v[3 * k + 2]);
  std::int64_t sign = 0;
  for (std::size_t k = 0; k < triangles; ++k) {
    const std::int64_t area = turn(hub, rim[k], rim[k + 1]);
    if (area == 0 || (sign != 0 && (area > 0) != (sign > 0))) return false;
    sign = area;
  }
  const std::size_t first = points.size();
  const bool closed = rim[0] == rim[triangles];  // a disc: the hub lies inside
  if (!closed) points.push_back(hub);
  points.insert(points.end(), rim.begin(),
                rim.begin() + static_cast<std::ptrdiff_t>(triangles) + (closed ? 0 : 1));
  if (sign < 0) std::reverse(points.begin() + static_cast<std::ptrdiff_t>(first), points.end());
  const bool small =
      std::all_of(points.begin() + static_cast<std::ptrdiff_t>(first), points.end(), smallEnough);
  if (points.size() - first < 3 || !small || !convexOnce(points, first)) {
    points.resize(first);
    return false;
  }
  return true;
}

void drawConvexPolygon(std::span<const FixedPoint> polygon, const blend::SpanColour& colour,
                       raster::Rows rows, Image& image, bool onFieldOnly) {
  const std::size_t n = polygon.size();
  if (n < 3 || n > kMaxFanPoints || colour.source[3] == 0) return;  // alpha 0: dst stays
  std::size_t top = 0, bottom = 0;
  std::int64_t minX = polygon[0].x, maxX = minX;
  for (std::size_t k = 1; k < n; ++k) {
    minX = std::min(minX, polygon[k].x), maxX = std::max(maxX, polygon[k].x);
    if (polygon[k].y < polygon[top].y) top = k;
    if (polygon[k].y > polygon[bottom].y) bottom = k;
  }
  const std::int64_t px0 = std::max<std::int64_t>(0, raster::firstPixelFrom(minX));
  const std::int64_t px1 = std::min<std::int64_t>(image.width, raster::firstPixelFrom(maxX) + 1);
  // Exactly the rows whose centres lie within the polygon's y range: each is spanned by an
  // edge on either side, and the edges that do not span a row cannot narrow it (convex).
  const std::int64_t py0 =
      std::max<std::int64_t>(rows.begin, raster::firstPixelFrom(polygon[top].y));
  const std::int64_t py1 =
      std::min<std::int64_t>(rows.end, raster::firstPixelAfter(polygon[bottom].y));
  if (py0 >= py1 || px0 >= px1) return;
  // The two chains from the top vertex down to the bottom one, forwards and backwards: each
  // edge is in one, and in each the edges spanning a row are a run that only moves down.
  std::array<Chain, 2> chains{Chain(polygon, top, bottom, +1), Chain(polygon, top, bottom, -1)};
  for (std::int64_t py = py0; py < py1; ++py) {
    raster::Span span{px0, px1};
    chains[0].clip(py, span);
    chains[1].clip(py, span);
    if (span.begin >= span.end) continue;
    blend::blendRow(image, py, span, colour, onFieldOnly);
  }
}

}  // namespace scorpius::render
