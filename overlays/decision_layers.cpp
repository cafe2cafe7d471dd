// Phase-1 decision layers: pass candidates, the dribble cone, shoot targets.

#include <cmath>

#include "overlays/overlay_context.h"

namespace scorpius::overlays::detail {
namespace {

using render::Space;
using render::TextAnchor;

ThemeColour passColour(PassType type) {
  switch (type) {
    case PassType::Secure:
      return ThemeColour::PassSecure;
    case PassType::Normal:
      return ThemeColour::PassNormal;
    case PassType::Risky:
      return ThemeColour::PassRisky;
  }
  return ThemeColour::PassSecure;
}

V3 ballOf(const DecisionTrace& t) {
  return {t.ball.pos_m.x(), t.ball.pos_m.y(), 0.0};
}

std::string passLabel(const PassCandidateTrace& c) {
  if (!c.ok) return "x " + std::string(refusalName(c.refusal));
  return std::string(passTypeName(c.type)) + " r" + fixed(c.risk, 2) + " t1 " + fixed(c.t1_s, 2) +
         " t2 " + fixed(c.t2_s, 2);
}

}  // namespace

void drawPasses(const OverlayContext& ctx, const Traces& traces) {
  for (const DecisionTrace* t : traces) {
    const PassTrace& pass = t->pass;
    if (!pass.evaluated) continue;
    const V3 ball = ballOf(*t);
    for (std::size_t i = 0; i < pass.candidates.size(); ++i) {
      const PassCandidateTrace& c = pass.candidates[i];
      const bool chosen = static_cast<int>(i) == pass.chosen;
      const V3 target = ground(c.target_m);
      const V3 d = target - ball;
      const double length = d.norm();
      if (length < 1e-6) continue;
      const render::Rgba colour =
          c.ok ? ctx.colour(passColour(c.type)) : ctx.colour(ThemeColour::Refused);
      const std::string check = "pass:" + std::to_string(c.receiver.unum);
      ctx.begin(Layer::Passes, Space::World, t->player, check);
      ctx.out.addCone(ball, std::atan2(d.y(), d.x()), std::max(0.0, c.maxPassError_rad), length,
                      withAlpha(colour, c.ok ? 0.22f : 0.08f));
      ctx.out.addLine(ball, target, withAlpha(colour, c.ok ? 0.95f : 0.5f), c.ok ? 2.0f : 1.0f);
      // Below the receiver: the renderer puts the number disc above it.
      ctx.out.addText(target - V3(0, 0.45, 0), passLabel(c), withAlpha(colour, 1.0f),
                      ctx.textPx(11), TextAnchor::Top, chosen);
      if (chosen) {
        ctx.begin(Layer::Passes, Space::World, t->player,
                  "pass-chosen:" + std::to_string(c.receiver.unum));
        ctx.out.addLine(ball, target, ctx.colour(ThemeColour::PassChosen), 4.5f);
        ctx.out.addLine(ball, target, ctx.colour(passColour(c.type)), 2.0f);
        ctx.out.addDisc(target, 0.3, ctx.colour(ThemeColour::PassChosen), false, 2.5f);
      }
    }
  }
}

void drawDribble(const OverlayContext& ctx, const Traces& traces) {
  for (const DecisionTrace* t : traces) {
    const DribbleTrace& d = t->dribble;
    if (!d.evaluated) continue;
    const V3 apex = ground(d.apex_m);
    const render::Rgba cone = d.ok ? ctx.colour(ThemeColour::DribbleOk)
                                   : withAlpha(ctx.colour(ThemeColour::Refused), 0.25f);
    ctx.begin(Layer::Dribble, Space::World, t->player, "dribble");
    ctx.out.addCone(apex, d.direction_rad, d.halfAngle_rad, d.secureDistance_m, cone);
    for (const double side : {-1.0, 1.0}) {
      const double a = d.direction_rad + side * d.halfAngle_rad;
      ctx.out.addLine(apex, apex + d.secureDistance_m * V3(std::cos(a), std::sin(a), 0),
                      withAlpha(cone, 0.9f), 1.5f);
    }
    const V3 tip = apex + (d.secureDistance_m + 0.25) *
                              V3(std::cos(d.direction_rad), std::sin(d.direction_rad), 0);
    const std::string label =
        d.ok ? "dribble t1 " + fixed(d.t1_s, 2) : "x " + std::string(refusalName(d.refusal));
    ctx.out.addText(tip, label, withAlpha(cone, 1.0f), ctx.textPx(11), TextAnchor::Centre);
    ctx.begin(Layer::Dribble, Space::World, t->player, "dribble-opponent");
    for (const PlayerId& id : d.opponentsInCone) {
      if (const auto at = ctx.playerPos(id)) {
        ctx.out.addDisc(V3(at->x(), at->y(), 0), 0.4, ctx.colour(ThemeColour::DribbleBlocked),
                        false, 3.0f);
      }
    }
  }
}

void drawShoot(const OverlayContext& ctx, const Traces& traces) {
  for (const DecisionTrace* t : traces) {
    const ShootTrace& s = t->shoot;
    if (!s.evaluated) continue;
    const V3 ball = ballOf(*t);
    for (std::size_t i = 0; i < s.targets.size(); ++i) {
      const ShootTargetTrace& g = s.targets[i];
      const bool chosen = static_cast<int>(i) == s.chosen;
      const V3 target = ground(g.shot.target_m);
      const render::Rgba colour =
          chosen ? ctx.colour(ThemeColour::ShootChosen)
                 : (g.ok ? ctx.colour(ThemeColour::ShootTarget) : ctx.colour(ThemeColour::Refused));
      ctx.begin(Layer::Shoot, Space::World, t->player,
                (chosen ? "shoot-chosen:" : "shoot:") + std::to_string(i));
      ctx.out.addLine(ball, target, withAlpha(colour, chosen ? 1.0f : 0.55f), chosen ? 3.5f : 1.0f);
      ctx.out.addDisc(target, chosen ? 0.12 : 0.07, colour);
      // Targets sit about 0.3 m apart on the goal line: stagger the labels behind it.
      const double out = (target.x() >= 0 ? 1.0 : -1.0) * (0.45 + 0.9 * static_cast<double>(i % 2));
      const std::string dt = (g.dt_s >= 0 ? "+" : "") + fixed(g.dt_s, 2);
      ctx.out.addText(target + V3(out, 0, 0), dt, colour, ctx.textPx(chosen ? 13 : 10),
                      TextAnchor::Centre, chosen);
    }
  }
}

}  // namespace scorpius::overlays::detail
