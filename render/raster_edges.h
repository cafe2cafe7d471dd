#pragma once
// llvmpipe's rasterisation in fixed point, as the CPU compositor (render/screen_compositor.h)
// reproduces it: vertices snapped to 1/256 px, edge functions stepped exactly from row to row,
// and its top-left rule, so the CPU covers the pixel centres GL covers.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace scorpius::render::raster {

// llvmpipe's rasteriser works on vertices snapped to 1/256 px (FIXED_ORDER 8).
constexpr std::int64_t kSubpixel = 256;
constexpr std::int64_t kHalfPixel = kSubpixel / 2;

// llround's rounding, half away from zero, without its libm call (six per triangle): for
// |d| < 2^52 the float's 24 bits times 256 plus a half are exact in a double, so the
// truncating conversion rounds like llround; other values take llround itself.
inline std::int64_t snap(float v) {
  const double d = static_cast<double>(v) * kSubpixel;
  if (!(std::abs(d) < 0x1p52)) return static_cast<std::int64_t>(std::llround(d));
  return static_cast<std::int64_t>(d + std::copysign(0.5, d));
}

// Floor division for the fixed-point grid (C++ division truncates towards zero).
inline std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)) ? 1 : 0);
}

// First pixel whose centre is at or after `edge` (fixed point).
inline std::int64_t firstPixelFrom(std::int64_t edge) {
  return floorDiv(edge - kHalfPixel + kSubpixel - 1, kSubpixel);
}
// First pixel whose centre is after `edge`.
inline std::int64_t firstPixelAfter(std::int64_t edge) {
  return floorDiv(edge - kHalfPixel, kSubpixel) + 1;
}

// Rows [begin, end) of the image being drawn: the frame is composited in bands of rows just
// after each band is read back, while it is still in the cache.
struct Rows {
  std::int64_t begin, end;
};

// A cheap test before any set-up, as every band asks every primitive: true when no pixel
// centre of rows [begin, end) can lie within [minY, maxY] (one pixel of margin for snapping).
inline bool outsideRows(float minY, float maxY, Rows rows) {
  return maxY < static_cast<float>(rows.begin) - 1.0f || minY > static_cast<float>(rows.end) + 1.0f;
}

struct FixedPoint {
  std::int64_t x, y;
};

// Pixels [begin, end) of a row; empty when begin >= end.
struct Span {
  std::int64_t begin, end;
};

// floor(n / d) and its remainder for d > 0, kept exact while n grows by a fixed step per row:
// a long thin triangle (a line's ribbon) costs one division per edge, not one per row.
class SteppedQuotient {
 public:
  SteppedQuotient() = default;
  SteppedQuotient(std::int64_t n, std::int64_t step, std::int64_t d)
      : q_(floorDiv(n, d)), r_(n - q_ * d), dq_(floorDiv(step, d)), dr_(step - dq_ * d), d_(d) {}
  [[nodiscard]] std::int64_t quotient() const { return q_; }
  void next() {
    q_ += dq_;
    r_ += dr_;
    if (r_ >= d_) {
      r_ -= d_;
      ++q_;
    }
  }

 private:
  std::int64_t q_ = 0, r_ = 0, dq_ = 0, dr_ = 0, d_ = 1;
};

// Edge a->b, interior on its positive side; a pixel centre exactly on it belongs to the
// triangle when the edge is a left edge or a bottom one: llvmpipe's top-left rule in GL's
// window coordinates, whose y runs up (measured: a rectangle from y 30.5 to 42.5 covers rows
// 31..42 of the image). It walks down the rows from `py0`, one row per next().
class Edge {
 public:
  Edge(FixedPoint a, FixedPoint b, std::int64_t py0) {
    const std::int64_t dx = b.x - a.x, dy = b.y - a.y, c = -(dx * a.y - dy * a.x);
    const bool inclusive = dy < 0 || (dy == 0 && dx < 0);
    // The edge function at pixel px's centre on row py is A * px + B(py), B growing by
    // dx * kSubpixel a row, so the row's bound is floor(+-B / |A|) plus a constant.
    a_ = -dy * kSubpixel;
    b_ = dx * (py0 * kSubpixel + kHalfPixel) - dy * kHalfPixel + c;
    step_ = dx * kSubpixel;
    inclusive_ = inclusive;
    if (a_ == 0) return;
    // a > 0 bounds the start: inclusive ceil(-B / A) = -floor(B / A), else floor(-B / A) + 1;
    // a < 0 the end: inclusive floor(B / -A) + 1, else ceil(B / -A) = -floor(-B / -A).
    const std::int64_t sign = inclusive ? 1 : -1;
    quotient_ = SteppedQuotient(sign * b_, sign * step_, a_ > 0 ? a_ : -a_);
  }
  // Narrows `span` to the pixels of the current row whose centres this edge covers.
  void clip(Span& span) const {
    const std::int64_t q = quotient_.quotient();
    if (a_ > 0) {
      span.begin = std::max(span.begin, inclusive_ ? -q : q + 1);
    } else if (a_ < 0) {
      span.end = std::min(span.end, inclusive_ ? q + 1 : -q);
    } else if (b_ < 0 || (b_ == 0 && !inclusive_)) {
      span.end = span.begin;
    }
  }
  void next() {
    b_ += step_;
    if (a_ != 0) quotient_.next();
  }

 private:
  std::int64_t a_ = 0, b_ = 0, step_ = 0;
  bool inclusive_ = false;
  SteppedQuotient quotient_;
};

}  // namespace scorpius::render::raster
