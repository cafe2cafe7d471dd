#include "monitor/render_loop.h"

#include <optional>
#include <ostream>

#include "protocol/monitor_decoder.h"

namespace scorpius::cli {
namespace {

render::FrameInfo frameInfo(const Frame& frame) {
  const GameState& g = frame.game;
  return {frame.index, g.time_s,    g.half, std::string(playModeName(g.playMode)),
          g.scoreLeft, g.scoreRight};
}

// Decodes payloads and tells which ones leave a scene worth drawing.
class SceneTracker {
 public:
  // True when `payload` leaves a complete scene; false (with `problem` set) when it was bad, or
  // false when the scene is waiting for the next full state.
  bool accept(std::string_view payload, bool sceneBroken, std::string& problem) {
    if (sceneBroken) waitForFull_ = true;
    if (Status s = decoder_.decode(payload); !s) {
      problem = s.error().message;
      waitForFull_ = true;
      return false;
    }
    if (waitForFull_ && decoder_.lastKind() != protocol::MonitorMessageKind::Full) return false;
    waitForFull_ = false;
    return decoder_.hasScene();
  }
  void markBroken() { waitForFull_ = true; }
  void frameInto(Frame& f) const { decoder_.frameInto(f); }
  [[nodiscard]] const GameState& game() const { return decoder_.game(); }

 private:
  protocol::MonitorDecoder decoder_;
  bool waitForFull_ = false;
};

}  // namespace

RunSummary forEachFrame(PayloadSource& source, const std::function<bool(const Frame&)>& onFrame,
                        const std::function<bool()>& stopRequested, std::ostream& log) {
  RunSummary summary;
  SceneTracker scene;
  Frame frame;
  while (!stopRequested()) {
    SourceItem item = source.next();
    if (item.kind == SourceItem::Kind::End) {
      summary.fatal = item.message;
      break;
    }
    if (item.kind == SourceItem::Kind::Warning) {
      if (!item.message.empty()) {
        ++summary.warnings;
        log << "scorpius: warning: " << item.message << "\n";
      }
      if (item.sceneBroken) scene.markBroken();
      continue;
    }
    ++summary.payloads;
    std::string problem;
    if (!scene.accept(item.payload, item.sceneBroken, problem)) {
      if (!problem.empty()) {
        ++summary.badMessages;
        log << "scorpius: warning: " << source.where() << ": " << problem << "\n";
      }
      continue;
    }
    scene.frameInto(frame);
    if (!onFrame(frame)) break;
  }
  summary.last = scene.game();
  return summary;
}

Result<RunSummary> renderStream(PayloadSource& source, const RenderRunOptions& options,
                                const std::function<bool()>& stopRequested, std::ostream& log,
                                const OverlayBuilder& overlays) {
  auto renderer = render::Renderer::create(options.render);
  if (!renderer) return renderer.error();
  auto sink = render::FrameSink::create(options.sink);
  if (!sink) return sink.error();

  FrameSelector selector(options.selection);
  render::DrawList drawList;
  std::optional<Error> failed;
  std::uint64_t written = 0;
  auto renderFrame = [&](const Frame& frame) {
    if (selector.consider(frame) == SelectReason::Skipped) return !selector.done();
    drawList.clear();
    if (overlays) overlays(frame, drawList);
    render::Image image = (*sink)->takeSpareImage();  // reuse an encoded frame's storage
    // The CPU passes run on the sink's worker while this thread renders the next frame.
    auto finisher = (*renderer)->renderDeferred(frame, drawList, image);
    if (!finisher) failed = finisher.error();
    if (!failed) {
      if (Status s = (*sink)->submit(std::move(image), frameInfo(frame), std::move(*finisher)); !s)
        failed = s.error();
    }
    if (failed) return false;
    ++written;
    if (options.stopAtGameOver && frame.game.playMode == PlayMode::GameOver) return false;
    return !selector.done();
  };
  RunSummary summary = forEachFrame(source, renderFrame, stopRequested, log);
  if (failed) return *failed;
  summary.framesWritten = written;
  if (Status s = (*sink)->finish(); !s) return s.error();
  return summary;
}

}  // namespace scorpius::cli
