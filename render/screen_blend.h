#pragma once
// The 8-bit arithmetic of llvmpipe's blend, shared by the CPU screen compositor
// (render/screen_compositor.h) and its tile cache (render/screen_tiles.h): colour conversion,
// the normalised multiply and per-colour look-up tables, so the CPU draws GL's bytes.

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "render/vertex_batch.h"

namespace scorpius::render::blend {

// Float colour to unorm8 as llvmpipe converts it: x * 255/256 added to 2^15, whose float ulp
// is 1/256, so the addition rounds (to nearest, ties to even: 0.3 gives 76, not 77).
inline unsigned toUnorm8(float v) {
  const float scaled = std::clamp(v, 0.0f, 1.0f) * (255.0f / 256.0f);
  const float rounded = scaled + 32768.0f;
  return static_cast<unsigned>((rounded - 32768.0f) * 256.0f);
}

// a * b / 255 as llvmpipe's 8-bit blend multiplies (lp_build_mul_norm): t + t / 256, plus a
// half, over 256; rounds to nearest except for a few ties. mul255(x, 255) == x and
// mul255(x, 0) == 0 for every x, which makes an opaque source a plain copy.
inline unsigned mul255(unsigned a, unsigned b) {
  const unsigned t = a * b;
  return (t + (t >> 8U) + 128U) >> 8U;
}

inline bool sameColour(const UnlitVertex& a, const UnlitVertex& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

struct Source8 {
  unsigned r = 0, g = 0, b = 0;
};

inline Source8 sourceOf(const UnlitVertex& v) {
  return {toUnorm8(v.r), toUnorm8(v.g), toUnorm8(v.b)};
}

// Per-alpha look-up tables of the glyphs: a glyph colour's alpha per coverage texel. Built
// once per alpha; a renderer keeps them across frames (the overlays use a few dozen colours),
// bounded by kMaxEntries. (Filled triangles need no table: render/span_blend.h.)
struct Tables {
  using Alpha = std::array<std::uint8_t, 256>;
  static constexpr std::size_t kMaxEntries = 256;
  std::vector<std::pair<float, Alpha>> alphas;

  // The reference returned is used within one primitive's drawing: a later call may grow the
  // vector and move it.
  const Alpha& glyphAlpha(float alpha);
  // Between frames: forgets every table when a run of new alphas filled them up.
  void trim();
};

}  // namespace scorpius::render::blend
