#pragma once
// TextRaster: one line of DejaVu Sans drawn by FreeType straight into an RGBA image on the CPU,
// for the captions of a contact sheet (composed after rendering, outside any GL context).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>

#include "render/image.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};

class TextRaster {
 public:
  // Opens `fontFile` (e.g. /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf).
  static Result<std::unique_ptr<TextRaster>> open(const std::filesystem::path& fontFile);
  ~TextRaster();
  TextRaster(const TextRaster&) = delete;
  TextRaster& operator=(const TextRaster&) = delete;

  // Advance width of `text` in pixels at `size_px`.
  int width(std::string_view text, int size_px);
  // Blends `text` into `image` with its baseline at y = baseline, starting at x = left; pixels
  // outside the image are clipped. Characters outside printable ASCII are drawn as '?'.
  void draw(render::Image& image, std::string_view text, int left, int baseline, int size_px,
            Rgb8 colour);

 private:
  struct Face;
  explicit TextRaster(std::unique_ptr<Face> face);
  std::unique_ptr<Face> face_;
};

}  // namespace scorpius::cli
