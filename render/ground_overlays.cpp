#include "render/ground_overlays.h"

#include <algorithm>
#include <numeric>

namespace scorpius::render {
namespace {

bool onGround(const Eigen::Vector3d& p) {
  return p.z() == 0.0;  // overlays put ground points at exactly 0 (DrawList: 2-D points)
}

bool allOnGround(const std::vector<Eigen::Vector3d>& points) {
  return std::all_of(points.begin(), points.end(), onGround);
}

// Whether a world shape lies flat on the grass. Text is placed upright on the screen.
struct GroundTest {
  bool operator()(const Line& s) const { return onGround(s.a) && onGround(s.b); }
  bool operator()(const Polyline& s) const { return allOnGround(s.points); }
  bool operator()(const ConvexPolyFilled& s) const { return allOnGround(s.points); }
  bool operator()(const Disc& s) const { return onGround(s.centre); }
  bool operator()(const Cone& s) const { return onGround(s.apex); }
  bool operator()(const Text& /*s*/) const { return false; }
};

struct SameShape {
  bool operator()(const Line& a, const Line& b) const {
    return a.a == b.a && a.b == b.b && a.width_px == b.width_px;
  }
  bool operator()(const Polyline& a, const Polyline& b) const {
    return a.points == b.points && a.width_px == b.width_px && a.closed == b.closed;
  }
  bool operator()(const ConvexPolyFilled& a, const ConvexPolyFilled& b) const {
    return a.points == b.points;
  }
  bool operator()(const Disc& a, const Disc& b) const {
    return a.centre == b.centre && a.radius == b.radius && a.filled == b.filled &&
           a.width_px == b.width_px;
  }
  bool operator()(const Cone& a, const Cone& b) const {
    return a.apex == b.apex && a.direction_rad == b.direction_rad &&
           a.halfAngle_rad == b.halfAngle_rad && a.length == b.length;
  }
  bool operator()(const Text& a, const Text& b) const {
    return a.pos == b.pos && a.text == b.text && a.size_px == b.size_px && a.anchor == b.anchor &&
           a.bold == b.bold;
  }
  template <typename A, typename B>
  bool operator()(const A& /*a*/, const B& /*b*/) const {
    return false;
  }
};

}  // namespace

GroundPrefix findGroundPrefix(const DrawList& list) {
  const auto& commands = list.commands();
  std::vector<std::size_t> order(commands.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return commands[a].layer < commands[b].layer;
  });
  GroundPrefix prefix;
  prefix.ordered.reserve(commands.size());
  bool open = true;
  for (const std::size_t i : order) {
    const DrawCmd& cmd = commands[i];
    const bool worldShape = cmd.space == Space::World && !std::holds_alternative<Text>(cmd.shape);
    if (open && worldShape) {
      if (std::visit(GroundTest{}, cmd.shape)) {
        prefix.ground.push_back(prefix.ordered.size());
      } else {
        open = false;
      }
    }
    prefix.ordered.push_back(&cmd);
  }
  return prefix;
}

bool sameDrawing(const DrawCmd& a, const DrawCmd& b) {
  return a.layer == b.layer && a.space == b.space && a.rgba == b.rgba &&
         std::visit(SameShape{}, a.shape, b.shape);
}

std::size_t commonGroundCount(const GroundPrefix& prefix, const std::vector<DrawCmd>& previous) {
  const std::size_t n = std::min(prefix.ground.size(), previous.size());
  std::size_t k = 0;
  while (k < n && sameDrawing(*prefix.ordered[prefix.ground[k]], previous[k])) ++k;
  return k;
}

std::vector<const DrawCmd*> groundCommands(const GroundPrefix& prefix, std::size_t count) {
  std::vector<const DrawCmd*> commands;
  commands.reserve(count);
  for (std::size_t k = 0; k < count; ++k) commands.push_back(prefix.ordered[prefix.ground[k]]);
  return commands;
}

std::vector<DrawCmd> groundCopies(const GroundPrefix& prefix, std::size_t count) {
  std::vector<DrawCmd> copies;
  copies.reserve(count);
  for (std::size_t k = 0; k < count; ++k) copies.push_back(*prefix.ordered[prefix.ground[k]]);
  return copies;
}

}  // namespace scorpius::render
