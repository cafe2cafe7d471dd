#include "render/overlay_tessellator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

namespace scorpius::render {
namespace {

struct Tessellator {
  const CameraView& camera;
  Viewport viewport;
  FontAtlas& fonts;
  VertexBatch& batch;
  Space space = Space::World;
  Rgba colour;

  [[nodiscard]] Eigen::Vector3f at(const Eigen::Vector3d& p) const {
    if (space == Space::Screen) return {static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f};
    return {static_cast<float>(p.x()), static_cast<float>(p.y()),
            static_cast<float>(p.z()) + kOverlayLift_m};
  }
  // A point at `angle` and `radius` around `centre` in the plane of the space. Screen y grows
  // downwards, so screen angles turn clockwise on the image, like a y-down plot.
  [[nodiscard]] Eigen::Vector3f around(const Eigen::Vector3d& centre, double angle,
                                       double radius) const {
    return at(centre + Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0) * radius);
  }
  [[nodiscard]] int segmentsFor(double sweep_rad, double radius) const {
    const double perFullCircle = space == Space::World ? 48.0 : std::clamp(radius, 16.0, 96.0);
    return std::max(
        2, static_cast<int>(std::ceil(perFullCircle * sweep_rad / (2 * std::numbers::pi))));
  }

  void operator()(const Line& line) {
    batch.begin(GL_LINES, space, line.width_px);
    batch.add(at(line.a), colour);
    batch.add(at(line.b), colour);
  }
  void operator()(const Polyline& line) {
    if (line.points.size() < 2) return;
    batch.begin(line.closed ? GL_LINE_LOOP : GL_LINE_STRIP, space, line.width_px);
    for (const auto& p : line.points) batch.add(at(p), colour);
  }
  void operator()(const ConvexPolyFilled& poly) {
    if (poly.points.size() < 3) return;
    batch.begin(GL_TRIANGLE_FAN, space);
    for (const auto& p : poly.points) batch.add(at(p), colour);
  }
  void operator()(const Disc& disc) {
    const int n = segmentsFor(2 * std::numbers::pi, disc.radius);
    if (disc.filled) {
      batch.begin(GL_TRIANGLE_FAN, space);
      batch.add(at(disc.centre), colour);
      for (int i = 0; i <= n; ++i)
        batch.add(around(disc.centre, 2 * std::numbers::pi * i / n, disc.radius), colour);
    } else {
      batch.begin(GL_LINE_LOOP, space, disc.width_px);
      for (int i = 0; i < n; ++i)
        batch.add(around(disc.centre, 2 * std::numbers::pi * i / n, disc.radius), colour);
    }
  }
  void operator()(const Cone& cone) {
    const double sweep = 2.0 * std::clamp(cone.halfAngle_rad, 0.0, std::numbers::pi);
    const int n = segmentsFor(sweep, cone.length);
    batch.begin(GL_TRIANGLE_FAN, space);
    batch.add(at(cone.apex), colour);
    const double start = cone.direction_rad - sweep / 2.0;
    for (int i = 0; i <= n; ++i)
      batch.add(around(cone.apex, start + sweep * i / n, cone.length), colour);
  }
  void operator()(const Text& text) {
    Eigen::Vector2f pos(static_cast<float>(text.pos.x()), static_cast<float>(text.pos.y()));
    if (space == Space::World) {
      const auto projected = projectToScreen(camera, viewport, text.pos.cast<float>());
      if (!projected) return;
      pos = *projected;
    }
    fonts.appendText(batch, text.text, pos, text.size_px, text.anchor, colour, text.bold);
  }
};

}  // namespace

std::optional<Eigen::Vector2f> projectToScreen(const CameraView& camera, const Viewport& viewport,
                                               const Eigen::Vector3f& world) {
  const Eigen::Vector4f clip = camera.viewProjection() * world.homogeneous();
  if (clip.w() <= 1e-6f) return std::nullopt;
  const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector2f((x + 1.0f) * 0.5f * static_cast<float>(viewport.width),
                         (1.0f - y) * 0.5f * static_cast<float>(viewport.height));
}

void tessellateOverlays(const DrawList& list, const CameraView& camera, const Viewport& viewport,
                        FontAtlas& fonts, VertexBatch& batch) {
  const auto& commands = list.commands();
  std::vector<std::size_t> order(commands.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return commands[a].layer < commands[b].layer;
  });
  Tessellator t{camera, viewport, fonts, batch, Space::World, Rgba{}};
  for (const std::size_t i : order) {
    t.space = commands[i].space;
    t.colour = commands[i].rgba;
    std::visit(t, commands[i].shape);
  }
}

}  // namespace scorpius::render
