#pragma once
// The renderer's CPU passes over a read-back frame, in this order: the ground overlays (on the
// pixels that are still bare field, render/screen_compositor.h), then for each 16-row band the
// player numbers and HUD, the screen overlays, and alpha 255.
//
// Renderer::renderInto runs them band by band during the read-back, while the rows are in the
// cache. Renderer::renderDeferred runs the ground overlays and alpha there too, and hands the
// labels and the screen overlays, with the vertex batches they draw from, to a FrameFinisher,
// which runs them later on another thread (the PNG sink's worker) while the renderer draws the
// next frame: the replay's render thread is its bottleneck, and the encoder's core idles most
// of each frame (docs/performance.md, session 10). Those two passes touch only their own
// pixels, where a whole-image pass on the other core would read the frame from this core's
// cache. The labels' and screen overlays' colours do not depend on the alpha under them and
// alpha 255 stays 255, so the frames are the same bytes either way.

#include <memory>
#include <mutex>
#include <vector>

#include "render/image.h"
#include "render/image_finisher.h"
#include "render/screen_compositor.h"
#include "render/screen_tiles.h"
#include "render/vertex_batch.h"

namespace scorpius::render {

// The vertex batches of one frame that the CPU passes read: the ground overlays in pixels, the
// overlays (their screen ranges) and the labels.
struct FrameBatches {
  VertexBatch groundScreen, overlays, labels;
};

// Batches that finishers are done with, for the renderer's next frames: a frame reuses their
// storage instead of growing new vectors. Thread-safe.
class BatchPool {
 public:
  std::unique_ptr<FrameBatches> take();
  void give(std::unique_ptr<FrameBatches> batches);

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<FrameBatches>> spare_;
};

struct CpuPasses {
  // Null when that pass is not on the CPU this frame (drawn by GL, or nothing to draw).
  std::unique_ptr<ScreenCompositor> ground, labels, screen;
  ScreenTileCache* labelTiles = nullptr;   // set with `labels`
  ScreenTileCache* screenTiles = nullptr;  // set with `screen`

  // Before the first rows of a frame: the tile caches learn its size.
  void beginFrame(int width, int height) const;
  // During the read-back, once rows [begin, end) of a band are in: without a ground pass that
  // band at once; with one, nothing until `end` closes a chunk of GlFramebuffer::kReadRows rows
  // (or the image), then the ground overlays on the whole chunk (a triangle pays its edges'
  // set-up, six divisions, once per call; 128 rows at 1280 px stay in L2) and its bands. A band
  // gets the labels, the screen overlays and alpha 255; `deferred`, alpha only.
  void readBand(Image& image, int begin, int end, bool deferred);
  // A deferred frame, later, on the whole image: the labels and the screen overlays, band by
  // band.
  void labelsAndScreen(Image& image) const;

 private:
  int groundDone_ = 0;  // rows the ground pass has drawn (readBand)
};

// A frame's CPU passes with the batches they draw; the batches go back to `pool` when it dies.
class FrameFinisher final : public ImageFinisher {
 public:
  FrameFinisher(CpuPasses passes, std::unique_ptr<FrameBatches> batches,
                std::shared_ptr<BatchPool> pool);
  ~FrameFinisher() override;
  FrameFinisher(const FrameFinisher&) = delete;
  FrameFinisher& operator=(const FrameFinisher&) = delete;

  void finish(Image& image) override;

 private:
  CpuPasses passes_;  // before the batches: its compositors point into them
  std::unique_ptr<FrameBatches> batches_;
  std::shared_ptr<BatchPool> pool_;
};

}  // namespace scorpius::render
