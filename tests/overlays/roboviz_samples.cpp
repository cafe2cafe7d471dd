#include "roboviz_samples.h"

#include <cstdlib>
#include <string>

#include "protocol/roboviz_wire.h"

namespace scorpius::overlays::testing {

Bytes hexBytes(const char* hex) {
  Bytes out;
  std::string s(hex);
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ' || s[i] == '\n') {
      ++i;
      continue;
    }
    out.push_back(static_cast<std::uint8_t>(std::stoi(s.substr(i, 2), nullptr, 16)));
    i += 2;
  }
  return out;
}

static Bytes ascii(const char* text) {
  return Bytes(text, text + std::char_traits<char>::length(text));
}

static Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Bytes referenceSwapL01() {
  return hexBytes("00 00 4C 2E 30 31 2E 00");
}

Bytes referenceLine() {
  return hexBytes(
      "01 01 30 2E 30 30 30 30 30 2E 30 30 30 30 30 2E 30 30 30 30 31 2E 30 30 30 30 32 2E 30 30 "
      "30 30 30 2E 35 30 30 30 33 2E 30 30 30 30 FF 00 00 4C 2E 30 31 2E 70 61 73 73 00");
}

Bytes referenceCircle() {
  return concat({hexBytes("01 00"), ascii("-3.5001.25002.00002.0000"), hexBytes("FF FF 00"),
                 ascii("L.01.zone"), Bytes{0}});
}

Bytes referenceTriangle() {
  return concat({hexBytes("01 04 03 00 80 FF 40"),
                 ascii("0.00000.00000.01005.00001.00000.01005.0000-1.0000.0100"),
                 ascii("L.01.cone"), Bytes{0}});
}

Bytes referenceAnnotation() {
  return concat({hexBytes("02 00"), ascii("1.00002.00000.5000"), hexBytes("FF FF FF"),
                 hexBytes("44 61 6E 67 65 72 00"), hexBytes("4C 2E 30 31 2E 74 78 74 00")});
}

Bytes referenceAgentAnnotation() {
  return hexBytes("02 01 05 00 FF 00 70 61 73 73 2D 3E 39 00");
}

std::vector<Bytes> everyShapeDatagrams() {
  using namespace scorpius::protocol;
  using V = Eigen::Vector3d;
  std::vector<RoboVizCommand> c;
  auto shape = [&](RvShapeKind k, std::vector<V> pts, double size, double thick,
                   std::array<std::uint8_t, 4> rgba, const char* set, const char* text = "") {
    c.push_back(RvShape{k, std::move(pts), size, thick, rgba, text, set});
  };
  // Agent L.07: a zone circle, a pass line, a triangle cone, points along a path, text.
  shape(RvShapeKind::Circle, {V(-3.5, 1.25, 0)}, 2.0, 2.0, {255, 255, 0, 255}, "L.07.zone.");
  shape(RvShapeKind::Line, {V(5.5, -2.5, 0), V(10, -1, 0)}, 0, 3.0, {255, 0, 0, 255}, "L.07.pass.");
  shape(RvShapeKind::Polygon, {V(5.5, -2.5, 0.01), V(10, -0.5, 0.01), V(10, -3.5, 0.01)}, 0, 0,
        {0, 128, 255, 96}, "L.07.cone.");
  for (int k = 0; k < 6; ++k) {
    shape(RvShapeKind::Point, {V(-8 + k, -7.5, 0.05)}, 6, 0, {255, 255, 255, 255}, "L.07.path.");
  }
  shape(RvShapeKind::Annotation, {V(-3.5, 3.6, 0.5)}, 0, 0, {255, 255, 255, 255}, "L.07.txt.",
        "Danger");
  // Agent L.10: a sphere, a square polygon and lines of an arrow (FCP's three lines).
  shape(RvShapeKind::Sphere, {V(-10, 5, 0.3)}, 0.3, 0, {255, 128, 0, 255}, "L.10.ball.");
  shape(RvShapeKind::Polygon,
        {V(-13, -4, 0.01), V(-10, -4, 0.01), V(-10, -1, 0.01), V(-13, -1, 0.01)}, 0, 0,
        {255, 0, 255, 90}, "L.10.area.");
  shape(RvShapeKind::Line, {V(-12, 7, 0), V(-8, 7, 0)}, 0, 2.0, {0, 255, 0, 255}, "L.10.arrow.");
  shape(RvShapeKind::Line, {V(-8, 7, 0), V(-8.6, 7.4, 0)}, 0, 2.0, {0, 255, 0, 255}, "L.10.arrow.");
  shape(RvShapeKind::Line, {V(-8, 7, 0), V(-8.6, 6.6, 0)}, 0, 2.0, {0, 255, 0, 255}, "L.10.arrow.");
  c.push_back(RvAgentAnnotation{{Side::Left, 6}, {0, 255, 0}, "pass->9"});
  c.push_back(RvAgentAnnotation{{Side::Right, 2}, {255, 128, 0}, "hi"});
  c.push_back(RvSwap{"L.07."});
  c.push_back(RvSwap{"L.10."});
  auto datagrams = encodeRoboVizDatagrams(c);
  return datagrams ? *datagrams : std::vector<Bytes>{};
}

}  // namespace scorpius::overlays::testing
