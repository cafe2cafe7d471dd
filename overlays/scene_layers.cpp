// Ball path, RoboViz drawings, the focus panel and the legend.

#include <algorithm>
#include <cmath>

#include "overlays/overlay_context.h"

namespace scorpius::overlays::detail {
namespace {

using render::Space;
using render::TextAnchor;

constexpr double kTickStep_s = 0.2;  // paper Fig. 1: the predicted path in 0.2 s steps

// One path per team: the player nearest the ball predicts the path that matters.
const DecisionTrace* pathOwner(const Traces& traces, Side side) {
  const DecisionTrace* first = nullptr;
  for (const DecisionTrace* t : traces) {
    if (t->player.side != side || t->ballPath_m.size() < 2) continue;
    if (t->isNearestToBall) return t;
    if (first == nullptr) first = t;
  }
  return first;
}

Eigen::Vector2d pointAt(const std::vector<Eigen::Vector2d>& path, double step_s, double t) {
  const double k = t / step_s;
  const auto i = std::min(static_cast<std::size_t>(k), path.size() - 2);
  const double f = std::clamp(k - static_cast<double>(i), 0.0, 1.0);
  return path[i] + f * (path[i + 1] - path[i]);
}

void drawPredictedPath(const OverlayContext& ctx, const DecisionTrace& t) {
  const auto& path = t.ballPath_m;
  const double step = t.pathStep_s > 0 ? t.pathStep_s : kTickStep_s;
  const render::Rgba c = ctx.colour(ThemeColour::BallPath);
  ctx.begin(Layer::BallPath, Space::World, t.player, "ballpath");
  std::vector<V3> line;
  for (const auto& p : path) line.push_back(ground(p));
  ctx.out.addPolyline(line, c, 2.5f);
  const double end_s = step * static_cast<double>(path.size() - 1);
  ctx.begin(Layer::BallPath, Space::World, t.player, "ballpath-tick");
  for (int k = 1; k * kTickStep_s < end_s - 1e-9; ++k) {
    const double time = k * kTickStep_s;
    const Eigen::Vector2d p = pointAt(path, step, time);
    Eigen::Vector2d dir = pointAt(path, step, std::min(end_s, time + 0.01)) - p;
    if (dir.norm() < 1e-9) dir = Eigen::Vector2d(1, 0);
    const Eigen::Vector2d n = Eigen::Vector2d(-dir.y(), dir.x()).normalized() * 0.15;
    ctx.out.addLine(ground(p - n), ground(p + n), c, 2.0f);
    if (k % 5 == 0) {
      ctx.out.addText(ground(p + 2.2 * n), fixed(time, 1) + "s", c, ctx.textPx(10),
                      TextAnchor::Centre);
    }
  }
  ctx.begin(Layer::BallPath, Space::World, t.player, "ballpath-stop");
  const V3 stop = ground(path.back());
  const render::Rgba sc = ctx.colour(ThemeColour::BallStop);
  ctx.out.addDisc(stop, 0.14, sc);
  ctx.out.addDisc(stop, 0.24, sc, false, 2.0f);
  ctx.out.addText(stop + V3(0, -0.3, 0), "stop " + fixed(end_s, 1) + "s", sc, ctx.textPx(11),
                  TextAnchor::Top, true);
}

render::Rgba fromBytes(const std::array<std::uint8_t, 4>& c) {
  return {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f};
}

}  // namespace

void drawBallPath(const OverlayContext& ctx, const Traces& traces) {
  for (const Side side : {Side::Left, Side::Right}) {
    if (const DecisionTrace* t = pathOwner(traces, side)) drawPredictedPath(ctx, *t);
  }
  if (ctx.options.actualBallPath.size() >= 2) {
    ctx.begin(Layer::BallPath, Space::World, {}, "ballpath-actual");
    std::vector<V3> line;
    for (const V3& p : ctx.options.actualBallPath) line.push_back(V3(p.x(), p.y(), 0));
    ctx.out.addPolyline(line, ctx.colour(ThemeColour::BallPathActual), 2.0f);
  }
}

void drawRoboViz(const OverlayContext& ctx, const RoboVizScene& scene) {
  for (const RoboVizShape& s : scene.shapes) {
    if (s.points.empty()) continue;
    ctx.begin(Layer::RoboViz, Space::World, {}, "roboviz:" + s.set);
    const render::Rgba c = fromBytes(s.rgba);
    const V3& p = s.points[0];
    const auto width = static_cast<float>(std::clamp(s.thickness, 1.0, 20.0));
    switch (s.kind) {
      case RoboVizShapeKind::Circle:
        ctx.out.addDisc(V3(p.x(), p.y(), 0), s.size, c, false, width);
        break;
      case RoboVizShapeKind::Line:
        if (s.points.size() >= 2) ctx.out.addLine(p, s.points[1], c, width);
        break;
      // A point's size is in pixels (glPointSize); the list has no pixel-sized world disc, so
      // it becomes a disc of 1 cm per pixel, about right at broadcast distance.
      case RoboVizShapeKind::Point:
        ctx.out.addDisc(p, 0.005 * std::max(1.0, s.size), c);
        break;
      case RoboVizShapeKind::Sphere:
        ctx.out.addDisc(p, s.size, c);
        break;
      case RoboVizShapeKind::Polygon:
        if (s.points.size() >= 3) ctx.out.addConvexPolyFilled(s.points, c);
        break;
      case RoboVizShapeKind::Annotation:
        ctx.out.addText(p, s.text, c, ctx.textPx(12), TextAnchor::Centre);
        break;
    }
  }
  for (const RoboVizAgentText& a : scene.agentTexts) {
    const auto at = ctx.playerPos(a.agent);
    if (!at) continue;
    ctx.begin(Layer::RoboViz, Space::World, a.agent, "roboviz-agent");
    // RoboViz puts it 0.6 m above the agent; the renderer's number disc sits there, so
    // it goes just below the agent instead.
    ctx.out.addText(V3(at->x(), at->y() - 0.35, 0.0), a.text,
                    fromBytes({a.rgb[0], a.rgb[1], a.rgb[2], 255}), ctx.textPx(12), TextAnchor::Top,
                    true);
  }
}

void drawFocus(const OverlayContext& ctx, const DecisionTrace& t) {
  std::vector<std::pair<std::string, bool>> lines;  // text, bold
  lines.emplace_back("#" + std::to_string(t.player.unum) + " " +
                         std::string(sideName(t.player.side)) + "  t " + fixed(t.time_s, 2) +
                         " s  cycle " + std::to_string(t.cycle),
                     true);
  lines.emplace_back("action: " + t.action + (t.reason.empty() ? "" : " - " + t.reason), true);
  lines.emplace_back("ball conf " + fixed(t.ballConfidence, 2) + "  nearest " +
                         (t.isNearestToBall ? "yes" : "no") + "  owner " +
                         std::to_string(t.ballOwnership),
                     false);
  if (t.strategy.evaluated) {
    lines.emplace_back("strategy crisp " + fixed(t.strategy.crispOutput, 2) + ", " +
                           std::to_string(t.strategy.firedRules.size()) + " rules fired",
                       false);
  }
  for (const CheckTrace& c : t.checks) {
    lines.emplace_back(
        (c.applies ? "+ " : "- ") + c.name + (c.reason.empty() ? "" : ": " + c.reason), c.applies);
  }
  std::string skills;
  for (const SkillTrace& s : t.skills) {
    skills += (skills.empty() ? "" : " > ") + s.skill + "/" + s.state + " (" +
              std::to_string(s.stateCycles) + ")";
  }
  if (!skills.empty()) lines.emplace_back("skills: " + skills, false);
  const double row = 17 * ctx.textPx(1), pad = 8 * ctx.ui(), size = ctx.textPx(12);
  double widest = 0.0;
  for (const auto& line : lines) widest = std::max(widest, approxTextWidth(line.first, size));
  const double w = std::min(widest + 2 * pad, 0.6 * ctx.options.viewportWidth);
  // A line wider than the panel is cut with "..." rather than running off it.
  const auto maxChars = static_cast<std::size_t>((w - 2 * pad) / (0.62 * size));
  for (auto& line : lines) {
    if (line.first.size() > maxChars && maxChars > 3)
      line.first = line.first.substr(0, maxChars - 3) + "...";
  }
  const double h = 2 * pad + row * static_cast<double>(lines.size());
  const double margin = 10 * ctx.ui();
  const double x0 = ctx.options.viewportWidth - w - margin;
  double y0 = ctx.options.viewportHeight - h - margin;
  // Bottom right, or stacked above the legend when the two would overlap (a small frame).
  if (const auto legend = legendPanel(ctx); legend && legend->x1 + margin > x0) {
    y0 = std::max(margin, legend->y0 - h - margin);
  }
  ctx.begin(Layer::Focus, Space::Screen, t.player, "focus");
  ctx.out.addConvexPolyFilled(rect(x0, y0, x0 + w, y0 + h), ctx.colour(ThemeColour::Panel));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ctx.out.addText(V3(x0 + pad, y0 + pad + row * (static_cast<double>(i) + 0.5), 0),
                    lines[i].first,
                    i == 0 ? ctx.team(t.player.side) : ctx.colour(ThemeColour::Text), size,
                    TextAnchor::Left, lines[i].second);
  }
}

