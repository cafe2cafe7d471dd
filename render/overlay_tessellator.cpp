#include "render/overlay_tessellator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <vector>

#include <Eigen/LU>

namespace scorpius::render {
namespace {

// World-space line segments as ribbons of two triangles, the quads GL's wide lines cover, for
// the CPU compositor, which draws triangles only (render/screen_compositor.h). Each corner
// keeps the clip-space depth and w of its end point, as a wide line's fragments do, and only
// moves across the image.
class WorldRibbons {
 public:
  WorldRibbons(const CameraView& camera, const Viewport& viewport)
      : vp_(camera.viewProjection().cast<double>()),
        inverseVp_(vp_.inverse()),
        pixel_(2.0 / viewport.width, 2.0 / viewport.height) {}

  // The four corners of segment a-b (a's two, then b's two), or nothing when it is behind the
  // camera or shorter than a thousandth of a pixel.
  [[nodiscard]] std::optional<std::array<Eigen::Vector3f, 4>> corners(const Eigen::Vector3f& a,
                                                                      const Eigen::Vector3f& b,
                                                                      float width_px) const {
    Eigen::Vector4d ca = vp_ * a.cast<double>().homogeneous();
    Eigen::Vector4d cb = vp_ * b.cast<double>().homogeneous();
    if (!clipToNearPlane(ca, cb)) return std::nullopt;
    const Eigen::Vector2d sa = ca.head<2>() / ca.w(), sb = cb.head<2>() / cb.w();
    const Eigen::Vector2d along = (sb - sa).cwiseQuotient(pixel_);  // in pixels
    if (along.norm() < 1e-3) return std::nullopt;
    // GL's rule for non-antialiased wide lines: the width rounded to whole pixels (1.5 px draws
    // 2), across the minor axis (a column of them per pixel along an x-major line), so the
    // ribbon covers what the GL line covers.
    const double half = 0.5 * std::max(1.0, std::round(static_cast<double>(width_px)));
    const Eigen::Vector2d side = std::abs(along.x()) >= std::abs(along.y())
                                     ? Eigen::Vector2d(0.0, half)
                                     : Eigen::Vector2d(half, 0.0);
    const Eigen::Vector2d offset = side.cwiseProduct(pixel_);  // in NDC
    return std::array<Eigen::Vector3f, 4>{corner(ca, offset), corner(ca, -offset),
                                          corner(cb, -offset), corner(cb, offset)};
  }

 private:
  // GL's near plane is z = -w; a segment crossing it is cut there, as GL's clipper does.
  static bool clipToNearPlane(Eigen::Vector4d& a, Eigen::Vector4d& b) {
    const double da = a.z() + a.w(), db = b.z() + b.w();
    if (da < 0.0 && db < 0.0) return false;
    if (da < 0.0) a = a + (b - a) * (da / (da - db));
    if (db < 0.0) b = b + (a - b) * (db / (db - da));
    return a.w() > 0.0 && b.w() > 0.0;
  }
  [[nodiscard]] Eigen::Vector3f corner(const Eigen::Vector4d& clip,
                                       const Eigen::Vector2d& offsetNdc) const {
    Eigen::Vector4d moved = clip;
    moved.head<2>() += offsetNdc * clip.w();
    return (inverseVp_ * moved).hnormalized().cast<float>();
  }
  Eigen::Matrix4d vp_, inverseVp_;
  Eigen::Vector2d pixel_;  // one pixel in NDC units, x and y
};

struct Tessellator {
  const CameraView& camera;
  Viewport viewport;
  FontAtlas& fonts;
  VertexBatch& batch;
  const WorldRibbons* ribbons = nullptr;  // world lines as ribbons; GL wide lines without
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
  [[nodiscard]] bool asRibbons() const { return space == Space::World && ribbons != nullptr; }
  void segment(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float width_px) {
    if (!asRibbons()) {
      batch.add(a, colour);
      batch.add(b, colour);
    } else if (const auto q = ribbons->corners(a, b, width_px)) {
      batch.addQuad((*q)[0], (*q)[1], (*q)[2], (*q)[3], colour);
    }
  }
  void beginSegments(float width_px) {
    if (asRibbons()) {
      batch.begin(GL_TRIANGLES, space);
    } else {
      batch.begin(GL_LINES, space, width_px);
    }
  }
  void segments(const std::vector<Eigen::Vector3f>& points, bool closed, float width_px) {
    beginSegments(width_px);
    const std::size_t n = points.size();
    for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      segment(points[i], points[(i + 1) % n], width_px);
    }
  }
  [[nodiscard]] std::vector<Eigen::Vector3f> arc(const Eigen::Vector3d& centre, double start,
                                                 double sweep, double radius, int n,
                                                 bool last) const {
    std::vector<Eigen::Vector3f> points;
    points.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i < n + (last ? 1 : 0); ++i)
      points.push_back(around(centre, start + sweep * i / n, radius));
    return points;
  }

