#pragma once
// Golden-image comparison on decoded RGB pixels (never on PNG bytes: zlib and libpng versions
// change the bytes but not the pixels, rendering-stack.md 3).
//
// Default tolerance: a pixel differs when one of R, G, B is off by more than 2, and at most 16
// such pixels may differ. Why (rendering-stack.md 3 and 3.1): the same llvmpipe on the same CPU
// level is bit-exact; another CPU level moves up to ~1% of pixels by 1 and flips the odd GL_LINES
// end point (at most 1 pixel with a delta > 2 measured), while the smallest real regression
// measured (one label digit changed) moves 62 pixels by up to 193. 16 sits well between the two.

#include <string>

#include "render/image.h"

namespace scorpius::render {

struct Tolerance {
  int maxChannelDelta = 2;  // a pixel counts as differing when some |a - b| exceeds this
  int maxDifferingPixels = 16;
};

struct CompareResult {
  bool match = false;
  int differingPixels = 0;  // pixels beyond maxChannelDelta (all pixels if the sizes differ)
  int changedPixels = 0;    // pixels with any difference at all
  int maxDelta = 0;         // largest channel difference seen
  int boxLeft = 0, boxTop = 0, boxRight = -1, boxBottom = -1;  // bounds of differing pixels
  Image diff;  // dimmed grey copy of `expected`; red = beyond tolerance, yellow = within it
  [[nodiscard]] std::string summary() const;
};

CompareResult compareImages(const Image& expected, const Image& actual,
                            const Tolerance& tolerance = {});

}  // namespace scorpius::render
