#include "render/vertex_batch.h"

#include <cstddef>

namespace scorpius::render {

void VertexBatch::begin(GLenum mode, Space space, float lineWidth_px, GLuint texture) {
  const std::size_t s = index(space);
  if (lastRange_[s] != 0 && (mode == GL_TRIANGLES || mode == GL_LINES)) {
    const DrawRange& last = ranges_[lastRange_[s] - 1];
    if (last.mode == mode && last.texture == texture && last.lineWidth_px == lineWidth_px) {
      current_ = lastRange_[s] - 1;  // continue it: same state, so one draw call
      return;
    }
  }
  ranges_.push_back(
      DrawRange{mode, static_cast<GLint>(vertices_[s].size()), 0, lineWidth_px, space, texture});
  current_ = ranges_.size() - 1;
  lastRange_[s] = ranges_.size();
}

void VertexBatch::add(const Eigen::Vector3f& p, const Rgba& c, float u, float v) {
  DrawRange& range = ranges_[current_];
  vertices_[index(range.space)].push_back(
      UnlitVertex{p.x(), p.y(), p.z(), c.r, c.g, c.b, c.a, u, v});
  ++range.count;
}

void VertexBatch::addQuad(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                          const Eigen::Vector3f& c, const Eigen::Vector3f& d, const Rgba& colour) {
  add(a, colour);
  add(b, colour);
  add(c, colour);
  add(a, colour);
  add(c, colour);
  add(d, colour);
}

void VertexBatch::clear() {
  vertices_[0].clear();
  vertices_[1].clear();
  ranges_.clear();
  lastRange_[0] = lastRange_[1] = 0;
  current_ = 0;
}

VertexStream::VertexStream() {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  constexpr GLsizei kStride = sizeof(UnlitVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(offsetof(UnlitVertex, x)));  // NOLINT
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(offsetof(UnlitVertex, r)));  // NOLINT
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(offsetof(UnlitVertex, u)));  // NOLINT
  glBindVertexArray(0);
}

VertexStream::~VertexStream() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void VertexStream::upload(const VertexBatch& batch, bool withScreen) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto& world = batch.vertices(Space::World);
  const auto& screen = batch.vertices(Space::Screen);
  const auto worldBytes = static_cast<GLsizeiptr>(world.size() * sizeof(UnlitVertex));
  const auto screenBytes =
      withScreen ? static_cast<GLsizeiptr>(screen.size() * sizeof(UnlitVertex)) : GLsizeiptr{0};
  glBufferData(GL_ARRAY_BUFFER, worldBytes + screenBytes, nullptr, GL_STREAM_DRAW);
  if (worldBytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, worldBytes, world.data());
  if (screenBytes > 0) glBufferSubData(GL_ARRAY_BUFFER, worldBytes, screenBytes, screen.data());
  screenFirst_ = static_cast<GLint>(world.size());
}

void VertexStream::draw(const VertexBatch& batch, Space space, const UnlitPrograms& programs,
                        const Eigen::Matrix4f& mvp) const {
  glBindVertexArray(vao_);
  GLuint boundProgram = 0, boundTexture = 0;
  for (const DrawRange& range : batch.ranges()) {
    if (range.space != space || range.count == 0) continue;
    const bool textured = range.texture != 0;
    const GLuint program = textured ? programs.textured : programs.plain;
    if (program != boundProgram) {
      boundProgram = program;
      glUseProgram(program);
      glUniformMatrix4fv(textured ? programs.texturedMvp : programs.plainMvp, 1, GL_FALSE,
                         mvp.data());
    }
    if (textured && range.texture != boundTexture) {
      boundTexture = range.texture;
      glBindTexture(GL_TEXTURE_2D, boundTexture);
    }
    if (range.mode == GL_LINES || range.mode == GL_LINE_STRIP || range.mode == GL_LINE_LOOP) {
      glLineWidth(range.lineWidth_px);
    }
    glDrawArrays(range.mode, range.first + (space == Space::Screen ? screenFirst_ : 0),
                 range.count);
  }
}

}  // namespace scorpius::render
