#include "monitor/roboviz_emitter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "overlays/build_overlays.h"

namespace scorpius::cli {
namespace {

using V3 = Eigen::Vector3d;
using protocol::RvShape;
using protocol::RvShapeKind;

constexpr double kGroundZ_m = 0.01;            // section 5: above the field, no z-fighting
constexpr std::size_t kMaxPolygonPoints = 24;  // 8 + 18 * 24 + a set name stays under 512 B
constexpr int kDiscSegments = 16;
constexpr double kConeStep_rad = std::numbers::pi / 12;
constexpr std::size_t kMaxAnnotationChars = 40;

V3 lifted(const V3& p) {
  return {p.x(), p.y(), std::max(p.z(), kGroundZ_m)};
}

std::uint8_t channel(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

std::array<std::uint8_t, 4> bytesOf(const render::Rgba& c, bool withAlpha) {
  return {channel(c.r), channel(c.g), channel(c.b), withAlpha ? channel(c.a) : std::uint8_t{255}};
}

// A convex polygon with at most kMaxPolygonPoints vertices: evenly spaced ones of a longer
// outline keep it convex.
std::vector<V3> capped(const std::vector<V3>& points) {
  if (points.size() <= kMaxPolygonPoints) return points;
  std::vector<V3> out;
  for (std::size_t i = 0; i < kMaxPolygonPoints; ++i) {
    out.push_back(points[i * points.size() / kMaxPolygonPoints]);
  }
  return out;
}

struct ShapeSink {
  const std::string& set;
  const render::Rgba& rgba;
  std::vector<protocol::RoboVizCommand>& out;

  void line(const V3& a, const V3& b, float width) const {
    RvShape s{RvShapeKind::Line, {lifted(a), lifted(b)}, 0.0, width, bytesOf(rgba, false), {}, set};
    out.emplace_back(std::move(s));
  }
  void polygon(const std::vector<V3>& points) const {
    if (points.size() < 3) return;
    std::vector<V3> p = capped(points);
    for (V3& v : p) v = lifted(v);
    out.emplace_back(
        RvShape{RvShapeKind::Polygon, std::move(p), 0.0, 0.0, bytesOf(rgba, true), {}, set});
  }
  void circle(const V3& centre, double radius, float width) const {
    out.emplace_back(RvShape{RvShapeKind::Circle,
                             {{centre.x(), centre.y(), 0.0}},
                             radius,
                             width,
                             bytesOf(rgba, false),
                             {},
                             set});
  }
  void annotation(const V3& pos, const std::string& text) const {
    out.emplace_back(RvShape{RvShapeKind::Annotation,
                             {lifted(pos)},
                             0.0,
                             0.0,
                             bytesOf(rgba, false),
                             text.substr(0, kMaxAnnotationChars),
                             set});
  }
};

std::vector<V3> discOutline(const V3& c, double r) {
  std::vector<V3> p;
  for (int i = 0; i < kDiscSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kDiscSegments;
    p.push_back({c.x() + r * std::cos(a), c.y() + r * std::sin(a), c.z()});
  }
  return p;
}

// A circular sector as convex polygons (a sector wider than 180 degrees is not convex).
void coneShapes(const render::Cone& cone, const ShapeSink& sink) {
  const int pieces = cone.halfAngle_rad > std::numbers::pi / 2 ? 2 : 1;
  const double width = 2.0 * std::min(cone.halfAngle_rad, std::numbers::pi);
  for (int k = 0; k < pieces; ++k) {
    const double from = cone.direction_rad - cone.halfAngle_rad + k * width / pieces;
    const double span = width / pieces;
    const int steps = std::max(1, static_cast<int>(std::ceil(span / kConeStep_rad)));
    std::vector<V3> p{cone.apex};
    for (int i = 0; i <= steps; ++i) {
      const double a = from + span * i / steps;
      p.push_back(cone.apex + V3(std::cos(a), std::sin(a), 0.0) * cone.length);
    }
    sink.polygon(p);
  }
}

void convert(const render::Shape& shape, const ShapeSink& sink) {
  if (const auto* l = std::get_if<render::Line>(&shape)) {
    sink.line(l->a, l->b, l->width_px);
  } else if (const auto* pl = std::get_if<render::Polyline>(&shape)) {
    for (std::size_t i = 1; i < pl->points.size(); ++i) {
      sink.line(pl->points[i - 1], pl->points[i], pl->width_px);
    }
    if (pl->closed && pl->points.size() > 2) {
      sink.line(pl->points.back(), pl->points.front(), pl->width_px);
    }
  } else if (const auto* poly = std::get_if<render::ConvexPolyFilled>(&shape)) {
    sink.polygon(poly->points);
  } else if (const auto* d = std::get_if<render::Disc>(&shape)) {
    if (d->filled) {
      sink.polygon(discOutline(d->centre, d->radius));
    } else {
      sink.circle(d->centre, d->radius, d->width_px);
    }
  } else if (const auto* c = std::get_if<render::Cone>(&shape)) {
    coneShapes(*c, sink);
  } else if (const auto* t = std::get_if<render::Text>(&shape)) {
    sink.annotation(t->pos, t->text);
  }
}

std::string layerSetName(const std::string& prefix, std::uint16_t layer) {
  for (overlays::Layer l : overlays::kAllLayers) {
    if (static_cast<std::uint16_t>(l) == layer) {
      return prefix + std::string(overlays::layerName(l)) + ".";
    }
  }
  return prefix + "layer" + std::to_string(layer) + ".";
}

// The player's own view as a Frame: overlays draw relative to where it thinks it and the
// ball are, which is what its decisions were based on.
Frame beliefFrame(const DecisionTrace& trace) {
  Frame f;
  f.game.time_s = trace.time_s;
  f.ball = trace.ball;
  Player self;
  self.id = trace.player;
  self.kind = BodyKind::Sphere;
  self.pos_m = {trace.selfPos_m.x(), trace.selfPos_m.y(), 0.22};
  f.players.push_back(self);
  return f;
}

}  // namespace

std::string roboVizPlayerPrefix(PlayerId player) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%c.%02d.", player.side == Side::Right ? 'R' : 'L',
                static_cast<int>(player.unum));
  return buf;
}