namespace {

// The legend's entries (those of the layers shown; the legend alone shows every entry) and its
// geometry, shared by drawLegend and by the focus panel, which stacks above it.
struct LegendLayout {
  std::vector<const ThemeEntry*> entries;
  PanelBox box{};
  double pad = 0, row = 0, colW = 0, size = 0, swatch = 0;
  std::size_t rows = 0;
};

std::optional<LegendLayout> legendLayout(const OverlayContext& ctx) {
  bool anyLayer = false;
  for (std::size_t i = 0; i < kThemeColourCount; ++i) {
    const Layer l = kThemeEntries[i].layer;
    anyLayer = anyLayer || (l != Layer::Legend && ctx.options.layers.has(l));
  }
  LegendLayout g;
  for (std::size_t i = 0; i < kThemeColourCount; ++i) {
    const ThemeEntry& e = kThemeEntries[i];
    if (!e.label.empty() && (!anyLayer || ctx.options.layers.has(e.layer))) g.entries.push_back(&e);
  }
  if (g.entries.empty()) return std::nullopt;
  g.size = ctx.textPx(12), g.swatch = 30 * ctx.ui();
  double widest = 0.0;
  for (const ThemeEntry* e : g.entries)
    widest = std::max(widest, approxTextWidth(e->label, g.size));
  g.row = 17 * ctx.textPx(1), g.pad = 8 * ctx.ui(), g.colW = g.swatch + widest + g.pad;
  // Wide and low covers less of the field: three columns when they fit in 0.6 of the width,
  // else as many as fit in the whole width (a small frame), at least one.
  const double margin = 10 * ctx.ui(), width = ctx.options.viewportWidth;
  const auto fits = [&](double columns, double share) {
    return columns * g.colW + g.pad <= share * width - (share < 1.0 ? 0.0 : 2 * margin);
  };
  std::size_t columns = 3;
  if (!fits(3, 0.6)) {
    columns = 1;
    for (std::size_t c = 3; c > 1; --c) {
      if (fits(static_cast<double>(c), 1.0)) {
        columns = c;
        break;
      }
    }
  }
  g.rows = (g.entries.size() + columns - 1) / columns;
  const double shown = static_cast<double>(std::min(columns, g.entries.size()));
  const double w = shown * g.colW + g.pad, h = 2 * g.pad + g.row * static_cast<double>(g.rows);
  const double x0 = margin, y0 = ctx.options.viewportHeight - h - margin;
  g.box = {x0, y0, x0 + w, y0 + h};
  return g;
}

}  // namespace