  void operator()(const Line& line) {
    beginSegments(line.width_px);
    segment(at(line.a), at(line.b), line.width_px);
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

namespace {

// World to pixels (top-left origin) through `vp`, in the float steps GL takes; nullopt behind
// the camera (or for a NaN w).
std::optional<Eigen::Vector2f> projectWith(const Eigen::Matrix4f& vp, const Viewport& viewport,
                                           const Eigen::Vector3f& world) {
  const Eigen::Vector4f clip = vp * world.homogeneous();
  if (!(clip.w() > 1e-6f)) return std::nullopt;
  const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector2f((x + 1.0f) * 0.5f * static_cast<float>(viewport.width),
                         (1.0f - y) * 0.5f * static_cast<float>(viewport.height));
}

}  // namespace

std::optional<Eigen::Vector2f> projectToScreen(const CameraView& camera, const Viewport& viewport,
                                               const Eigen::Vector3f& world) {
  return projectWith(camera.viewProjection(), viewport, world);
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

namespace {

void tessellateWith(const std::vector<const DrawCmd*>& ordered, const CameraView& camera,
                    const Viewport& viewport, FontAtlas& fonts, VertexBatch& batch,
                    const WorldRibbons* ribbons) {
  Tessellator t{camera, viewport, fonts, batch, ribbons, Space::World, Rgba{}};
  for (const DrawCmd* cmd : ordered) {
    t.space = cmd->space;
    t.colour = cmd->rgba;
    std::visit(t, cmd->shape);
  }
}

// Beyond this a pixel coordinate is no use and its fixed-point snap could overflow.
constexpr float kMaxProjected_px = 1e6f;

}  // namespace

void tessellateCommands(const std::vector<const DrawCmd*>& ordered, const CameraView& camera,
                        const Viewport& viewport, FontAtlas& fonts, VertexBatch& batch) {
  tessellateWith(ordered, camera, viewport, fonts, batch, nullptr);
}

bool tessellateGroundOnScreen(const std::vector<const DrawCmd*>& ground, const CameraView& camera,
                              const Viewport& viewport, FontAtlas& fonts, VertexBatch& scratch,
                              VertexBatch& out) {
  scratch.clear();
  const WorldRibbons ribbons(camera, viewport);
  tessellateWith(ground, camera, viewport, fonts, scratch, &ribbons);
  const Eigen::Matrix4f vp = camera.viewProjection();
  const auto& world = scratch.vertices(Space::World);
  out.begin(GL_TRIANGLES, Space::Screen);
  for (const DrawRange& range : scratch.ranges()) {
    if (range.space != Space::World || range.count == 0) continue;
    if (range.mode != GL_TRIANGLES || range.texture != 0) return false;
    for (GLsizei i = 0; i < range.count; ++i) {
      const UnlitVertex& v =
          world[static_cast<std::size_t>(range.first) + static_cast<std::size_t>(i)];
      const auto p = projectWith(vp, viewport, Eigen::Vector3f(v.x, v.y, v.z));
      if (!p) return false;  // behind the camera: GL clips, we do not
      if (!(std::abs(p->x()) < kMaxProjected_px && std::abs(p->y()) < kMaxProjected_px)) {
        return false;
      }
      out.add(Eigen::Vector3f(p->x(), p->y(), 0.0f), Rgba{v.r, v.g, v.b, v.a});
    }
  }
  return true;
}

}  // namespace scorpius::render
