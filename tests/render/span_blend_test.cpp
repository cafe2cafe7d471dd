// The wide span blend (render/span_blend.h) against the per-byte arithmetic it must equal:
// every destination byte value, runs of every length with the masked last step inside the
// image and at its very end, and the on-field variant that blends only alpha-0 pixels.

#include "render/span_blend.h"

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace scorpius::render::blend {
namespace {

std::uint8_t reference(std::uint8_t d, std::uint8_t source, std::uint8_t keep) {
  return static_cast<std::uint8_t>(std::min(255U, source + mul255(d, keep)));
}

UnlitVertex colour(float r, float g, float b, float a) {
  UnlitVertex v{};
  v.r = r;
  v.g = g;
  v.b = b;
  v.a = a;
  return v;
}

std::vector<std::uint8_t> randomPixels(std::size_t pixels, std::mt19937& rng) {
  std::vector<std::uint8_t> bytes(pixels * 4);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
  for (std::size_t i = 3; i < bytes.size(); i += 8) bytes[i] = 0;  // every other pixel is field
  return bytes;
}

TEST(SpanBlend, EveryDestinationValueMatchesTheScalarBlend) {
  for (const float alpha : {0.0f, 0.1f, 0.35f, 0.5f, 0.8f, 1.0f}) {
    const SpanColour c = spanColourOf(colour(0.9f, 0.3f, 0.05f, alpha));
    std::vector<std::uint8_t> pixels(std::size_t{256} * 4);
    for (int d = 0; d < 256; ++d)
      for (int k = 0; k < 4; ++k)
        pixels[static_cast<std::size_t>(d) * 4 + k] = static_cast<std::uint8_t>(d);
    const std::vector<std::uint8_t> before = pixels;
    blendSpan(pixels.data(), 256, pixels.data() + pixels.size(), c);
    for (std::size_t i = 0; i < pixels.size(); ++i)
      ASSERT_EQ(pixels[i], reference(before[i], c.source[i % 4], c.keep)) << "byte " << i;
  }
}

TEST(SpanBlend, RunsOfEveryLengthTouchOnlyTheirPixels) {
  std::mt19937 rng(7);
  const SpanColour c = spanColourOf(colour(0.2f, 0.7f, 0.9f, 0.45f));
  for (const bool field : {false, true}) {
    for (int start = 0; start < 5; ++start) {
      for (int count = 0; count <= 13; ++count) {
        // The run ends at the buffer's end for start + count == 18: the masked step must not
        // read past it, and the scalar tail takes over.
        std::vector<std::uint8_t> pixels = randomPixels(18, rng);
        const std::vector<std::uint8_t> before = pixels;
        std::uint8_t* p = pixels.data() + static_cast<std::ptrdiff_t>(start) * 4;
        const std::uint8_t* limit = pixels.data() + pixels.size();
        if (field) {
          blendSpanOnField(p, count, limit, c);
        } else {
          blendSpan(p, count, limit, c);
        }
        for (int px = 0; px < 18; ++px) {
          const bool inRun = px >= start && px < start + count;
          const bool blends = inRun && (!field || before[px * 4 + 3] == 0);
          for (int k = 0; k < 4; ++k) {
            const std::size_t i = static_cast<std::size_t>(px) * 4 + k;
            const bool channel = blends && (!field || k < 3);
            const std::uint8_t want =
                channel ? reference(before[i], c.source[k], c.keep) : before[i];
            ASSERT_EQ(pixels[i], want) << "field " << field << " start " << start << " count "
                                       << count << " pixel " << px << " channel " << k;
          }
        }
      }
    }
  }
}

TEST(SpanBlend, OpaqueColourCopiesAndClearColourKeeps) {
  std::mt19937 rng(11);
  std::vector<std::uint8_t> pixels = randomPixels(9, rng);
  const std::vector<std::uint8_t> before = pixels;
  blendSpan(pixels.data(), 9, pixels.data() + pixels.size(), spanColourOf(colour(0, 0, 0, 0)));
  EXPECT_EQ(pixels, before);
  blendSpan(pixels.data(), 9, pixels.data() + pixels.size(), spanColourOf(colour(1, 0, 1, 1)));
  for (int px = 0; px < 9; ++px) {
    EXPECT_EQ(pixels[px * 4 + 0], 255);
    EXPECT_EQ(pixels[px * 4 + 1], 0);
    EXPECT_EQ(pixels[px * 4 + 2], 255);
    EXPECT_EQ(pixels[px * 4 + 3], 255);
  }
}

}  // namespace
}  // namespace scorpius::render::blend