std::optional<PanelBox> legendPanel(const OverlayContext& ctx) {
  if (!ctx.options.layers.has(Layer::Legend)) return std::nullopt;
  const auto layout = legendLayout(ctx);
  if (!layout) return std::nullopt;
  return layout->box;
}

void drawLegend(const OverlayContext& ctx) {
  const auto layout = legendLayout(ctx);
  if (!layout) return;
  const LegendLayout& g = *layout;
  ctx.begin(Layer::Legend, Space::Screen, {}, "legend");
  ctx.out.addConvexPolyFilled(rect(g.box.x0, g.box.y0, g.box.x1, g.box.y1),
                              ctx.colour(ThemeColour::Panel));
  for (std::size_t i = 0; i < g.entries.size(); ++i) {
    const double x = g.box.x0 + g.pad + g.colW * static_cast<double>(i / g.rows);
    const double y = g.box.y0 + g.pad + g.row * (static_cast<double>(i % g.rows) + 0.5);
    const render::Rgba c =
        ctx.theme.colours[static_cast<std::size_t>(g.entries[i] - kThemeEntries.data())];
    ctx.out.addConvexPolyFilled(rect(x, y - 4 * ctx.ui(), x + 24 * ctx.ui(), y + 4 * ctx.ui()),
                                withAlpha(c, std::max(c.a, 0.6f)));
    ctx.out.addText(V3(x + g.swatch, y, 0), std::string(g.entries[i]->label),
                    ctx.colour(ThemeColour::Text), g.size, TextAnchor::Left);
  }
}

}  // namespace scorpius::overlays::detail
