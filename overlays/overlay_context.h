#pragma once
// Internal to overlays/: what every layer function needs (inputs, the list being built, the
// screen scale) and the small helpers they share. Not part of the public API.

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overlays/build_overlays.h"

namespace scorpius::overlays::detail {

using V3 = Eigen::Vector3d;
using Traces = std::vector<const DecisionTrace*>;

inline constexpr double kReferenceHeight_px = 720.0;  // screen sizes below are for 720 rows

struct OverlayContext {
  const Frame& frame;
  const OverlayOptions& options;
  const Theme& theme;
  render::DrawList& out;
  double scale = 1.0;  // viewport height / 720

  // Starts a run of commands of one layer, space and source.
  void begin(Layer layer, render::Space space, PlayerId who, std::string check) const {
    out.setLayer(static_cast<std::uint16_t>(layer));
    out.setSpace(space);
    out.setSource(render::Source{who.unum, static_cast<int>(who.side), std::move(check)});
  }
  [[nodiscard]] render::Rgba colour(ThemeColour c) const { return theme[c]; }
  [[nodiscard]] render::Rgba team(Side side) const {
    return theme[side == Side::Right ? ThemeColour::RightTeam : ThemeColour::LeftTeam];
  }
  [[nodiscard]] float px(double v) const { return static_cast<float>(v * scale); }
  // Text shrinks less than the frame: below 0.9 of 720 rows it would stop being legible.
  // Screen panels are sized in the same unit as their text, so on a small frame the text still
  // fits its panel (the panels then take a larger share of the frame, see drawLegend).
  [[nodiscard]] double ui() const { return std::max(scale, 0.9); }
  [[nodiscard]] float textPx(double v) const { return static_cast<float>(v * ui()); }
  // Where the frame has the player; nullopt when it does not.
  [[nodiscard]] std::optional<V3> playerPos(PlayerId id) const {
    for (const Player& p : frame.players) {
      if (p.id == id) return p.pos_m;
    }
    return std::nullopt;
  }
};

inline V3 ground(const Eigen::Vector2d& p) {
  return {p.x(), p.y(), 0.0};
}

inline render::Rgba withAlpha(render::Rgba c, float a) {
  return {c.r, c.g, c.b, a};
}

inline std::string fixed(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// DejaVu Sans averages about 0.6 em per character (bold a little more): enough to size panels
// without the renderer's font metrics, which overlays/ cannot see.
inline double approxTextWidth(std::string_view text, double size_px) {
  return 0.62 * size_px * static_cast<double>(text.size());
}

// Screen rectangle as a convex polygon.
inline std::vector<V3> rect(double x0, double y0, double x1, double y1) {
  return {V3(x0, y0, 0), V3(x1, y0, 0), V3(x1, y1, 0), V3(x0, y1, 0)};
}

void drawAreas(const OverlayContext& ctx, const Traces& traces);
void drawStrategy(const OverlayContext& ctx, const Traces& traces);
void drawMarking(const OverlayContext& ctx, const Traces& traces);
void drawOwnership(const OverlayContext& ctx, const Traces& traces);
void drawSay(const OverlayContext& ctx, const Traces& traces);
void drawPasses(const OverlayContext& ctx, const Traces& traces);
void drawDribble(const OverlayContext& ctx, const Traces& traces);
void drawShoot(const OverlayContext& ctx, const Traces& traces);
void drawBallPath(const OverlayContext& ctx, const Traces& traces);
void drawRoboViz(const OverlayContext& ctx, const RoboVizScene& scene);
void drawFocus(const OverlayContext& ctx, const DecisionTrace& trace);
void drawLegend(const OverlayContext& ctx);

// Screen panel corners of the per-team strategy panels (the ownership line sits in them).
struct PanelBox {
  double x0, y0, x1, y1;
};
PanelBox strategyPanel(const OverlayContext& ctx, Side side);
// The legend's box at the bottom left, or nullopt when it shows no entry.
std::optional<PanelBox> legendPanel(const OverlayContext& ctx);

}  // namespace scorpius::overlays::detail
