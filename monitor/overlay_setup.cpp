#include "monitor/overlay_setup.h"

#include "overlays/layer.h"

namespace scorpius::cli {

void addOverlayOptions(CLI::App& cmd, OverlayCliArgs& args) {
  cmd.add_option("--overlays", args.layers,
                 "Decision layers: all | none | a list of strategy,areas,passes,dribble,shoot,"
                 "ballpath,marking,ownership,say,roboviz,focus,legend")
      ->capture_default_str();
  cmd.add_option("--focus", args.focus, "One player's full decision state: 7, L7 or R7");
  cmd.add_option("--theme", args.theme, "Overlay colour theme (JSON)");
}

Result<OverlaySetup> toOverlaySetup(const OverlayCliArgs& args, int width, int height) {
  OverlaySetup s;
  auto layers = overlays::parseLayers(args.layers);
  if (!layers) return Error{"--overlays: " + layers.error().message};
  s.options.layers = *layers;
  if (!args.focus.empty()) {
    auto focus = overlays::parseFocus(args.focus);
    if (!focus) return Error{"--focus: " + focus.error().message};
    s.options.focusUnum = focus->unum;
    s.options.focusSide = focus->side;
  }
  s.options.viewportWidth = width;
  s.options.viewportHeight = height;
  if (args.theme.empty()) {
    s.theme = overlays::defaultTheme();
  } else {
    auto theme = overlays::loadTheme(args.theme);
    if (!theme) return Error{"--theme: " + theme.error().message};
    s.theme = std::move(theme).value();
  }
  return s;
}

OverlayBuilder makeOverlayBuilder(OverlaySetup setup, OverlayInputs inputs) {
  return [setup = std::move(setup), inputs = std::move(inputs)](const Frame& frame,
                                                                render::DrawList& out) {
    const TraceRefs traces = inputs.traces ? inputs.traces(frame) : TraceRefs{};
    const overlays::RoboVizScene roboviz =
        inputs.roboviz ? inputs.roboviz() : overlays::RoboVizScene{};
    out = overlays::buildOverlays(frame, std::span<const DecisionTrace* const>(traces), roboviz,
                                  setup.options, setup.theme);
  };
}

}  // namespace scorpius::cli
