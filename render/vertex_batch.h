#pragma once
// VertexBatch: unlit triangles, lines and glyph quads collected on the CPU, uploaded in one
// buffer and drawn as ranges (one draw call per DrawList command measured no slower than
// batching, rendering-stack.md 2.1, and keeps line widths and blending per command).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/draw_list.h"
#include "render/gl_api.h"

namespace scorpius::render {

struct UnlitVertex {
  float x, y, z;
  float r, g, b, a;
  float u, v;
};

struct DrawRange {
  GLenum mode = GL_TRIANGLES;
  GLint first = 0;
  GLsizei count = 0;
  float lineWidth_px = 1.0f;
  Space space = Space::World;
  GLuint texture = 0;  // glyph atlas, 0 for plain colour
};

class VertexBatch {
 public:
  // Starts a range; vertices added until the next begin() belong to it.
  void begin(GLenum mode, Space space, float lineWidth_px = 1.0f, GLuint texture = 0);
  void add(const Eigen::Vector3f& p, const Rgba& c, float u = 0.0f, float v = 0.0f);
  void addQuad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
               const Eigen::Vector3f& d, const Rgba& colour);  // two triangles a-b-c, a-c-d
  void clear();

  [[nodiscard]] const std::vector<UnlitVertex>& vertices() const { return vertices_; }
  [[nodiscard]] const std::vector<DrawRange>& ranges() const { return ranges_; }

 private:
  std::vector<UnlitVertex> vertices_;
  std::vector<DrawRange> ranges_;
};

// The GPU side: a VAO and a stream buffer re-filled each time a batch is drawn.
class VertexStream {
 public:
  VertexStream();
  ~VertexStream();
  VertexStream(const VertexStream&) = delete;
  VertexStream& operator=(const VertexStream&) = delete;

  void upload(const VertexBatch& batch);
  // Draws the uploaded ranges of one space with `mvp` (the program must be bound).
  void draw(const VertexBatch& batch, Space space, GLint mvpLocation, GLint texturedLocation,
            const Eigen::Matrix4f& mvp) const;

 private:
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
};

}  // namespace scorpius::render
