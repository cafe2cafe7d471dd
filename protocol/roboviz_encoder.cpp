// The inverse of decodeRoboVizDatagram: the byte layouts of roboviz-drawing-protocol.md section 4.

#include <string>

#include "protocol/roboviz_wire.h"

namespace scorpius::protocol {
namespace {

class RvWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void f6(double v) {
    for (const char c : formatRoboVizFloat(v)) bytes_.push_back(static_cast<std::uint8_t>(c));
  }
  void xyz(const Eigen::Vector3d& p) {
    f6(p.x());
    f6(p.y());
    f6(p.z());
  }
  void rgb(const std::array<std::uint8_t, 4>& c) {
    u8(c[0]);
    u8(c[1]);
    u8(c[2]);
  }
  Status str(const std::string& s, const char* what) {
    if (s.find('\0') != std::string::npos) {
      return Error{std::string("roboviz encoder: ") + what + " contains a 0x00 byte"};
    }
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
    return Ok{};
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

Status needPoints(const RvShape& s, std::size_t n) {
  if (s.points.size() >= n) return Ok{};
  return Error{"roboviz encoder: shape in set '" + s.set + "' needs " + std::to_string(n) +
               " point(s), has " + std::to_string(s.points.size())};
}

Status writeShape(RvWriter& w, const RvShape& s) {
  w.u8(s.kind == RvShapeKind::Annotation ? 2 : 1);
  switch (s.kind) {
    case RvShapeKind::Circle:
      if (auto st = needPoints(s, 1); !st) return st;
      w.u8(0);
      w.f6(s.points[0].x());
      w.f6(s.points[0].y());
      w.f6(s.size);
      w.f6(s.thickness);
      break;
    case RvShapeKind::Line:
      if (auto st = needPoints(s, 2); !st) return st;
      w.u8(1);
      w.xyz(s.points[0]);
      w.xyz(s.points[1]);
      w.f6(s.thickness);
      break;
    case RvShapeKind::Point:
    case RvShapeKind::Sphere:
      if (auto st = needPoints(s, 1); !st) return st;
      w.u8(s.kind == RvShapeKind::Point ? 2 : 3);
      w.xyz(s.points[0]);
      w.f6(s.size);
      break;
    case RvShapeKind::Polygon:
      if (s.points.size() > 255) {
        return Error{"roboviz encoder: polygon in set '" + s.set + "' has " +
                     std::to_string(s.points.size()) + " vertices (at most 255)"};
      }
      w.u8(4);
      w.u8(static_cast<std::uint8_t>(s.points.size()));
      for (const std::uint8_t c : s.rgba) w.u8(c);
      for (const auto& p : s.points) w.xyz(p);
      return w.str(s.set, "set name");
    case RvShapeKind::Annotation:
      if (auto st = needPoints(s, 1); !st) return st;
      w.u8(0);
      w.xyz(s.points[0]);
      w.rgb(s.rgba);
      if (auto st = w.str(s.text, "annotation text"); !st) return st;
      return w.str(s.set, "set name");
  }
  w.rgb(s.rgba);
  return w.str(s.set, "set name");
}

struct CommandWriter {
  RvWriter& w;
  Status operator()(const RvShape& s) const { return writeShape(w, s); }
  Status operator()(const RvSwap& s) const {
    w.u8(0);
    w.u8(0);
    return w.str(s.prefix, "swap prefix");
  }
  Status operator()(const RvAgentAnnotation& a) const {
    w.u8(2);
    w.u8(1);
    w.u8(encodeRoboVizAgent(a.agent));
    w.rgb({a.rgb[0], a.rgb[1], a.rgb[2], 255});
    return w.str(a.text, "agent annotation text");
  }
  Status operator()(const RvAgentAnnotationClear& c) const {
    w.u8(2);
    w.u8(2);
    w.u8(encodeRoboVizAgent(c.agent));
    return Ok{};
  }
  Status operator()(const RvSelectAgent& s) const {
    w.u8(3);
    w.u8(0);
    w.u8(encodeRoboVizAgent(s.agent));
    return Ok{};
  }
};

}  // namespace

Result<std::vector<std::uint8_t>> encodeRoboVizCommand(const RoboVizCommand& command) {
  RvWriter w;
  if (auto st = std::visit(CommandWriter{w}, command); !st) return st.error();
  return w.take();
}

Result<std::vector<std::vector<std::uint8_t>>> encodeRoboVizDatagrams(
    std::span<const RoboVizCommand> commands, std::size_t limit) {
  std::vector<std::vector<std::uint8_t>> datagrams;
  std::vector<std::uint8_t> current;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    auto bytes = encodeRoboVizCommand(commands[i]);
    if (!bytes) return bytes.error();
    if (bytes->size() > limit) {
      return Error{"roboviz encoder: command " + std::to_string(i) + " is " +
                   std::to_string(bytes->size()) + " bytes, over the " + std::to_string(limit) +
                   "-byte datagram limit"};
    }
    if (current.size() + bytes->size() > limit)
      datagrams.push_back(std::move(current)), current = {};
    current.insert(current.end(), bytes->begin(), bytes->end());
  }
  if (!current.empty()) datagrams.push_back(std::move(current));
  return datagrams;
}

}  // namespace scorpius::protocol