std::vector<protocol::RoboVizCommand> roboVizShapesOf(const render::DrawList& list,
                                                      const std::string& prefix) {
  std::vector<protocol::RoboVizCommand> out;
  for (const render::DrawCmd& cmd : list.commands()) {
    if (cmd.space != render::Space::World) continue;
    const std::string set = layerSetName(prefix, cmd.layer);
    convert(cmd.shape, ShapeSink{set, cmd.rgba, out});
  }
  return out;
}

overlays::LayerSet roboVizLayers() {
  using overlays::Layer;
  return overlays::LayerSet::all()
      .without(Layer::RoboViz)
      .without(Layer::Focus)
      .without(Layer::Legend);
}

std::vector<protocol::RoboVizCommand> roboVizFrameOf(const DecisionTrace& trace,
                                                     overlays::LayerSet layers,
                                                     const overlays::Theme& theme) {
  overlays::OverlayOptions options;
  options.layers = layers;
  options.showLeft = trace.player.side == Side::Left;
  options.showRight = trace.player.side == Side::Right;
  options.players = {trace.player.unum};
  const Frame frame = beliefFrame(trace);
  const render::DrawList list =
      overlays::buildOverlays(frame, std::span(&trace, 1), {}, options, theme);
  const std::string prefix = roboVizPlayerPrefix(trace.player);
  std::vector<protocol::RoboVizCommand> out = roboVizShapesOf(list, prefix);
  const render::Rgba team =
      theme[trace.player.side == Side::Right ? overlays::ThemeColour::RightTeam
                                             : overlays::ThemeColour::LeftTeam];
  const auto rgba = bytesOf(team, false);
  out.emplace_back(protocol::RvAgentAnnotation{
      trace.player, {rgba[0], rgba[1], rgba[2]}, trace.action.substr(0, kMaxAnnotationChars)});
  out.emplace_back(protocol::RvSwap{prefix});
  return out;
}

Result<RoboVizEmitter> RoboVizEmitter::open(const Endpoint& to, RoboVizSendLimit limit,
                                            overlays::LayerSet layers, overlays::Theme theme) {
  if (Status s = checkUdpTarget(to); !s) return Error{"--roboviz " + s.error().message};
  auto socket = UdpSocket::bind("0.0.0.0", 0);
  if (!socket) return Error{"--roboviz " + to.str() + ": " + socket.error().message};
  return RoboVizEmitter(std::move(socket).value(), to, limit, layers, theme);
}

void RoboVizEmitter::note(const std::string& error) {
  if (firstError_.empty()) firstError_ = "roboviz to " + to_.str() + ": " + error;
}

void RoboVizEmitter::emit(std::span<const DecisionTrace> traces) {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  emit(traces, std::chrono::duration<double>(now).count());
}

void RoboVizEmitter::emit(std::span<const DecisionTrace> traces, double now_s) {
  for (const DecisionTrace& trace : traces) {
    if (trace.player.unum == 0 || trace.player.side == Side::Unknown) continue;
    const auto commands = roboVizFrameOf(trace, layers_, theme_);
    auto datagrams = protocol::encodeRoboVizDatagrams(commands);
    if (!datagrams) {
      ++counters_.unencodable;
      note(datagrams.error().message);
      continue;
    }
    if (!budget_.admit(datagrams->size(), now_s)) {
      ++counters_.overRateFrames;
      counters_.overRateDatagrams += datagrams->size();
      continue;
    }
    for (const auto& d : *datagrams) {
      if (Status s = socket_.sendTo(to_.host, to_.port, d); !s) {
        ++counters_.udp.failed;
        note(s.error().message);
        continue;
      }
      ++counters_.udp.datagrams;
      counters_.udp.bytes += d.size();
    }
    ++counters_.frames;
    counters_.shapes += commands.size() - 2;
  }
}

std::string roboVizSummary(const RoboVizEmitter& emitter) {
  const RoboVizEmitterCounters& c = emitter.counters();
  std::string out = "  roboviz to " + emitter.target().str() + ": " + std::to_string(c.frames) +
                    " player frames, " + std::to_string(c.shapes) + " shapes in " +
                    std::to_string(c.udp.datagrams) + " datagrams (" +
                    std::to_string(c.udp.failed + c.unencodable) + " dropped)";
  if (c.overRateFrames > 0) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", emitter.datagramsPerSecond());
    out += "; " + std::to_string(c.overRateFrames) + " frames (" +
           std::to_string(c.overRateDatagrams) + " datagrams) over the rate limit of " + rate +
           "/s (--roboviz-rate)";
  }
  out += "\n";
  if (!emitter.firstError().empty()) out += "    first drop: " + emitter.firstError() + "\n";
  return out;
}

}  // namespace scorpius::cli
