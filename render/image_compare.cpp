#include "render/image_compare.h"

#include <algorithm>
#include <cstdlib>

namespace scorpius::render {
namespace {

void paint(Image& image, std::size_t offset, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  image.rgba[offset] = r;
  image.rgba[offset + 1] = g;
  image.rgba[offset + 2] = b;
  image.rgba[offset + 3] = 255;
}

// A dimmed grey copy keeps the picture recognisable while the coloured pixels stand out.
std::uint8_t dimmedGrey(const std::uint8_t* p) {
  const int luma = (p[0] * 30 + p[1] * 59 + p[2] * 11) / 100;
  return static_cast<std::uint8_t>(40 + luma / 3);
}

}  // namespace

std::string CompareResult::summary() const {
  std::string text = std::to_string(differingPixels) + " pixels beyond tolerance, " +
                     std::to_string(changedPixels) + " changed, max delta " +
                     std::to_string(maxDelta);
  if (boxRight >= boxLeft) {
    text += ", in box (" + std::to_string(boxLeft) + "," + std::to_string(boxTop) + ")-(" +
            std::to_string(boxRight) + "," + std::to_string(boxBottom) + ")";
  }
  return text;
}

CompareResult compareImages(const Image& expected, const Image& actual,
                            const Tolerance& tolerance) {
  CompareResult result;
  result.diff = expected;
  if (expected.width != actual.width || expected.height != actual.height) {
    result.differingPixels =
        std::max(expected.width * expected.height, actual.width * actual.height);
    result.changedPixels = result.differingPixels;
    result.maxDelta = 255;
    return result;
  }
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const std::size_t o = expected.pixelOffset(x, y);
      const std::uint8_t* a = &expected.rgba[o];
      const std::uint8_t* b = &actual.rgba[o];
      int delta = 0;
      for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(int{a[c]} - int{b[c]}));
      result.maxDelta = std::max(result.maxDelta, delta);
      if (delta == 0) {
        const std::uint8_t grey = dimmedGrey(a);
        paint(result.diff, o, grey, grey, grey);
        continue;
      }
      ++result.changedPixels;
      if (delta <= tolerance.maxChannelDelta) {
        paint(result.diff, o, 255, 220, 0);
        continue;
      }
      paint(result.diff, o, 255, 0, 0);
      if (result.differingPixels++ == 0) {
        result.boxLeft = result.boxRight = x;
        result.boxTop = result.boxBottom = y;
      }
      result.boxLeft = std::min(result.boxLeft, x);
      result.boxRight = std::max(result.boxRight, x);
      result.boxTop = std::min(result.boxTop, y);
      result.boxBottom = std::max(result.boxBottom, y);
    }
  }
  result.match = result.differingPixels <= tolerance.maxDifferingPixels;
  return result;
}

}  // namespace scorpius::render
