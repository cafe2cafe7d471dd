#include "monitor/text_raster.h"

#include <ft2build.h>
#include FT_FREETYPE_H

namespace scorpius::cli {
namespace {

FT_ULong printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 32 && u < 127 ? u : static_cast<FT_ULong>('?');
}

std::uint8_t blend(std::uint8_t under, std::uint8_t over, unsigned coverage) {
  return static_cast<std::uint8_t>((under * (255U - coverage) + over * coverage + 127U) / 255U);
}

}  // namespace

struct TextRaster::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

TextRaster::TextRaster(std::unique_ptr<Face> face) : face_(std::move(face)) {}
TextRaster::~TextRaster() = default;

Result<std::unique_ptr<TextRaster>> TextRaster::open(const std::filesystem::path& fontFile) {
  auto face = std::make_unique<Face>();
  if (FT_Init_FreeType(&face->library) != 0) return Error{"freetype: initialisation failed"};
  if (FT_New_Face(face->library, fontFile.c_str(), 0, &face->face) != 0) {
    return Error{fontFile.string() + ": cannot load the font (install fonts-dejavu-core)"};
  }
  return std::unique_ptr<TextRaster>(new TextRaster(std::move(face)));
}

int TextRaster::width(std::string_view text, int size_px) {
  FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(size_px));
  long advance = 0;
  for (char c : text) {
    if (FT_Load_Char(face_->face, printable(c), FT_LOAD_DEFAULT) != 0) continue;
    advance += face_->face->glyph->advance.x;
  }
  return static_cast<int>(advance >> 6);
}

void TextRaster::draw(render::Image& image, std::string_view text, int left, int baseline,
                      int size_px, Rgb8 colour) {
  FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(size_px));
  long penX = static_cast<long>(left) << 6;  // 26.6 fixed point, as FreeType advances
  for (char c : text) {
    if (FT_Load_Char(face_->face, printable(c), FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face_->face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    const int x0 = static_cast<int>(penX >> 6) + g->bitmap_left;
    const int y0 = baseline - g->bitmap_top;
    for (int row = 0; row < static_cast<int>(bm.rows); ++row) {
      const int y = y0 + row;
      if (y < 0 || y >= image.height) continue;
      for (int col = 0; col < static_cast<int>(bm.width); ++col) {
        const int x = x0 + col;
        if (x < 0 || x >= image.width) continue;
        const unsigned coverage = bm.buffer[row * bm.pitch + col];
        if (coverage == 0) continue;
        std::uint8_t* p = &image.rgba[image.pixelOffset(x, y)];
        p[0] = blend(p[0], colour.r, coverage);
        p[1] = blend(p[1], colour.g, coverage);
        p[2] = blend(p[2], colour.b, coverage);
        p[3] = 255;
      }
    }
    penX += g->advance.x;
  }
}

}  // namespace scorpius::cli
