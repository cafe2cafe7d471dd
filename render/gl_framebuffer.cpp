#include "render/gl_framebuffer.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace scorpius::render {
namespace {

bool hasExtension(const char* name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* extension =
        reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (extension != nullptr && std::strcmp(extension, name) == 0) return true;
  }
  return false;
}

}  // namespace

Result<GlFramebuffer::Target> GlFramebuffer::makeTarget(int width, int height, int samples) {
  Target t;
  glGenFramebuffers(1, &t.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glGenRenderbuffers(1, &t.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, t.colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour);
  glGenRenderbuffers(1, &t.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release(t);
    return Error{"render: framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                 " with " + std::to_string(samples) + " samples is incomplete (status 0x" +
                 std::to_string(status) + ")"};
  }
  return t;
}

void GlFramebuffer::release(Target& target) {
  if (target.fbo != 0) glDeleteFramebuffers(1, &target.fbo);
  if (target.colour != 0) glDeleteRenderbuffers(1, &target.colour);
  if (target.depth != 0) glDeleteRenderbuffers(1, &target.depth);
  target = Target{};
}

Result<GlFramebuffer> GlFramebuffer::create(int width, int height, bool msaa, bool packInvert) {
  GlFramebuffer fb;
  fb.width_ = width;
  fb.height_ = height;
  auto resolved = makeTarget(width, height, 0);
  if (!resolved) return resolved.error();
  fb.resolved_ = *resolved;
  fb.packInvert_ = packInvert && hasExtension("GL_MESA_pack_invert");
  if (msaa) {
    auto multi = makeTarget(width, height, 4);  // llvmpipe offers exactly 4 samples
    if (!multi) return multi.error();
    fb.multisampled_ = *multi;
  }
  return fb;
}

GlFramebuffer::~GlFramebuffer() {
  release(resolved_);
  release(multisampled_);
  release(background_);
}

GlFramebuffer::GlFramebuffer(GlFramebuffer&& other) noexcept
    : width_(other.width_),
      height_(other.height_),
      resolved_(std::exchange(other.resolved_, Target{})),
      multisampled_(std::exchange(other.multisampled_, Target{})),
      background_(std::exchange(other.background_, Target{})),
      scratch_(std::move(other.scratch_)),
      packInvert_(other.packInvert_) {}

GLuint GlFramebuffer::drawingFbo() const {
  return multisampled_.fbo != 0 ? multisampled_.fbo : resolved_.fbo;
}

void GlFramebuffer::bindForDrawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, drawingFbo());
  glViewport(0, 0, width_, height_);
}

// Colour, depth and stencil, same size and format: llvmpipe turns this blit into a plain copy.
void GlFramebuffer::copy(GLuint from, GLuint to) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
}

Status GlFramebuffer::saveBackground() {
  if (background_.fbo == 0) {
    auto target = makeTarget(width_, height_, multisampled_.fbo != 0 ? 4 : 0);
    if (!target) return target.error();
    background_ = *target;
  }
  copy(drawingFbo(), background_.fbo);
  bindForDrawing();
  return Ok{};
}

void GlFramebuffer::restoreBackground() const {
  copy(background_.fbo, drawingFbo());
  bindForDrawing();
}

void GlFramebuffer::readInto(Image& out, const std::function<void(Image&, int, int)>& afterRows) {
  if (multisampled_.fbo != 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_.fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_.fbo);
  const std::size_t row = static_cast<std::size_t>(width_) * 4U;
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  out.width = width_;
  out.height = height_;
  out.rgba.resize(row * static_cast<std::size_t>(height_));
  const auto bandsOf = [&](int first, int last) {
    if (!afterRows) return;
    for (int band = first; band < last; band += kBandRows)
      afterRows(out, band, std::min(last, band + kBandRows));
  };
  if (packInvert_) {
    // Rows come top-down straight into `out`, a chunk at a time, with no flip copy: 0.4 ms
    // less per 720p frame than reading into a scratch buffer and copying its rows back in
    // reverse (docs/performance.md, session 10). Image rows [first, last) are GL's rows
    // [height - last, height - first).
    glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
    for (int first = 0; first < height_; first += kReadRows) {
      const int last = std::min(height_, first + kReadRows);
      glReadPixels(0, height_ - last, width_, last - first, GL_RGBA, GL_UNSIGNED_BYTE,
                   out.rgba.data() + static_cast<std::size_t>(first) * row);
      bandsOf(first, last);
    }
    glPixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
    return;
  }
  scratch_.resize(row * static_cast<std::size_t>(height_));
  // RGBA is the fast readback path (0.16 ms at 720p, rendering-stack.md 2.2).
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, scratch_.data());
  for (int band = 0; band < height_; band += kBandRows) {
    const int end = std::min(height_, band + kBandRows);
    for (int y = band; y < end; ++y) {  // GL rows run bottom-up; Image rows top-down
      std::memcpy(out.rgba.data() + static_cast<std::size_t>(y) * row,
                  scratch_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
    }
    bandsOf(band, end);
  }
}

}  // namespace scorpius::render
