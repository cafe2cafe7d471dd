#pragma once
// buildOverlays: Frame + DecisionTraces + RoboViz drawings -> DrawList (style-by-example 7.6).
// A pure function: the same inputs give the same list, in the same order. Every command
// carries its Layer (the DrawCmd layer value) and a Source {unum, side, check} naming the
// player and the feature that produced it, so filters and tests are plain filters on a vector.

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "overlays/layer.h"
#include "overlays/roboviz_scene.h"
#include "overlays/theme.h"
#include "render/draw_list.h"
#include "soccer/decision_trace.h"
#include "soccer/frame.h"

namespace scorpius::overlays {

struct OverlayOptions {
  LayerSet layers = LayerSet::all();
  bool showLeft = true;  // team filter
  bool showRight = true;
  std::vector<int> players;  // player filter by unum (both teams); empty: every player
  // Focus: only this player's traces, every decision layer of them, plus a screen panel with
  // the action, reason, checks and skills. 0: no focus. focusSide Unknown: either team.
  int focusUnum = 0;
  Side focusSide = Side::Unknown;
  // Image size: screen-space panels (strategy bars, legend, focus) are laid out in it and
  // scale with its height (sizes are designed for 720 rows).
  int viewportWidth = 1280;
  int viewportHeight = 720;
  // The ball's actual path after the traces' time (BallPathHistory::pathAfter); empty: none.
  std::vector<Eigen::Vector3d> actualBallPath;
};

render::DrawList buildOverlays(const Frame& frame, std::span<const DecisionTrace> traces,
                               const RoboVizScene& roboviz, const OverlayOptions& options,
                               const Theme& theme);
// The same for traces that live elsewhere (a timeline, a running match): a monitor drawing
// every frame need not copy 22 traces, with all their lists, to draw them.
render::DrawList buildOverlays(const Frame& frame, std::span<const DecisionTrace* const> traces,
                               const RoboVizScene& roboviz, const OverlayOptions& options,
                               const Theme& theme);

}  // namespace scorpius::overlays
