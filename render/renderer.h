#pragma once
// Renderer: draws a Frame (field, goals, ball, sphere agents, Nao robots, player numbers, HUD)
// and then any DrawList of overlays into an off-screen FBO, and reads the picture back.
// A frame goes scene -> draw list -> readPixels, like MuJoCo's updateScene -> render -> read.

#include <filesystem>
#include <memory>
#include <optional>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/image.h"
#include "render/image_finisher.h"
#include "soccer/frame.h"
#include "soccer/result.h"

namespace scorpius::render {

inline constexpr int kMaxImageSize_px = 16384;  // OSMesa's and llvmpipe's limit per side

struct CpuPasses;  // render/cpu_passes.h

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
  // Renders like renderInto except the CPU passes (render/cpu_passes.h: ground overlays,
  // player numbers and HUD, screen overlays, alpha), which the returned finisher runs on `out`
  // later, on any thread, while this renderer draws the next frame: the monitor's loop gives it
  // to the PNG sink's worker (FrameSink::submit). Null when GL drew everything (msaa, or
  // cpuScreenOverlays off). A renderer's finishers run one at a time, in the order they were
  // made, and before its next renderInto and its destruction: they draw through its tile
  // caches and its font atlas. The finished image is renderInto's, byte for byte.
  Result<std::unique_ptr<ImageFinisher>> renderDeferred(const Frame& frame,
                                                        const DrawList& overlays, Image& out);

  void setCamera(CameraKind camera) { options_.camera = camera; }
  // Whether the last frame's screen overlays were blended on the CPU (cpuScreenOverlays and
  // every screen range drawable there) rather than drawn by GL.
  [[nodiscard]] bool lastScreenOverlaysOnCpu() const { return lastScreenOnCpu_; }
  [[nodiscard]] const RenderOptions& options() const { return options_; }

 private:
  struct Gpu;  // GL objects; defined in renderer.cpp so GL headers stay out of this one
  Renderer(RenderOptions options, std::unique_ptr<Gpu> gpu);
  // Both: with `deferred` the CPU passes are returned in it instead of being run.
  Status drawFrame(const Frame& frame, const DrawList& overlays, Image& out,
                   std::optional<CpuPasses>* deferred);
  RenderOptions options_;
  std::unique_ptr<Gpu> gpu_;
  bool lastScreenOnCpu_ = false;
};

}  // namespace scorpius::render
