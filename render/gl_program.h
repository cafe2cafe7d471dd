#pragma once
// GlProgram: a linked GLSL program and its uniform locations; the three programs the renderer
// uses (lit meshes, plain coloured triangles and lines, glyph-textured quads) are built by name.

#include <string>

#include "render/gl_api.h"
#include "soccer/result.h"

namespace scorpius::render {

class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(GlProgram&& other) noexcept;
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  static Result<GlProgram> build(const std::string& name, const char* vertexSource,
                                 const char* fragmentSource);
  [[nodiscard]] GLuint id() const { return id_; }
  [[nodiscard]] GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  explicit GlProgram(GLuint id) : id_(id) {}
  GLuint id_ = 0;
};

// Lambert-lit meshes: attributes 0 = position, 1 = normal; uniforms u_mvp, u_normal, u_colour.
Result<GlProgram> buildLitProgram();
// Unlit vertices: 0 = position, 1 = colour, 2 = atlas uv; uniform u_mvp. The plain program
// draws the vertex colour; the textured one multiplies its alpha by the R8 atlas (u_atlas).
Result<GlProgram> buildPlainProgram();
Result<GlProgram> buildTexturedProgram();

}  // namespace scorpius::render
