#pragma once
// Image: an 8-bit RGBA picture, rows top to bottom, as the renderer returns it and PNGs hold it.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scorpius::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  [[nodiscard]] std::size_t pixelOffset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           4U;
  }
};

}  // namespace scorpius::render
