#include "render/vertex_batch.h"

#include <cstddef>

namespace scorpius::render {

void VertexBatch::begin(GLenum mode, Space space, float lineWidth_px, GLuint texture) {
  if (!ranges_.empty() && (mode == GL_TRIANGLES || mode == GL_LINES)) {
    const DrawRange& last = ranges_.back();
    if (last.mode == mode && last.space == space && last.texture == texture &&
        last.lineWidth_px == lineWidth_px) {
      return;  // continue the previous range: same state, so one draw call
    }
  }
  ranges_.push_back(
      DrawRange{mode, static_cast<GLint>(vertices_.size()), 0, lineWidth_px, space, texture});
}

void VertexBatch::add(const Eigen::Vector3f& p, const Rgba& c, float u, float v) {
  vertices_.push_back(UnlitVertex{p.x(), p.y(), p.z(), c.r, c.g, c.b, c.a, u, v});
  ++ranges_.back().count;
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
  vertices_.clear();
  ranges_.clear();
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

void VertexStream::upload(const VertexBatch& batch) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto bytes = static_cast<GLsizeiptr>(batch.vertices().size() * sizeof(UnlitVertex));
  glBufferData(GL_ARRAY_BUFFER, bytes, batch.vertices().data(), GL_STREAM_DRAW);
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
    glDrawArrays(range.mode, range.first, range.count);
  }
}

}  // namespace scorpius::render
