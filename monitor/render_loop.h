#pragma once
// The render loop shared by replay, monitor and match: payloads -> MonitorDecoder -> Frame ->
// selection -> Renderer -> FrameSink. Bad messages are reported with their place and skipped;
// rendering resumes at the next full scene.

#include <cstdint>
#include <functional>
#include <iosfwd>

#include "monitor/frame_selection.h"
#include "monitor/payload_source.h"
#include "render/draw_list.h"
#include "render/frame_sink.h"
#include "render/renderer.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct RenderRunOptions {
  render::RenderOptions render;
  render::FrameSinkOptions sink;
  FrameSelection selection;
  bool stopAtGameOver = true;
};

struct RunSummary {
  std::uint64_t payloads = 0;
  std::uint64_t badMessages = 0;
  std::uint64_t warnings = 0;
  std::uint64_t framesWritten = 0;
  GameState last;
  std::string fatal;  // non-empty when the source ended on an error
};

// Decodes `source` with renderStream's rules (a bad message is reported with its place and
// skipped, decoding resumes at the next full scene) and calls `onFrame` for every complete scene
// until it returns false, the source ends or a stop is requested. framesWritten stays 0.
RunSummary forEachFrame(PayloadSource& source, const std::function<bool(const Frame&)>& onFrame,
                        const std::function<bool()>& stopRequested, std::ostream& log);

// Builds the overlays for one frame; the default draws none.
using OverlayBuilder = std::function<void(const Frame&, render::DrawList&)>;

// Fails only when nothing could be set up (renderer, output folder) or a frame could not be
// written; a source that ends on an error is reported in RunSummary::fatal.
Result<RunSummary> renderStream(PayloadSource& source, const RenderRunOptions& options,
                                const std::function<bool()>& stopRequested, std::ostream& log,
                                const OverlayBuilder& overlays = {});

}  // namespace scorpius::cli
