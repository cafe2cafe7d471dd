#pragma once
// GlFramebuffer: the off-screen target every frame is drawn into (never the context's default
// framebuffer, which is not bit-identical to an FBO, rendering-stack.md 3). With MSAA it draws
// into a 4-sample FBO and resolves into the single-sample one before reading back.

#include <vector>

#include "render/gl_api.h"
#include "render/image.h"
#include "soccer/result.h"

namespace scorpius::render {

class GlFramebuffer {
 public:
  static Result<GlFramebuffer> create(int width, int height, bool msaa);
  ~GlFramebuffer();
  GlFramebuffer(GlFramebuffer&& other) noexcept;
  GlFramebuffer& operator=(GlFramebuffer&& other) = delete;
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;

  void bindForDrawing() const;
  // Resolves (MSAA) and reads the frame back into `out`, rows top to bottom.
  void readInto(Image& out);

 private:
  GlFramebuffer() = default;
  struct Target {
    GLuint fbo = 0, colour = 0, depth = 0;
  };
  static Result<Target> makeTarget(int width, int height, int samples);
  static void release(Target& target);

  int width_ = 0;
  int height_ = 0;
  Target resolved_;
  Target multisampled_;  // fbo 0 when MSAA is off
  std::vector<std::uint8_t> scratch_;
};

}  // namespace scorpius::render
