#include "png_canvas.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace scorpius::agent::plot {

struct PngCanvas::Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Font() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

PngCanvas::PngCanvas(int width_px, int height_px, Rgb background, const std::string& fontPath)
    : width_(width_px),
      height_(height_px),
      rgb_(static_cast<std::size_t>(width_px) * height_px * 3) {
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = background.r;
    rgb_[i + 1] = background.g;
    rgb_[i + 2] = background.b;
  }
  auto font = std::make_unique<Font>();
  if (!fontPath.empty() && FT_Init_FreeType(&font->library) == 0 &&
      FT_New_Face(font->library, fontPath.c_str(), 0, &font->face) == 0) {
    font_ = std::move(font);
  }
}

PngCanvas::~PngCanvas() = default;

Rgb PngCanvas::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void PngCanvas::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  rgb_[i] = c.r;
  rgb_[i + 1] = c.g;
  rgb_[i + 2] = c.b;
}

void PngCanvas::fillRect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y) {
    for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) set(x, y, c);
  }
}

void PngCanvas::line(double x0, double y0, double x1, double y1, Rgb c, int width_px) {
  // Stamps a square brush along the segment every half pixel.
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2.0)));
  const int lo = -(width_px - 1) / 2;
  const int hi = width_px / 2;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = lo; dy <= hi; ++dy) {
      for (int dx = lo; dx <= hi; ++dx) set(x + dx, y + dy, c);
    }
  }
}

int PngCanvas::text(int x, int y, const std::string& s, int size_px, Rgb c) {
  if (!font_) return 0;
  FT_Set_Pixel_Sizes(font_->face, 0, static_cast<FT_UInt>(size_px));
  int penX = x;
  for (const unsigned char ch : s) {
    if (FT_Load_Char(font_->face, ch, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = font_->face->glyph;
    for (unsigned row = 0; row < g->bitmap.rows; ++row) {
      for (unsigned col = 0; col < g->bitmap.width; ++col) {
        const double a = g->bitmap.buffer[row * g->bitmap.pitch + col] / 255.0;
        if (a <= 0.0) continue;
        const int px = penX + g->bitmap_left + static_cast<int>(col);
        const int py = y - g->bitmap_top + static_cast<int>(row);
        if (px < 0 || py < 0 || px >= width_ || py >= height_) continue;
        const Rgb under = at(px, py);
        auto mix = [a](std::uint8_t from, std::uint8_t to) {
          return static_cast<std::uint8_t>(std::lround(from + a * (to - from)));
        };
        set(px, py, {mix(under.r, c.r), mix(under.g, c.g), mix(under.b, c.b)});
      }
    }
    penX += static_cast<int>(g->advance.x >> 6);
  }
  return penX - x;
}

int PngCanvas::textWidth(const std::string& s, int size_px) {
  if (!font_) return 0;
  FT_Set_Pixel_Sizes(font_->face, 0, static_cast<FT_UInt>(size_px));
  int w = 0;
  for (const unsigned char ch : s) {
    if (FT_Load_Char(font_->face, ch, FT_LOAD_DEFAULT) == 0) {
      w += static_cast<int>(font_->face->glyph->advance.x >> 6);
    }
  }
  return w;
}

Status PngCanvas::writePng(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) return Error{path + ": cannot open for writing"};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    std::remove(tmp.c_str());
    return Error{path + ": PNG encoding failed"};
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width_), static_cast<png_uint_32>(height_), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height_; ++y) {
    png_write_row(png, &rgb_[static_cast<std::size_t>(y) * width_ * 3]);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) {
    std::remove(tmp.c_str());
    return Error{path + ": write failed"};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{path + ": rename failed: " + ec.message()};
  return Ok{};
}

}  // namespace scorpius::agent::plot
