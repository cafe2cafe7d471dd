// GlFramebuffer's read-back (render/gl_framebuffer.h): rows read top-down with
// GL_MESA_pack_invert, a chunk per call, must give the bytes of the bottom-up read and its
// reversed copy, and hand every row to the band callback once, in order, for image heights
// that are not multiples of a band or a chunk.

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "render/gl_framebuffer.h"
#include "render/osmesa_context.h"

namespace scorpius::render {
namespace {

// GL row y (counted from the bottom) gets a colour of its own, and a few column blocks a
// second one, so rows and columns in the wrong place show.
void paintRowsAndBlocks(int width, int height) {
  glEnable(GL_SCISSOR_TEST);
  for (int y = 0; y < height; ++y) {
    glScissor(0, y, width, 1);
    const int red = y % 256, green = y / 256;  // whole steps of 1/255: exact in 8 bits
    glClearColor(static_cast<float>(red) / 255.0f, static_cast<float>(green) / 255.0f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  for (int x = 3; x + 5 < width; x += 11) {
    glScissor(x, x % 7, 5, height / 3);
    glClearColor(1.0f, 1.0f, static_cast<float>(x) / 255.0f, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

struct ReadBack {
  Image image;
  std::vector<std::pair<int, int>> bands;
};

ReadBack drawAndRead(int width, int height, bool msaa, bool packInvert) {
  auto framebuffer = GlFramebuffer::create(width, height, msaa, packInvert);
  EXPECT_TRUE(framebuffer.ok()) << framebuffer.error().message;
  ReadBack result;
  if (!framebuffer.ok()) return result;
  framebuffer->bindForDrawing();
  paintRowsAndBlocks(width, height);
  framebuffer->readInto(result.image, [&](Image& image, int begin, int end) {
    EXPECT_EQ(&image, &result.image);
    result.bands.emplace_back(begin, end);
  });
  return result;
}

void expectEveryRowOnceInOrder(const ReadBack& read, int height) {
  ASSERT_FALSE(read.bands.empty());
  int next = 0;
  for (const auto& [begin, end] : read.bands) {
    EXPECT_EQ(begin, next);
    EXPECT_GT(end, begin);
    EXPECT_LE(end - begin, GlFramebuffer::kBandRows);
    next = end;
  }
  EXPECT_EQ(next, height);
}

TEST(GlFramebuffer, TopDownReadGivesTheBytesOfTheFlippedCopy) {
  auto context = createOsMesaContext(16, 16);
  ASSERT_TRUE(context.ok()) << context.error().message;
  // 300 rows: two whole 128-row chunks and a partial one, and a partial last band.
  for (const bool msaa : {false, true}) {
    constexpr int kWidth = 45, kHeight = 300;
    const ReadBack topDown = drawAndRead(kWidth, kHeight, msaa, true);
    const ReadBack flipped = drawAndRead(kWidth, kHeight, msaa, false);
    ASSERT_EQ(topDown.image.width, kWidth);
    ASSERT_EQ(topDown.image.height, kHeight);
    EXPECT_TRUE(topDown.image.rgba == flipped.image.rgba) << "msaa " << msaa;
    expectEveryRowOnceInOrder(topDown, kHeight);
    expectEveryRowOnceInOrder(flipped, kHeight);
    // Image row 0 is GL's top row (y = 299: red 299 % 256 = 43, green 1); column 0 is
    // outside every block.
    const std::uint8_t* first = topDown.image.rgba.data() + topDown.image.pixelOffset(0, 0);
    EXPECT_EQ(first[0], 43);
    EXPECT_EQ(first[1], 1);
    const std::uint8_t* last = topDown.image.rgba.data() + topDown.image.pixelOffset(0, 299);
    EXPECT_EQ(last[0], 0);
    EXPECT_EQ(last[1], 0);
  }
}

}  // namespace
}  // namespace scorpius::render
