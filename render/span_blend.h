#pragma once
// One constant colour blended over a run of RGBA pixels with llvmpipe's 8-bit arithmetic
// (screen_blend.h): the inner loop of every filled triangle the CPU compositor draws, which on
// a replayed match covers the field two or three times over with the strategic areas. With
// SSE2 (every x86-64) four pixels go per step, and a run's last one to three pixels take one
// masked step too when the image goes on after them; elsewhere the same arithmetic runs per
// byte. Inline: a ground overlay frame blends some 20 000 runs of a few pixels each.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "render/image.h"
#include "render/raster_edges.h"
#include "render/screen_blend.h"
#include "render/vertex_batch.h"

namespace scorpius::render::blend {

// glBlendFuncSeparate(SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ONE, ONE_MINUS_SRC_ALPHA) of one colour:
// a channel d becomes min(255, source + mul255(d, keep)).
struct SpanColour {
  std::array<std::uint8_t, 4> source{};  // mul255(colour, alpha) per channel; alpha's is alpha
  std::uint8_t keep = 255;               // 255 - alpha
};

inline SpanColour spanColourOf(const UnlitVertex& v) {
  const Source8 s = sourceOf(v);
  const unsigned a = toUnorm8(v.a);
  SpanColour c;
  c.source = {static_cast<std::uint8_t>(mul255(s.r, a)), static_cast<std::uint8_t>(mul255(s.g, a)),
              static_cast<std::uint8_t>(mul255(s.b, a)), static_cast<std::uint8_t>(a)};
  c.keep = static_cast<std::uint8_t>(255U - a);
  return c;
}

namespace detail {

inline void blendPixelChannels(std::uint8_t* p, const SpanColour& c, int channels) {
  for (int k = 0; k < channels; ++k)
    p[k] = static_cast<std::uint8_t>(std::min(255U, c.source[k] + mul255(p[k], c.keep)));
}

#if defined(__SSE2__)
// mul255 on eight 16-bit lanes: t = d * keep <= 65025, and t + (t >> 8) + 128 <= 65407 still
// fits, so the unsigned 16-bit arithmetic is exact.
inline __m128i mul255Lanes(__m128i d, __m128i keep) {
  const __m128i t = _mm_mullo_epi16(d, keep);
  const __m128i sum = _mm_add_epi16(_mm_add_epi16(t, _mm_srli_epi16(t, 8)), _mm_set1_epi16(128));
  return _mm_srli_epi16(sum, 8);
}

// The pixels of [p, p + 4 * count) in steps of four, the last step masked to the run when the
// image has 16 bytes from there (before `limit`); returns how many pixels it did. `field`
// blends only the colour channels of alpha-0 pixels.
inline std::int64_t blendRunWide(std::uint8_t* p, std::int64_t count, const std::uint8_t* limit,
                                 const SpanColour& c, bool field) {
  std::uint32_t packed = 0;
  std::memcpy(&packed, c.source.data(), sizeof packed);
  const __m128i source = _mm_set1_epi32(static_cast<int>(packed));
  const __m128i keep = _mm_set1_epi16(c.keep), zero = _mm_setzero_si128();
  const __m128i alpha = _mm_set1_epi32(static_cast<int>(0xFF000000U));
  const __m128i channels = field ? _mm_set1_epi32(0x00FFFFFF) : _mm_set1_epi32(-1);
  const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
  std::int64_t i = 0;
  for (; i < count; i += 4, p += 16) {
    const std::int64_t left = count - i;
    if (left < 4 && limit - p < 16) break;
    const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i lo = mul255Lanes(_mm_unpacklo_epi8(d, zero), keep);
    const __m128i hi = mul255Lanes(_mm_unpackhi_epi8(d, zero), keep);
    const __m128i blended = _mm_adds_epu8(_mm_packus_epi16(lo, hi), source);  // min(255, ...)
    __m128i take = channels;
    if (field) take = _mm_and_si128(take, _mm_cmpeq_epi32(_mm_and_si128(d, alpha), zero));
    if (left < 4) {
      take = _mm_and_si128(take, _mm_cmplt_epi32(lane, _mm_set1_epi32(static_cast<int>(left))));
    }
    const __m128i out = _mm_or_si128(_mm_and_si128(take, blended), _mm_andnot_si128(take, d));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), out);
  }
  return std::min(i, count);
}
#else
inline std::int64_t blendRunWide(std::uint8_t*, std::int64_t, const std::uint8_t*,
                                 const SpanColour&, bool) {
  return 0;
}
#endif

}  // namespace detail

// Blends every pixel of [p, p + 4 * count); `limit` is the end of the image's bytes, which the
// masked last step may read and rewrite unchanged up to.
inline void blendSpan(std::uint8_t* p, std::int64_t count, const std::uint8_t* limit,
                      const SpanColour& colour) {
  const std::int64_t done = detail::blendRunWide(p, count, limit, colour, false);
  for (std::int64_t i = done; i < count; ++i) detail::blendPixelChannels(p + 4 * i, colour, 4);
}

// Blends the colour channels of the pixels whose alpha is 0 (the bare field: the renderer
// draws sky, grass and markings with alpha 0 and everything after them with alpha above 0);
// alpha stays 0, so a pixel stays field for every later ground overlay too.
inline void blendSpanOnField(std::uint8_t* p, std::int64_t count, const std::uint8_t* limit,
                             const SpanColour& colour) {
  const std::int64_t done = detail::blendRunWide(p, count, limit, colour, true);
  for (std::int64_t i = done; i < count; ++i) {
    if (p[4 * i + 3] == 0) detail::blendPixelChannels(p + 4 * i, colour, 3);
  }
}

// The pixels of `span` on row `py` of `image` (non-empty, inside it): blendSpanOnField with
// `onFieldOnly`, else blendSpan. The row loop of every filled triangle and polygon.
inline void blendRow(Image& image, std::int64_t py, raster::Span span, const SpanColour& colour,
                     bool onFieldOnly) {
  std::uint8_t* first =
      image.rgba.data() + image.pixelOffset(static_cast<int>(span.begin), static_cast<int>(py));
  const std::uint8_t* const limit = image.rgba.data() + image.rgba.size();
  if (onFieldOnly) {
    blendSpanOnField(first, span.end - span.begin, limit, colour);
  } else {
    blendSpan(first, span.end - span.begin, limit, colour);
  }
}

}  // namespace scorpius::render::blend
