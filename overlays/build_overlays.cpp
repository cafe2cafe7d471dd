#include "overlays/build_overlays.h"

#include <algorithm>

#include "overlays/overlay_context.h"

namespace scorpius::overlays {
namespace {

bool passesFilters(const DecisionTrace& t, const OverlayOptions& o) {
  if (t.player.side == Side::Left && !o.showLeft) return false;
  if (t.player.side == Side::Right && !o.showRight) return false;
  if (!o.players.empty() &&
      std::find(o.players.begin(), o.players.end(), t.player.unum) == o.players.end()) {
    return false;
  }
  if (o.focusUnum != 0) {
    if (t.player.unum != o.focusUnum) return false;
    if (o.focusSide != Side::Unknown && t.player.side != o.focusSide) return false;
  }
  return true;
}

}  // namespace

render::DrawList buildOverlays(const Frame& frame, std::span<const DecisionTrace> traces,
                               const RoboVizScene& roboviz, const OverlayOptions& options,
                               const Theme& theme) {
  detail::Traces all;
  all.reserve(traces.size());
  for (const DecisionTrace& t : traces) all.push_back(&t);
  return buildOverlays(frame, std::span<const DecisionTrace* const>(all), roboviz, options, theme);
}

render::DrawList buildOverlays(const Frame& frame, std::span<const DecisionTrace* const> traces,
                               const RoboVizScene& roboviz, const OverlayOptions& options,
                               const Theme& theme) {
  render::DrawList out;
  const double scale = std::max(1, options.viewportHeight) / detail::kReferenceHeight_px;
  const detail::OverlayContext ctx{frame, options, theme, out, scale};
  detail::Traces selected;
  for (const DecisionTrace* t : traces) {
    if (passesFilters(*t, options)) selected.push_back(t);
  }
  const LayerSet& on = options.layers;
  if (on.has(Layer::Areas)) detail::drawAreas(ctx, selected);
  if (on.has(Layer::Strategy)) detail::drawStrategy(ctx, selected);
  if (on.has(Layer::Marking)) detail::drawMarking(ctx, selected);
  if (on.has(Layer::Dribble)) detail::drawDribble(ctx, selected);
  if (on.has(Layer::Shoot)) detail::drawShoot(ctx, selected);
  if (on.has(Layer::Passes)) detail::drawPasses(ctx, selected);
  if (on.has(Layer::BallPath)) detail::drawBallPath(ctx, selected);
  if (on.has(Layer::Ownership)) detail::drawOwnership(ctx, selected);
  if (on.has(Layer::Say)) detail::drawSay(ctx, selected);
  if (on.has(Layer::RoboViz)) detail::drawRoboViz(ctx, roboviz);
  if (on.has(Layer::Focus) && options.focusUnum != 0 && !selected.empty()) {
    detail::drawFocus(ctx, *selected.front());
  }
  if (on.has(Layer::Legend)) detail::drawLegend(ctx);
  out.setSource({});
  return out;
}

}  // namespace scorpius::overlays
