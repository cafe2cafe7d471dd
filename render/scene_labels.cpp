#include "render/scene_labels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/palette.h"

namespace scorpius::render {
namespace {

using V = Eigen::Vector3d;
constexpr float kReferenceHeight_px = 720.0f;  // label sizes below are for 720p and scale with it
constexpr double kLabelAboveNao_m = 0.32;      // above the torso origin: clears the 0.58 m head
constexpr double kLabelAboveSphere_m = 0.12;

double bodyRadius_m(const Player& player) {
  return player.kind == BodyKind::Sphere ? player.radius_m : 0.15;  // a Nao seen from above
}

Rgba darker(Rgba c, float f) {
  return {c.r * f, c.g * f, c.b * f, c.a};
}

std::string halfName(int half) {
  if (half == 1) return "1st half";
  if (half == 2) return "2nd half";
  return "half " + std::to_string(half);
}

}  // namespace

std::string formatClock(double time_s) {
  const long total = std::max(0L, static_cast<long>(std::floor(time_s)));
  char text[32];
  std::snprintf(text, sizeof text, "%02ld:%02ld", total / 60, total % 60);
  return text;
}

void appendPlayerNumbers(const Frame& frame, const CameraView& camera, const Viewport& viewport,
                         DrawList& out) {
  const float scale = static_cast<float>(viewport.height) / kReferenceHeight_px;
  const double radius = 10.0 * scale;
  out.setSpace(Space::Screen);
  for (const Player& player : frame.players) {
    if (player.id.unum == 0) continue;
    const double above =
        player.kind == BodyKind::Sphere ? player.radius_m + kLabelAboveSphere_m : kLabelAboveNao_m;
    const auto anchor =
        projectToScreen(camera, viewport, (player.pos_m + V(0, 0, above)).cast<float>());
    if (!anchor) continue;
    // The disc sits just above the projected point so it never covers the player itself; seen
    // from straight above that point is the player's centre, so lift it by the body's radius.
    const double body_px = camera.orthographic
                               ? camera.pixelsPerMetreAtUnitDistance * bodyRadius_m(player) + 2.0
                               : 0.0;
    V centre(anchor->x(), anchor->y() - radius - body_px, 0.0);
    // A player at the image border keeps a whole label; one well outside gets none.
    const double margin = radius + 2.0 * scale;
    const double w = viewport.width, h = viewport.height;
    if (centre.x() < -margin || centre.x() > w + margin || centre.y() < -margin ||
        centre.y() > h + margin) {
      continue;
    }
    centre.x() = std::clamp(centre.x(), margin, w - margin);
    centre.y() = std::clamp(centre.y(), margin, h - margin);
    out.setSource(Source{player.id.unum, static_cast<int>(player.id.side), "number"});
    const Rgba team = palette::teamColour(player.id.side);
    out.addDisc(centre, radius + 1.5 * scale, {0.05f, 0.05f, 0.05f, 0.85f});
    out.addDisc(centre, radius, darker(team, 0.7f));
    out.addText(centre, std::to_string(player.id.unum), palette::kHudText, 13.0f * scale,
                TextAnchor::Centre, true);
  }
  out.setSource({});
}

void appendHud(const Frame& frame, const Viewport& viewport, FontAtlas& fonts, DrawList& out) {
  const float scale = static_cast<float>(viewport.height) / kReferenceHeight_px;
  const GameState& game = frame.game;
  const std::string left = game.teamLeft.empty() ? "Left" : game.teamLeft;
  const std::string right = game.teamRight.empty() ? "Right" : game.teamRight;
  const std::string score =
      std::to_string(game.scoreLeft) + " : " + std::to_string(game.scoreRight);
  const std::string status = formatClock(game.time_s) + "   " + halfName(game.half) + "   " +
                             std::string(playModeName(game.playMode));
  const float nameSize = 18.0f * scale, scoreSize = 22.0f * scale, statusSize = 14.0f * scale;
  const float gap = 18.0f * scale, swatch = 12.0f * scale;
  const float scoreWidth = fonts.measure(score, scoreSize, true).x();
  const float sideWidth =
      std::max(fonts.measure(left, nameSize, true).x(), fonts.measure(right, nameSize, true).x()) +
      gap + swatch + gap;
  const float width =
      std::max(scoreWidth + 2 * sideWidth, fonts.measure(status, statusSize, false).x() + 2 * gap);
  const float cx = std::round(static_cast<float>(viewport.width) / 2.0f);
  const float top = 8.0f * scale, row1 = top + 20.0f * scale, row2 = top + 46.0f * scale;
  const float bottom = top + 60.0f * scale;
  out.setSpace(Space::Screen);
  out.setSource(Source{0, 0, "hud"});
  out.addConvexPolyFilled({V(cx - width / 2, top, 0), V(cx + width / 2, top, 0),
                           V(cx + width / 2, bottom, 0), V(cx - width / 2, bottom, 0)},
                          palette::kHudPanel);
  const double sx = scoreWidth / 2 + gap;  // swatches sit between names and score
  for (const auto& [sign, colour] :
       {std::pair{-1.0, palette::kLeftTeam}, std::pair{1.0, palette::kRightTeam}}) {
    const double x0 = cx + sign * sx, x1 = cx + sign * (sx + swatch);
    out.addConvexPolyFilled(
        {V(std::min(x0, x1), row1 - swatch / 2, 0), V(std::max(x0, x1), row1 - swatch / 2, 0),
         V(std::max(x0, x1), row1 + swatch / 2, 0), V(std::min(x0, x1), row1 + swatch / 2, 0)},
        colour);
  }
  out.addText(V(cx - sx - swatch - gap / 2, row1, 0), left, palette::kHudText, nameSize,
              TextAnchor::Right, true);
  out.addText(V(cx + sx + swatch + gap / 2, row1, 0), right, palette::kHudText, nameSize,
              TextAnchor::Left, true);
  out.addText(V(cx, row1, 0), score, palette::kHudText, scoreSize, TextAnchor::Centre, true);
  out.addText(V(cx, row2, 0), status, {0.85f, 0.85f, 0.85f, 1.0f}, statusSize, TextAnchor::Centre,
              false);
  out.setSource({});
}

}  // namespace scorpius::render
