// Team-level layers: strategic areas, fuzzy strategy, marking, ownership, say messages.

#include <array>
#include <cmath>
#include <string_view>

#include "overlays/overlay_context.h"

namespace scorpius::overlays::detail {
namespace {

using render::Space;
using render::TextAnchor;

constexpr std::array<std::string_view, 4> kStrategyNames = {"Danger", "Careful", "Attack",
                                                            "GoodToGoal"};

// The first trace of `side` with a strategy: every player of a team runs the same inference
// on the same shared ball, so one stands for the team.
const DecisionTrace* teamStrategy(const Traces& traces, Side side) {
  for (const DecisionTrace* t : traces) {
    if (t->player.side == side && t->strategy.evaluated) return t;
  }
  return nullptr;
}

// Sec1..Sec4 are the quarters of the field in the team frame (assets/fuzzy/strategy.fll):
// Sec1 in front of the own goal. The right team's own goal is at +x.
int sectionOf(const Frame& frame, Side side) {
  const double x = side == Side::Right ? -frame.ball.pos_m.x() : frame.ball.pos_m.x();
  const double q = frame.field.length_m / 4.0;
  return x < -q ? 1 : (x < 0.0 ? 2 : (x < q ? 3 : 4));
}

void drawSections(const OverlayContext& ctx, const Traces& traces) {
  const double hl = ctx.frame.field.halfLength(), hw = ctx.frame.field.halfWidth();
  const double q = ctx.frame.field.length_m / 4.0;
  ctx.begin(Layer::Strategy, Space::World, {}, "section");
  for (const double x : {-q, q}) {
    ctx.out.addLine(V3(x, -hw, 0), V3(x, hw, 0), ctx.colour(ThemeColour::Section), 1.5f);
  }
  const double bx = std::clamp(ctx.frame.ball.pos_m.x(), -hl, hl);
  const int quarter = std::min(3, static_cast<int>(std::floor((bx + hl) / q)));
  const double x0 = -hl + quarter * q;
  ctx.out.addConvexPolyFilled(
      {V3(x0, -hw, 0), V3(x0 + q, -hw, 0), V3(x0 + q, hw, 0), V3(x0, hw, 0)},
      ctx.colour(ThemeColour::SectionActive));
  for (const Side side : {Side::Left, Side::Right}) {
    if (teamStrategy(traces, side) == nullptr) continue;
    for (int i = 0; i < 4; ++i) {
      const double cx = -hl + (i + 0.5) * q;
      const int sec = side == Side::Left ? i + 1 : 4 - i;
      const bool active = i == quarter;
      ctx.begin(Layer::Strategy, Space::World, {side, 0}, active ? "section-ball" : "section");
      const double y = hw + (side == Side::Left ? 0.9 : 0.25);
      ctx.out.addText(V3(cx, y, 0), "Sec" + std::to_string(sec),
                      withAlpha(ctx.team(side), active ? 1.0f : 0.6f), ctx.textPx(active ? 15 : 12),
                      TextAnchor::Bottom, active);
    }
  }
}

}  // namespace

PanelBox strategyPanel(const OverlayContext& ctx, Side side) {
  const double w = 250 * ctx.ui(), h = 112 * ctx.ui(), m = 10 * ctx.ui();
  const double x0 = side == Side::Left ? m : ctx.options.viewportWidth - m - w;
  return {x0, m, x0 + w, m + h};
}

void drawStrategy(const OverlayContext& ctx, const Traces& traces) {
  drawSections(ctx, traces);
  for (const Side side : {Side::Left, Side::Right}) {
    const DecisionTrace* t = teamStrategy(traces, side);
    if (t == nullptr) continue;
    const StrategyTrace& s = t->strategy;
    const PanelBox b = strategyPanel(ctx, side);
    const double pad = 8 * ctx.ui(), row = 18 * ctx.ui();
    ctx.begin(Layer::Strategy, Space::Screen, t->player, "strategy");
    ctx.out.addConvexPolyFilled(rect(b.x0, b.y0, b.x1, b.y1), ctx.colour(ThemeColour::Panel));
    const bool chosenOk = s.chosen >= 0 && s.chosen < 4;
    const std::string chosen = chosenOk ? std::string(kStrategyNames[s.chosen]) : "-";
    // The team is told by the colour and the side of the screen (its name is in the HUD).
    ctx.out.addText(V3(b.x0 + pad, b.y0 + pad, 0), chosen, ctx.team(side), ctx.textPx(14),
                    TextAnchor::TopLeft, true);
    ctx.out.addText(V3(b.x1 - pad, b.y0 + pad, 0),
                    "ball in Sec" + std::to_string(sectionOf(ctx.frame, side)),
                    ctx.colour(ThemeColour::Text), ctx.textPx(12), TextAnchor::TopRight);
    const double labelW = approxTextWidth("GoodToGoal", ctx.textPx(12)) + pad,
                 barW = (b.x1 - b.x0) - labelW - 3 * pad - 34 * ctx.ui();
    for (int i = 0; i < 4; ++i) {
      const double y = b.y0 + pad + 22 * ctx.ui() + i * row;
      const double m = std::clamp(s.membership[static_cast<std::size_t>(i)], 0.0, 1.0);
      const double bx = b.x0 + pad + labelW;
      const bool isChosen = i == s.chosen;
      ctx.out.addText(V3(b.x0 + pad, y + row / 2, 0), std::string(kStrategyNames[i]),
                      ctx.colour(ThemeColour::Text), ctx.textPx(12), TextAnchor::Left, isChosen);
      ctx.out.addConvexPolyFilled(rect(bx, y + 3 * ctx.ui(), bx + barW, y + row - 3 * ctx.ui()),
                                  {1.0f, 1.0f, 1.0f, 0.15f});
      if (m > 0.0) {
        ctx.out.addConvexPolyFilled(
            rect(bx, y + 3 * ctx.ui(), bx + barW * m, y + row - 3 * ctx.ui()),
            isChosen ? ctx.team(side) : render::Rgba{0.85f, 0.85f, 0.85f, 0.8f});
      }
      ctx.out.addText(V3(bx + barW + pad / 2, y + row / 2, 0), fixed(m, 2),
                      ctx.colour(ThemeColour::Text), ctx.textPx(11), TextAnchor::Left);
    }
  }
}

void drawAreas(const OverlayContext& ctx, const Traces& traces) {
  constexpr std::size_t kMaxFilledAreas = 4;
  const bool fillAreas = traces.size() <= kMaxFilledAreas;
  for (const DecisionTrace* t : traces) {
    const StrategyTrace& s = t->strategy;
    if (!s.evaluated) continue;
    const render::Rgba team = ctx.team(t->player.side);
    ctx.begin(Layer::Areas, Space::World, t->player, "area");
    const Eigen::Vector2d lo = s.areaMin_m.cwiseMin(s.areaMax_m);
    const Eigen::Vector2d hi = s.areaMin_m.cwiseMax(s.areaMax_m);
    const std::vector<V3> box = {V3(lo.x(), lo.y(), 0), V3(hi.x(), lo.y(), 0),
                                 V3(hi.x(), hi.y(), 0), V3(lo.x(), hi.y(), 0)};
    // 22 overlapping translucent fills cost llvmpipe ~25 % of the frame (docs/overlays.md) and
    // blur into one another, so the fill is kept for a few selected players only.
    if (fillAreas) ctx.out.addConvexPolyFilled(box, withAlpha(team, 0.12f));
    ctx.out.addPolyline(box, withAlpha(team, 0.45f), 1.5f, true);
    ctx.begin(Layer::Areas, Space::World, t->player, "home");
    const V3 home = ground(s.homePosition_m);
    ctx.out.addDisc(home, 0.16, withAlpha(team, 0.9f));
    ctx.out.addDisc(home, 0.24, {1.0f, 1.0f, 1.0f, 0.8f}, false, 1.5f);
    const std::string label =
        "H" + std::to_string(t->player.unum) + (t->action.empty() ? "" : " " + t->action);
    ctx.out.addText(home - V3(0, 0.3, 0), label, withAlpha(team, 1.0f), ctx.textPx(11),
                    TextAnchor::Top);
  }
}

void drawMarking(const OverlayContext& ctx, const Traces& traces) {
  const bool focus = ctx.options.focusUnum != 0;
  for (const DecisionTrace* t : traces) {
    const MarkTrace& m = t->mark;
    if (!m.evaluated) continue;
    if (focus) {
      ctx.begin(Layer::Marking, Space::World, t->player, "mark-candidate");
      for (const MarkCandidateTrace& c : m.candidates) {
        ctx.out.addDisc(ground(c.pos_m), 0.32, ctx.colour(ThemeColour::Refused), false, 1.5f);
        ctx.out.addText(ground(c.pos_m) + V3(0, -0.4, 0), "threat " + fixed(c.threat, 2),
                        ctx.colour(ThemeColour::Marking), ctx.textPx(11), TextAnchor::Top);
      }
    }
    if (!m.ok) continue;
    const render::Rgba c = ctx.colour(ThemeColour::Marking);
    ctx.begin(Layer::Marking, Space::World, t->player, "mark");
    const V3 from = ground(t->selfPos_m), to = ground(m.markPoint_m);
    ctx.out.addLine(from, to, c, 2.5f);
    ctx.out.addDisc(to, 0.12, c);
    const V3 target = m.mode == MarkMode::Ball
                          ? V3(ctx.frame.ball.pos_m.x(), ctx.frame.ball.pos_m.y(), 0)
                          : ctx.playerPos(m.opponent).value_or(to);
    ctx.out.addDisc(V3(target.x(), target.y(), 0), 0.38, c, false, 2.0f);
    const std::string what =
        m.mode == MarkMode::Ball ? "marks ball" : "marks " + std::to_string(m.opponent.unum);
    ctx.out.addText((from + to) / 2 + V3(0, 0.15, 0), what, c, ctx.textPx(11), TextAnchor::Bottom);
  }
}

void drawOwnership(const OverlayContext& ctx, const Traces& traces) {
  for (const DecisionTrace* t : traces) {
    if (!t->isNearestToBall) continue;
    ctx.begin(Layer::Ownership, Space::World, t->player, "nearest");
    const V3 at = ctx.playerPos(t->player).value_or(ground(t->selfPos_m));
    ctx.out.addDisc(V3(at.x(), at.y(), 0), 0.45, ctx.colour(ThemeColour::Nearest), false, 3.0f);
  }
  for (const Side side : {Side::Left, Side::Right}) {
    const DecisionTrace* t = nullptr;
    for (const DecisionTrace* c : traces) {
      if (c->player.side == side) {
        t = c;
        break;
      }
    }
    if (t == nullptr) continue;
    const int own = t->ballOwnership;
    const ThemeColour colour =
        own == 1 ? ThemeColour::OwnerOurs
                 : (own == 0 ? ThemeColour::OwnerTheirs : ThemeColour::OwnerUnknown);
    const std::string text =
        own == 1 ? "ball: ours (1)" : (own == 0 ? "ball: theirs (0)" : "ball: undetermined (-1)");
    const PanelBox b = strategyPanel(ctx, side);
    const double y0 = b.y1 + 4 * ctx.ui(), y1 = y0 + 24 * ctx.ui();
    ctx.begin(Layer::Ownership, Space::Screen, t->player, "ownership");
    ctx.out.addConvexPolyFilled(rect(b.x0, y0, b.x1, y1), ctx.colour(ThemeColour::Panel));
    ctx.out.addDisc(V3(b.x0 + 16 * ctx.ui(), (y0 + y1) / 2, 0), 6 * ctx.ui(), ctx.colour(colour));
    ctx.out.addText(V3(b.x0 + 28 * ctx.ui(), (y0 + y1) / 2, 0), text, ctx.colour(colour),
                    ctx.textPx(13), TextAnchor::Left, true);
  }
}

void drawSay(const OverlayContext& ctx, const Traces& traces) {
  for (const DecisionTrace* t : traces) {
    if (t->say.empty()) continue;
    ctx.begin(Layer::Say, Space::World, t->player, "say");
    const V3 at = ctx.playerPos(t->player).value_or(ground(t->selfPos_m));
    // Below the speaker: the renderer's number disc is above it.
    ctx.out.addText(V3(at.x(), at.y() - 0.4, 0.0), "\"" + t->say + "\"",
                    ctx.colour(ThemeColour::Say), ctx.textPx(13), TextAnchor::Top, true);
  }
}

}  // namespace scorpius::overlays::detail
