#pragma once
// GlFramebuffer: the off-screen target every frame is drawn into (never the context's default
// framebuffer, which is not bit-identical to an FBO, rendering-stack.md 3). With MSAA it draws
// into a 4-sample FBO and resolves into the single-sample one before reading back.

#include <functional>
#include <vector>

#include "render/gl_api.h"
#include "render/image.h"
#include "soccer/result.h"

namespace scorpius::render {

class GlFramebuffer {
 public:
  // readInto hands the rows over in bands of this many (80 KiB at 1280 px: they stay in L2
  // until drawn over).
  static constexpr int kBandRows = 16;
  // glReadPixels reads this many rows a call (640 KiB at 1280 px) when rows come top-down.
  static constexpr int kReadRows = 8 * kBandRows;
  // `packInvert`: read rows top-down with GL_MESA_pack_invert when the driver has it (Mesa
  // does); false, or a driver without it: read bottom-up and copy the rows in reverse.
  static Result<GlFramebuffer> create(int width, int height, bool msaa, bool packInvert = true);
  ~GlFramebuffer();
  GlFramebuffer(GlFramebuffer&& other) noexcept;
  GlFramebuffer& operator=(GlFramebuffer&& other) = delete;
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;

  void bindForDrawing() const;
  // The static background (sky, grass, markings) of a camera that does not move: saved once
  // after it is drawn, then copied back at the start of each frame instead of being drawn
  // again (a 0.5 ms copy for 4-5 ms of fill at 720p). A copy of the same bytes, so the frame is
  // bit-identical to a drawn one. Both leave the drawing framebuffer bound.
  Status saveBackground();
  void restoreBackground() const;
  // Resolves (MSAA) and reads the frame back into `out`, rows top to bottom.
  // `afterRows(out, begin, end)`, when set, runs after each band of rows [begin, end) of `out`
  // is filled, while those rows are in the cache (the CPU screen compositor).
  void readInto(Image& out, const std::function<void(Image&, int, int)>& afterRows = {});

 private:
  GlFramebuffer() = default;
  struct Target {
    GLuint fbo = 0, colour = 0, depth = 0;
  };
  static Result<Target> makeTarget(int width, int height, int samples);
  static void release(Target& target);
  [[nodiscard]] GLuint drawingFbo() const;
  void copy(GLuint from, GLuint to) const;

  int width_ = 0;
  int height_ = 0;
  Target resolved_;
  Target multisampled_;  // fbo 0 when MSAA is off
  Target background_;    // fbo 0 until saveBackground(); as many samples as the drawing one
  std::vector<std::uint8_t> scratch_;  // the bottom-up rows, without pack_invert
  bool packInvert_ = false;
};

}  // namespace scorpius::render
