#include "render/osmesa_context.h"

#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <GL/osmesa.h>

namespace scorpius::render {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(OSMesaContext context, int width, int height)
      : context_(context),
        width_(width),
        height_(height),
        // OSMesaMakeCurrent wants a colour buffer even though we only draw into FBOs.
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  bool makeCurrent() override {
    return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) ==
           GL_TRUE;
  }
  [[nodiscard]] int width() const override { return width_; }
  [[nodiscard]] int height() const override { return height_; }

 private:
  OSMesaContext context_;
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

void prepareMesaEnvironment() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  const std::string_view value = driver != nullptr ? driver : "";
  if (value != "llvmpipe" && value != "softpipe") setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  setenv("LP_NUM_THREADS", "0", 0);  // 0 = do not overwrite a user's choice
}

Result<std::unique_ptr<GlContext>> createOsMesaContext(int width, int height) {
  prepareMesaEnvironment();
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context == nullptr) {
    return Error{
        "osmesa: OSMesaCreateContextAttribs failed for a GL 3.3 core context (is "
        "libosmesa6 with llvmpipe installed?)"};
  }
  auto result = std::make_unique<OsMesaContext>(context, width, height);
  if (!result->makeCurrent()) {
    return Error{"osmesa: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                 std::to_string(height) + " buffer"};
  }
  return std::unique_ptr<GlContext>(std::move(result));
}

}  // namespace scorpius::render
