#pragma once
// The rendering half of the report commands (snapshot, contact sheet): image size, camera,
// MSAA and overlay options, checked by the same code as replay and match (toRunOptions,
// toOverlaySetup), and a renderer that draws one captured frame with its traces' overlays.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "monitor/overlay_setup.h"
#include "monitor/report_source.h"
#include "render/renderer.h"

namespace scorpius::cli {

struct ReportRenderArgs {
  std::string size;
  std::string camera = "broadcast";
  bool msaa = false;
  std::string assetDir;
  OverlayCliArgs overlays;
};

// --size (default `defaultSize`), --camera, --msaa, --assets and the overlay options.
void addReportRenderOptions(CLI::App& cmd, ReportRenderArgs& args, const std::string& defaultSize,
                            const std::string& defaultLayers = "all");

class ReportRenderer {
 public:
  // Fails with the option's name on a bad value (exit code 2 material) before any GL work.
  static Result<std::unique_ptr<ReportRenderer>> create(const ReportRenderArgs& args);
  ReportRenderer(const ReportRenderer&) = delete;
  ReportRenderer& operator=(const ReportRenderer&) = delete;

  // Draws the overlays only when `withOverlays` (a source with decision traces), as replay
  // draws none for a log without --traces.
  Result<render::Image> render(const CapturedFrame& captured, bool withOverlays);
  [[nodiscard]] const render::RenderOptions& options() const { return options_; }

 private:
  ReportRenderer() = default;

  render::RenderOptions options_;
  std::unique_ptr<render::Renderer> renderer_;
  OverlayBuilder overlays_;
  const std::vector<DecisionTrace>* current_ = nullptr;  // the traces of the frame being drawn
};

}  // namespace scorpius::cli
