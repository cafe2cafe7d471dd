#pragma once
// VertexBatch: unlit triangles, lines and glyph quads collected on the CPU, uploaded in one
// buffer and drawn as ranges. World and screen vertices are kept apart, because the renderer
// draws them in two passes (world with depth test, then screen on top): so a GL_TRIANGLES or
// GL_LINES range continues the previous range *of its space* when mode, line width and
// texture match, even when ranges of the other space came in between (an area outline, its
// home disc and its screen label per player were three ranges per player; now the labels of
// all players are one). Drawing order within each pass, and so blending, stay exactly those
// of the commands; each draw call llvmpipe is spared saves 2-3 us (docs/rendering.md).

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
  GLint first = 0;  // index into vertices(space)
  GLsizei count = 0;
  float lineWidth_px = 1.0f;
  Space space = Space::World;
  GLuint texture = 0;  // glyph atlas, 0 for plain colour
};

class VertexBatch {
 public:
  // Starts a range; vertices added until the next begin() belong to it. A GL_TRIANGLES or
  // GL_LINES range continues the previous one when mode, space, width and texture match.
  void begin(GLenum mode, Space space, float lineWidth_px = 1.0f, GLuint texture = 0);
  void add(const Eigen::Vector3f& p, const Rgba& c, float u = 0.0f, float v = 0.0f);
  void addQuad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
               const Eigen::Vector3f& d, const Rgba& colour);  // two triangles a-b-c, a-c-d
  void clear();

  [[nodiscard]] const std::vector<UnlitVertex>& vertices(Space space) const {
    return vertices_[index(space)];
  }
  [[nodiscard]] const std::vector<DrawRange>& ranges() const { return ranges_; }

 private:
  static std::size_t index(Space space) { return space == Space::Screen ? 1 : 0; }
  std::vector<UnlitVertex> vertices_[2];  // World, Screen
  std::vector<DrawRange> ranges_;
  std::size_t lastRange_[2] = {0, 0};  // per space: 1 + index into ranges_, 0 for none
  std::size_t current_ = 0;            // the range add() appends to
};

// The two unlit programs: untextured ranges use the plain one, whose fragment shader is only a
// colour (llvmpipe runs both sides of a shader branch, so one program with a "textured" switch
// paid for a texture fetch on every grass and overlay pixel); glyph quads use the textured one.
struct UnlitPrograms {
  GLuint plain = 0;
  GLint plainMvp = -1;
  GLuint textured = 0;
  GLint texturedMvp = -1;
};

// The GPU side: a VAO and a stream buffer re-filled (world vertices, then screen vertices)
// each time a batch is uploaded.
class VertexStream {
 public:
  VertexStream();
  ~VertexStream();
  VertexStream(const VertexStream&) = delete;
  VertexStream& operator=(const VertexStream&) = delete;

  // `withScreen` false leaves the screen vertices out (the CPU compositor draws them).
  void upload(const VertexBatch& batch, bool withScreen = true);
  // Draws the uploaded ranges of one space with `mvp`, switching programs only where a range's
  // texturing differs from the previous one.
  void draw(const VertexBatch& batch, Space space, const UnlitPrograms& programs,
            const Eigen::Matrix4f& mvp) const;

 private:
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  GLint screenFirst_ = 0;  // where the screen vertices start in the buffer
};

}  // namespace scorpius::render
