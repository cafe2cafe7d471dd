#include "render/gl_program.h"

#include <utility>
#include <vector>

namespace scorpius::render {
namespace {

constexpr const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_mvp;
uniform mat3 u_normal;
out vec3 v_normal;
void main() {
  v_normal = u_normal * a_normal;
  gl_Position = u_mvp * vec4(a_pos, 1.0);
}
)";

// A key light from the broadcast side and above plus a weaker fill, so no face goes black.
constexpr const char* kLitFragment = R"(#version 330 core
in vec3 v_normal;
uniform vec4 u_colour;
out vec4 o_colour;
void main() {
  vec3 n = normalize(gl_FrontFacing ? v_normal : -v_normal);
  float key = max(dot(n, normalize(vec3(-0.35, -0.55, 0.76))), 0.0);
  float fill = max(dot(n, normalize(vec3(0.5, 0.6, 0.3))), 0.0);
  o_colour = vec4(u_colour.rgb * (0.32 + 0.58 * key + 0.18 * fill), u_colour.a);
}
)";

constexpr const char* kUnlitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_mvp;
out vec4 v_colour;
out vec2 v_uv;
void main() {
  v_colour = a_colour;
  v_uv = a_uv;
  gl_Position = u_mvp * vec4(a_pos, 1.0);
}
)";

// Two unlit fragment shaders rather than one with a "textured" switch: llvmpipe executes both
// sides of a branch, so the switch made every grass and overlay pixel pay for a texture fetch.
constexpr const char* kPlainFragment = R"(#version 330 core
in vec4 v_colour;
in vec2 v_uv;
out vec4 o_colour;
void main() {
  o_colour = v_colour;
}
)";

constexpr const char* kTexturedFragment = R"(#version 330 core
in vec4 v_colour;
in vec2 v_uv;
uniform sampler2D u_atlas;
out vec4 o_colour;
void main() {
  o_colour = vec4(v_colour.rgb, v_colour.a * texture(u_atlas, v_uv).r);
}
)";

Result<GLuint> compile(const std::string& name, GLenum stage, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  std::vector<char> log(2048);
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteShader(shader);
  std::string text = log.data();
  for (char& c : text) c = (c == '\n') ? ' ' : c;  // one-line errors
  return Error{"shader " + name + ": " + text};
}

}  // namespace

GlProgram::~GlProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}
GlProgram::GlProgram(GlProgram&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  std::swap(id_, other.id_);
  return *this;
}

Result<GlProgram> GlProgram::build(const std::string& name, const char* vertexSource,
                                   const char* fragmentSource) {
  auto vs = compile(name + " (vertex)", GL_VERTEX_SHADER, vertexSource);
  if (!vs) return vs.error();
  auto fs = compile(name + " (fragment)", GL_FRAGMENT_SHADER, fragmentSource);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    glDeleteProgram(program);
    return Error{"shader " + name + ": link failed"};
  }
  return GlProgram(program);
}

Result<GlProgram> buildLitProgram() {
  return GlProgram::build("lit", kLitVertex, kLitFragment);
}
Result<GlProgram> buildPlainProgram() {
  return GlProgram::build("plain", kUnlitVertex, kPlainFragment);
}
Result<GlProgram> buildTexturedProgram() {
  return GlProgram::build("textured", kUnlitVertex, kTexturedFragment);
}

}  // namespace scorpius::render
