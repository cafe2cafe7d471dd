// compareImages: the tolerance rule of rendering-stack.md 3.2 on known-different images.

#include <gtest/gtest.h>

#include "render/image_compare.h"

namespace scorpius::render {
namespace {

Image grey(int w, int h, std::uint8_t v) {
  Image image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h * 4), v)};
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

void shift(Image& image, int pixels, int delta) {
  for (int i = 0; i < pixels; ++i)
    image.rgba[static_cast<std::size_t>(i) * 4 * 7 + 1] += static_cast<std::uint8_t>(delta);
}

TEST(ImageCompare, IdenticalImagesMatch) {
  const CompareResult r = compareImages(grey(64, 32, 90), grey(64, 32, 90));
  EXPECT_TRUE(r.match);
  EXPECT_EQ(r.changedPixels, 0);
  EXPECT_EQ(r.maxDelta, 0);
}

TEST(ImageCompare, SixteenStrayPixelsPassSeventeenFail) {
  Image a = grey(64, 32, 90), b = a;
  shift(b, 16, 38);  // the size of a flipped GL_LINES end point (rendering-stack.md 3)
  CompareResult r = compareImages(a, b);
  EXPECT_TRUE(r.match);
  EXPECT_EQ(r.differingPixels, 16);
  EXPECT_EQ(r.maxDelta, 38);
  shift(b, 17, 38);
  r = compareImages(a, b);
  EXPECT_FALSE(r.match);
  EXPECT_EQ(r.differingPixels, 17);
}

TEST(ImageCompare, OffByTwoEverywhereStillMatchesOffByThreeDoesNot) {
  Image a = grey(40, 40, 100), b = grey(40, 40, 102), c = grey(40, 40, 103);
  const CompareResult within = compareImages(a, b);
  EXPECT_TRUE(within.match);
  EXPECT_EQ(within.changedPixels, 1600);
  EXPECT_EQ(within.differingPixels, 0);
  EXPECT_FALSE(compareImages(a, c).match);
}

TEST(ImageCompare, AlphaIsIgnored) {
  Image a = grey(8, 8, 50), b = a;
  b.rgba[3] = 0;
  EXPECT_EQ(compareImages(a, b).changedPixels, 0);
}

TEST(ImageCompare, DifferentSizesNeverMatch) {
  const CompareResult r = compareImages(grey(8, 8, 1), grey(8, 9, 1));
  EXPECT_FALSE(r.match);
  EXPECT_EQ(r.differingPixels, 72);
}

TEST(ImageCompare, DiffMarksDifferencesRedOnDimmedGrey) {
  Image a = grey(10, 10, 200), b = a;
  const std::size_t o = b.pixelOffset(3, 4);
  b.rgba[o] = 0;
  const CompareResult r = compareImages(a, b);
  EXPECT_EQ(r.boxLeft, 3);
  EXPECT_EQ(r.boxTop, 4);
  EXPECT_EQ(r.boxRight, 3);
  EXPECT_EQ(r.diff.rgba[o], 255);
  EXPECT_EQ(r.diff.rgba[o + 1], 0);
  const std::size_t other = b.pixelOffset(0, 0);
  EXPECT_EQ(r.diff.rgba[other], r.diff.rgba[other + 1]);  // grey
  EXPECT_LT(r.diff.rgba[other], 200);                     // dimmed
  EXPECT_EQ(r.summary(), "1 pixels beyond tolerance, 1 changed, max delta 200, in box (3,4)-(3,4)");
}

}  // namespace
}  // namespace scorpius::render
