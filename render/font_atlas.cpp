#include "render/font_atlas.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace scorpius::render {

struct FontAtlas::Faces {
  FT_Library library = nullptr;
  FT_Face regular = nullptr;
  FT_Face bold = nullptr;
  ~Faces() {
    if (regular != nullptr) FT_Done_Face(regular);
    if (bold != nullptr) FT_Done_Face(bold);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

namespace {

constexpr int kAtlasWidth = 512;
constexpr int kFirstChar = 32;
constexpr int kLastChar = 126;

Result<FT_Face> openFace(FT_Library library, const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    return Error{file.string() + ": font file not found"};
  FT_Face face = nullptr;
  if (FT_New_Face(library, file.c_str(), 0, &face) != 0) {
    return Error{file.string() + ": FreeType cannot open this font"};
  }
  return face;
}

int glyphIndex(char c) {
  const int code = static_cast<unsigned char>(c);
  return (code < kFirstChar || code > kLastChar) ? '?' - kFirstChar : code - kFirstChar;
}

}  // namespace

Result<std::unique_ptr<FontAtlas>> FontAtlas::create(const std::filesystem::path& fontDir) {
  auto faces = std::make_unique<Faces>();
  if (FT_Init_FreeType(&faces->library) != 0) return Error{"freetype: initialisation failed"};
  auto regular = openFace(faces->library, fontDir / "DejaVuSans.ttf");
  if (!regular) return regular.error();
  faces->regular = *regular;
  auto bold = openFace(faces->library, fontDir / "DejaVuSans-Bold.ttf");
  if (!bold) return bold.error();
  faces->bold = *bold;
  return std::unique_ptr<FontAtlas>(new FontAtlas(std::move(faces)));
}

FontAtlas::FontAtlas(std::unique_ptr<Faces> faces) : faces_(std::move(faces)) {}

FontAtlas::~FontAtlas() {
  for (auto& [key, atlas] : atlases_) glDeleteTextures(1, &atlas.texture);
}

FontAtlas::Atlas FontAtlas::build(int size_px, bool bold) {
  FT_Face face = bold ? faces_->bold : faces_->regular;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size_px));
  Atlas atlas;
  atlas.ascender = static_cast<float>(face->size->metrics.ascender) / 64.0f;
  atlas.descender = static_cast<float>(-face->size->metrics.descender) / 64.0f;
  const int rowHeight = static_cast<int>(std::ceil(atlas.ascender + atlas.descender)) + 2;
  std::vector<std::uint8_t> pixels;
  int penX = 1, penY = 1;
  for (int code = kFirstChar; code <= kLastChar; ++code) {
    if (FT_Load_Char(face, static_cast<FT_ULong>(code), FT_LOAD_RENDER) != 0) continue;
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    const int w = static_cast<int>(bitmap.width), h = static_cast<int>(bitmap.rows);
    if (penX + w + 1 > kAtlasWidth) {
      penX = 1;
      penY += std::max(rowHeight, h + 2);
    }
    pixels.resize(static_cast<std::size_t>(kAtlasWidth) *
                      static_cast<std::size_t>(penY + std::max(rowHeight, h + 2)),
                  0);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        pixels[static_cast<std::size_t>((penY + y) * kAtlasWidth + penX + x)] =
            bitmap.buffer[y * bitmap.pitch + x];
      }
    }
    Glyph& g = atlas.glyphs[static_cast<std::size_t>(code - kFirstChar)];
    g.advance = static_cast<float>(face->glyph->advance.x) / 64.0f;
    g.left = static_cast<float>(face->glyph->bitmap_left);
    g.top = static_cast<float>(face->glyph->bitmap_top);
    g.width = static_cast<float>(w);
    g.height = static_cast<float>(h);
    g.u0 = static_cast<float>(penX);
    g.v0 = static_cast<float>(penY);
    g.u1 = static_cast<float>(penX + w);
    g.v1 = static_cast<float>(penY + h);
    penX += w + 2;
  }
  const int height = static_cast<int>(pixels.size() / kAtlasWidth);
  for (auto& g : atlas.glyphs) {  // texel rectangles to normalised coordinates
    g.u0 /= kAtlasWidth, g.u1 /= kAtlasWidth;
    g.v0 /= static_cast<float>(height), g.v1 /= static_cast<float>(height);
  }
  glGenTextures(1, &atlas.texture);
  glBindTexture(GL_TEXTURE_2D, atlas.texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kAtlasWidth, height, 0, GL_RED, GL_UNSIGNED_BYTE,
               pixels.data());
  // Glyph quads are placed on whole pixels at their rasterised size, so NEAREST is exact.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  atlas.coverage = Coverage{kAtlasWidth, height, std::move(pixels)};
  return atlas;
}

const FontAtlas::Atlas& FontAtlas::atlasFor(float size_px, bool bold) {
  const int size = std::clamp(static_cast<int>(std::lround(size_px)), 6, 160);
  const auto key = std::make_pair(bold, size);
  auto it = atlases_.find(key);
  if (it == atlases_.end()) it = atlases_.emplace(key, build(size, bold)).first;
  return it->second;
}

const FontAtlas::Coverage* FontAtlas::coverageOf(GLuint texture) const {
  for (const auto& [key, atlas] : atlases_) {
    if (atlas.texture == texture) return &atlas.coverage;
  }
  return nullptr;
}

Eigen::Vector2f FontAtlas::measure(std::string_view text, float size_px, bool bold) {
  const Atlas& atlas = atlasFor(size_px, bold);
  float width = 0.0f;
  for (char c : text) width += atlas.glyphs[static_cast<std::size_t>(glyphIndex(c))].advance;
  return {width, atlas.ascender + atlas.descender};
}

void FontAtlas::appendText(VertexBatch& batch, std::string_view text, const Eigen::Vector2f& at,
                           float size_px, TextAnchor anchor, const Rgba& colour, bool bold) {
  const Eigen::Vector2f box = measure(text, size_px, bold);
  const Atlas& atlas = atlasFor(size_px, bold);
  const int a = static_cast<int>(anchor);
  const float fx = static_cast<float>(a % 3) * 0.5f;  // 0 left, 0.5 centre, 1 right
  const float fy = static_cast<float>(a / 3) * 0.5f;  // 0 top, 0.5 middle, 1 bottom
  // Whole-pixel origin: glyph bitmaps then map texel to pixel, crisp and deterministic.
  float penX = std::round(at.x() - fx * box.x());
  const float baseline = std::round(at.y() - fy * box.y() + atlas.ascender);
  batch.begin(GL_TRIANGLES, Space::Screen, 1.0f, atlas.texture);
  for (char c : text) {
    const Glyph& g = atlas.glyphs[static_cast<std::size_t>(glyphIndex(c))];
    if (g.width > 0 && g.height > 0) {
      const float x0 = penX + g.left, y0 = baseline - g.top;
      const float x1 = x0 + g.width, y1 = y0 + g.height;
      batch.add({x0, y0, 0}, colour, g.u0, g.v0);
      batch.add({x1, y0, 0}, colour, g.u1, g.v0);
      batch.add({x1, y1, 0}, colour, g.u1, g.v1);
      batch.add({x0, y0, 0}, colour, g.u0, g.v0);
      batch.add({x1, y1, 0}, colour, g.u1, g.v1);
      batch.add({x0, y1, 0}, colour, g.u0, g.v1);
    }
    penX += g.advance;
  }
}

}  // namespace scorpius::render
