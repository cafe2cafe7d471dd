#pragma once
// GlProgram: a linked GLSL program and its uniform locations; the two programs the renderer
// uses (lit meshes, unlit coloured/textured triangles and lines) are built by name.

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
// Unlit vertices: 0 = position, 1 = colour, 2 = atlas uv; uniforms u_mvp, u_textured, u_atlas.
Result<GlProgram> buildUnlitProgram();

}  // namespace scorpius::render
