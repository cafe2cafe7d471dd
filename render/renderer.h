#pragma once
// Renderer: draws a Frame (field, goals, ball, sphere agents, Nao robots, player numbers, HUD)
// and then any DrawList of overlays into an off-screen FBO, and reads the picture back.
// A frame goes scene -> draw list -> readPixels, like MuJoCo's updateScene -> render -> read.

#include <filesystem>
#include <memory>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/image.h"
#include "soccer/frame.h"
#include "soccer/result.h"

namespace scorpius::render {

inline constexpr int kMaxImageSize_px = 16384;  // OSMesa's and llvmpipe's limit per side

struct RenderOptions {
  int width = 1280;
  int height = 720;
  CameraKind camera = CameraKind::Broadcast;
  bool msaa = false;  // 4x through a multisample FBO, about 3.7x the render time
  // Screen-space overlays (panels, legend, every label's glyphs) blended on the CPU into the
  // read-back image, the same pixels GL draws (render/screen_compositor.h) at a fraction of
  // llvmpipe's fill cost; so are the ground overlays (under players, ball, goals and nets),
  // the player numbers and the HUD (docs/rendering.md, step 4). Off: drawn by GL (also with
  // msaa, whose edges the CPU does not antialias).
  bool cpuScreenOverlays = true;
  std::filesystem::path assetDir;                                      // holds models/*.obj
  std::filesystem::path fontDir = "/usr/share/fonts/truetype/dejavu";  // fonts-dejavu-core
};

// Checks sizes and file paths without touching GL: one line naming the bad input.
Status validateRenderOptions(const RenderOptions& options);

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Result<Image> render(const Frame& frame, const DrawList& overlays);
  // The same, reusing `out`'s storage (the streaming loop avoids a 3.7 MB allocation per frame).
  Status renderInto(const Frame& frame, const DrawList& overlays, Image& out);

  void setCamera(CameraKind camera) { options_.camera = camera; }
  // Whether the last frame's screen overlays were blended on the CPU (cpuScreenOverlays and
  // every screen range drawable there) rather than drawn by GL.
  [[nodiscard]] bool lastScreenOverlaysOnCpu() const { return lastScreenOnCpu_; }
  [[nodiscard]] const RenderOptions& options() const { return options_; }

 private:
  struct Gpu;  // GL objects; defined in renderer.cpp so GL headers stay out of this one
  Renderer(RenderOptions options, std::unique_ptr<Gpu> gpu);
  RenderOptions options_;
  std::unique_ptr<Gpu> gpu_;
  bool lastScreenOnCpu_ = false;
};

}  // namespace scorpius::render
