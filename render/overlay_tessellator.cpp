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
  // Pixels per metre (World) or 1 (Screen) at `p`: round shapes get as many segments as they
  // are pixels in radius (12..48 in the world, 16..96 on screen), so a 6 px home ring is not
  // drawn with 48 sub-pixel segments, each of which llvmpipe sets up like a long one.
  [[nodiscard]] double pixelsPerUnit(const Eigen::Vector3d& p) const {
    if (space == Space::Screen) return 1.0;
    if (camera.orthographic) return camera.pixelsPerMetreAtUnitDistance;
    const double distance = std::max((p.cast<float>() - camera.eye).norm(), 0.1f);
    return camera.pixelsPerMetreAtUnitDistance / distance;
  }
  [[nodiscard]] int segmentsFor(double sweep_rad, double radius, const Eigen::Vector3d& c) const {
    const double radius_px = radius * pixelsPerUnit(c);
    const double perFullCircle =
        space == Space::World ? std::clamp(radius_px, 12.0, 48.0) : std::clamp(radius, 16.0, 96.0);
    return std::max(
        2, static_cast<int>(std::ceil(perFullCircle * sweep_rad / (2 * std::numbers::pi))));
  }

  // Fans become triangle lists and strips or loops line lists, the same triangles and segments
  // in the same order, so consecutive commands of one style share a draw call.
  void fan(const Eigen::Vector3f& hub, const std::vector<Eigen::Vector3f>& rim) {
    batch.begin(GL_TRIANGLES, space);
    for (std::size_t i = 0; i + 1 < rim.size(); ++i) {
      batch.add(hub, colour);
      batch.add(rim[i], colour);
      batch.add(rim[i + 1], colour);
    }
  }
  void segments(const std::vector<Eigen::Vector3f>& points, bool closed, float width_px) {
    batch.begin(GL_LINES, space, width_px);
    const std::size_t n = points.size();
    for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      batch.add(points[i], colour);
      batch.add(points[(i + 1) % n], colour);
    }
  }
  [[nodiscard]] std::vector<Eigen::Vector3f> arc(const Eigen::Vector3d& centre, double start,
                                                 double sweep, double radius, int n,
                                                 bool last) const {
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < n + (last ? 1 : 0); ++i)
      points.push_back(around(centre, start + sweep * i / n, radius));
    return points;
  }

  void operator()(const Line& line) {
    batch.begin(GL_LINES, space, line.width_px);
    batch.add(at(line.a), colour);
    batch.add(at(line.b), colour);
  }
  void operator()(const Polyline& line) {
    if (line.points.size() < 2) return;
    std::vector<Eigen::Vector3f> points;
    for (const auto& p : line.points) points.push_back(at(p));
    segments(points, line.closed, line.width_px);
  }
  void operator()(const ConvexPolyFilled& poly) {
    if (poly.points.size() < 3) return;
    std::vector<Eigen::Vector3f> rim;
    for (std::size_t i = 1; i < poly.points.size(); ++i) rim.push_back(at(poly.points[i]));
    fan(at(poly.points[0]), rim);
  }
  void operator()(const Disc& disc) {
    const int n = segmentsFor(2 * std::numbers::pi, disc.radius, disc.centre);
    if (disc.filled) {
      fan(at(disc.centre), arc(disc.centre, 0.0, 2 * std::numbers::pi, disc.radius, n, true));
    } else {
      segments(arc(disc.centre, 0.0, 2 * std::numbers::pi, disc.radius, n, false), true,
               disc.width_px);
    }
  }
  void operator()(const Cone& cone) {
    const double sweep = 2.0 * std::clamp(cone.halfAngle_rad, 0.0, std::numbers::pi);
    const int n = segmentsFor(sweep, cone.length, cone.apex);
    const double start = cone.direction_rad - sweep / 2.0;
    fan(at(cone.apex), arc(cone.apex, start, sweep, cone.length, n, true));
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
  std::vector<const DrawCmd*> ordered;
  ordered.reserve(commands.size());
  for (const std::size_t i : order) ordered.push_back(&commands[i]);
  tessellateCommands(ordered, camera, viewport, fonts, batch);
}

void tessellateCommands(const std::vector<const DrawCmd*>& ordered, const CameraView& camera,
                        const Viewport& viewport, FontAtlas& fonts, VertexBatch& batch) {
  Tessellator t{camera, viewport, fonts, batch, Space::World, Rgba{}};
  for (const DrawCmd* cmd : ordered) {
    t.space = cmd->space;
    t.colour = cmd->rgba;
    std::visit(t, cmd->shape);
  }
}

}  // namespace scorpius::render
