#include "monitor/report_render.h"

#include "monitor/render_cli_options.h"

namespace scorpius::cli {

void addReportRenderOptions(CLI::App& cmd, ReportRenderArgs& args, const std::string& defaultSize,
                            const std::string& defaultLayers) {
  args.size = defaultSize;
  args.overlays.layers = defaultLayers;
  cmd.add_option("--size", args.size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd.add_option("--camera", args.camera, "top | broadcast | goal-left | goal-right | ball")
      ->capture_default_str();
  cmd.add_flag("--msaa", args.msaa, "4x multisampling (about 3x slower)");
  cmd.add_option("--assets", args.assetDir,
                 "Asset folder (default: $SCORPIUS_ASSETS or the source tree's assets/)");
  addOverlayOptions(cmd, args.overlays);
}

Result<std::unique_ptr<ReportRenderer>> ReportRenderer::create(const ReportRenderArgs& args) {
  RenderCliArgs cli;
  cli.size = args.size;
  cli.camera = args.camera;
  cli.msaa = args.msaa;
  cli.assetDir = args.assetDir;
  auto run = toRunOptions(cli);
  if (!run) return run.error();
  auto setup = toOverlaySetup(args.overlays, run->render.width, run->render.height);
  if (!setup) return setup.error();
  std::unique_ptr<ReportRenderer> r(new ReportRenderer());
  r->options_ = run->render;
  OverlayInputs inputs;
  inputs.traces = [self = r.get()](const Frame&) {
    TraceRefs refs;
    if (self->current_ != nullptr) {
      for (const DecisionTrace& t : *self->current_) refs.push_back(&t);
    }
    return refs;
  };
  r->overlays_ = makeOverlayBuilder(std::move(setup).value(), inputs);
  return r;
}

Result<render::Image> ReportRenderer::render(const CapturedFrame& captured, bool withOverlays) {
  if (!renderer_) {  // created on first use: option errors come before the GL context's cost
    auto renderer = render::Renderer::create(options_);
    if (!renderer) return renderer.error();
    renderer_ = std::move(renderer).value();
  }
  render::DrawList drawList;
  if (withOverlays) {
    current_ = &captured.traces;
    overlays_(captured.frame, drawList);
    current_ = nullptr;
  }
  return renderer_->render(captured.frame, drawList);
}

}  // namespace scorpius::cli
