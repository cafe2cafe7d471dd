#pragma once
// DrawList: the renderer's input language for overlays, in the manner of ImGui's ImDrawList but
// keeping primitives (a cone stays a cone) so lists can be filtered, dumped and tested as data.
// Plain data: no GL here. render/ tessellates and draws any DrawList.

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace scorpius::render {

// Straight (not premultiplied) colour, each channel 0..1.
struct Rgba {
  float r = 1.0f;
  float g = 1.0f;
  float b = 1.0f;
  float a = 1.0f;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

// World: metres in the field frame (z up; 2-D points lie on the ground, z = 0).
// Screen: pixels from the top-left corner of the image (z ignored).
enum class Space : std::uint8_t { World, Screen };

// Which point of the text's box sits at the anchor position.
enum class TextAnchor : std::uint8_t {
  TopLeft,
  Top,
  TopRight,
  Left,
  Centre,
  Right,
  BottomLeft,
  Bottom,
  BottomRight,
};

// Who produced a command, so tests and filters can ask "which cone is player 7's?".
struct Source {
  int playerUnum = 0;  // 0: not tied to a player
  int side = 0;        // 0 unknown, 1 left, 2 right (the values of soccer::Side)
  std::string check;   // the decision check or feature that emitted it
};

struct Line {
  Eigen::Vector3d a, b;
  float width_px = 1.0f;
};
struct Polyline {
  std::vector<Eigen::Vector3d> points;
  float width_px = 1.0f;
  bool closed = false;
};
struct ConvexPolyFilled {
  std::vector<Eigen::Vector3d> points;  // convex, either winding
};
struct Disc {
  Eigen::Vector3d centre;
  double radius = 0.0;  // metres (World) or pixels (Screen)
  bool filled = true;
  float width_px = 1.0f;  // outline width when not filled
};
// A flat circular sector on the ground plane of the apex (World) or of the screen.
struct Cone {
  Eigen::Vector3d apex;
  double direction_rad = 0.0;  // 0 = +x; World turns counter-clockwise, Screen (y down) clockwise
  double halfAngle_rad = 0.0;
  double length = 0.0;  // metres (World) or pixels (Screen)
};
struct Text {
  Eigen::Vector3d pos;  // World text is drawn upright at the projected point
  std::string text;
  float size_px = 14.0f;
  TextAnchor anchor = TextAnchor::TopLeft;
  bool bold = false;
};

using Shape = std::variant<Line, Polyline, ConvexPolyFilled, Disc, Cone, Text>;

struct DrawCmd {
  std::uint16_t layer = 0;  // drawn in ascending layer order, then in insertion order
  Space space = Space::World;
  Rgba rgba;
  Shape shape;
  Source source;
};

// Builder with ImGui-like verbs. Layer, space and source are current state (like ImGui's
// ChannelsSetCurrent) applied to every command added after they are set.
class DrawList {
 public:
  void setLayer(std::uint16_t layer) { layer_ = layer; }
  void setSpace(Space space) { space_ = space; }
  void setSource(Source source) { source_ = std::move(source); }

  void addLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgba rgba,
               float width_px = 1.0f) {
    push(rgba, Line{a, b, width_px});
  }
  void addPolyline(std::vector<Eigen::Vector3d> points, Rgba rgba, float width_px = 1.0f,
                   bool closed = false) {
    push(rgba, Polyline{std::move(points), width_px, closed});
  }
  void addConvexPolyFilled(std::vector<Eigen::Vector3d> points, Rgba rgba) {
    push(rgba, ConvexPolyFilled{std::move(points)});
  }
  void addDisc(const Eigen::Vector3d& centre, double radius, Rgba rgba, bool filled = true,
               float width_px = 1.0f) {
    push(rgba, Disc{centre, radius, filled, width_px});
  }
  void addCone(const Eigen::Vector3d& apex, double direction_rad, double halfAngle_rad,
               double length, Rgba rgba) {
    push(rgba, Cone{apex, direction_rad, halfAngle_rad, length});
  }
  void addText(const Eigen::Vector3d& pos, std::string text, Rgba rgba, float size_px = 14.0f,
               TextAnchor anchor = TextAnchor::TopLeft, bool bold = false) {
    push(rgba, Text{pos, std::move(text), size_px, anchor, bold});
  }

  void append(const DrawList& other) {
    commands_.insert(commands_.end(), other.commands_.begin(), other.commands_.end());
  }
  void clear() { commands_.clear(); }

  [[nodiscard]] const std::vector<DrawCmd>& commands() const { return commands_; }
  [[nodiscard]] std::size_t size() const { return commands_.size(); }
  [[nodiscard]] bool empty() const { return commands_.empty(); }

 private:
  void push(Rgba rgba, Shape shape) {
    commands_.push_back(DrawCmd{layer_, space_, rgba, std::move(shape), source_});
  }

  std::vector<DrawCmd> commands_;
  std::uint16_t layer_ = 0;
  Space space_ = Space::World;
  Source source_;
};

}  // namespace scorpius::render
