#pragma once
// FontAtlas: DejaVu Sans (regular and bold) rasterised by FreeType into one R8 glyph atlas per
// pixel size, built on first use; text becomes textured quads in a VertexBatch. One atlas draw
// is not measurable inside a full frame, where per-string textures cost 6 ms
// (rendering-stack.md 5).

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "render/draw_list.h"
#include "render/gl_api.h"
#include "render/vertex_batch.h"
#include "soccer/result.h"

namespace scorpius::render {

class FontAtlas {
 public:
  // Opens <fontDir>/DejaVuSans.ttf and <fontDir>/DejaVuSans-Bold.ttf.
  static Result<std::unique_ptr<FontAtlas>> create(const std::filesystem::path& fontDir);
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  // Appends `text` as glyph quads (Screen space) so that its box's `anchor` point sits at `at`.
  void appendText(VertexBatch& batch, std::string_view text, const Eigen::Vector2f& at,
                  float size_px, TextAnchor anchor, const Rgba& colour, bool bold);
  // Width and height (ascender to descender) of `text` in pixels.
  Eigen::Vector2f measure(std::string_view text, float size_px, bool bold);

  // The coverage texels (R8, rows top first) of the atlas uploaded as `texture`, kept so the
  // CPU can draw glyph quads exactly as GL samples them (screen_compositor.h); nullptr when
  // `texture` is not one of this atlas's.
  struct Coverage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> texels;
  };
  [[nodiscard]] const Coverage* coverageOf(GLuint texture) const;

 private:
  struct Glyph {
    float advance = 0, left = 0, top = 0, width = 0, height = 0;
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  };
  struct Atlas {
    GLuint texture = 0;
    float ascender = 0, descender = 0;
    std::array<Glyph, 95> glyphs{};  // ASCII 32..126
    Coverage coverage;
  };
  struct Faces;
  explicit FontAtlas(std::unique_ptr<Faces> faces);
  const Atlas& atlasFor(float size_px, bool bold);
  Atlas build(int size_px, bool bold);

  std::unique_ptr<Faces> faces_;
  std::map<std::pair<bool, int>, Atlas> atlases_;
};

}  // namespace scorpius::render
