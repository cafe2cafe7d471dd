#pragma once
// The --overlays / --focus options and the OverlayBuilder that draws decision traces onto each
// rendered frame (layers as in DESIGN.md section 4).

#include <functional>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "monitor/render_loop.h"
#include "overlays/build_overlays.h"
#include "overlays/theme.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct OverlayCliArgs {
  std::string layers = "all";
  std::string focus;
  std::string theme;  // JSON theme file; empty: the built-in default (= assets/themes/default.json)
};

void addOverlayOptions(CLI::App& cmd, OverlayCliArgs& args);

struct OverlaySetup {
  overlays::OverlayOptions options;
  overlays::Theme theme;
};

Result<OverlaySetup> toOverlaySetup(const OverlayCliArgs& args, int width, int height);

// Where a frame's overlay inputs come from; either may be empty (nothing of that kind).
// The traces to draw on a frame, as pointers into storage the provider keeps until its next
// call (a timeline, a match's own traces): drawing every frame copies none of them.
using TraceRefs = std::vector<const DecisionTrace*>;

struct OverlayInputs {
  std::function<TraceRefs(const Frame&)> traces;
  std::function<overlays::RoboVizScene()> roboviz;
};

OverlayBuilder makeOverlayBuilder(OverlaySetup setup, OverlayInputs inputs);

}  // namespace scorpius::cli
