#pragma once
// GlContext: the one thing the renderer needs from a window system, a current GL 3.3+ context.
// A backend is a pair of files (osmesa_context.{h,cpp}; an EGL surfaceless pair can follow), in
// the way of imgui_impl_XXXX: the renderer never chooses a backend with #if. The renderer draws
// into its own FBO, so the context's default framebuffer is never read (rendering-stack.md 3).

namespace scorpius::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes this context current on the calling thread; false when the backend refuses.
  virtual bool makeCurrent() = 0;
  [[nodiscard]] virtual int width() const = 0;
  [[nodiscard]] virtual int height() const = 0;
};

}  // namespace scorpius::render
