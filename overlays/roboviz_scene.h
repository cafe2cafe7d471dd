#pragma once
// RoboVizScene: the RoboViz drawings visible at one instant (the front buffers of every set and
// the agent annotations), as plain data that overlays draws. protocol/roboviz_scene.h keeps
// the double-buffered state; monitor/roboviz_receiver copies it into this at each frame
// (roboviz-drawing-protocol.md section 7, receiver rule 5). overlays/ may not include protocol/,
// hence this separate, minimal type.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccer/side.h"

namespace scorpius::overlays {

enum class RoboVizShapeKind : std::uint8_t { Circle, Line, Point, Sphere, Polygon, Annotation };

// Field use as in protocol::RvShape: Circle points[0], size = radius m, thickness px; Line
// points[0..1], thickness px; Point points[0], size px; Sphere points[0], size = radius m;
// Polygon points (convex) with alpha; Annotation points[0] and text.
struct RoboVizShape {
  RoboVizShapeKind kind = RoboVizShapeKind::Line;
  std::vector<Eigen::Vector3d> points;  // SimSpark field coordinates, metres
  double size = 0.0;
  double thickness = 0.0;
  std::array<std::uint8_t, 4> rgba{255, 255, 255, 255};
  std::string text;
  std::string set;
};

struct RoboVizAgentText {
  PlayerId agent;
  std::array<std::uint8_t, 3> rgb{255, 255, 255};
  std::string text;
};

struct RoboVizScene {
  std::vector<RoboVizShape> shapes;
  std::vector<RoboVizAgentText> agentTexts;
};

}  // namespace scorpius::overlays
