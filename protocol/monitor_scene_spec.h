#pragma once
// The node tree our embedded server shows to monitors, shaped like rcssserver3d 0.7.3's
// (simspark-protocols.md section 3.7): two lights, the field and sky meshes, two goals, four
// far walls, 25 empty markers, the ball, then one container per sphere agent. The encoder
// writes RSG/RDS messages from it.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "protocol/scene_graph.h"
#include "soccer/field_geometry.h"
#include "soccer/side.h"

namespace scorpius::protocol {

struct SpecNode {
  SceneNodeKind kind = SceneNodeKind::Transform;
  std::uint32_t end = 0;  // index one past the subtree
  std::array<double, 16> slt{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // column-major
  std::string mesh;       // with its parameters, as after "load": "StdUnitCylinder 1 1"
  std::string materials;  // space separated; SMN: the one sMat material
  std::array<double, 3> scale{1, 1, 1};
  bool visible = true;
  bool transparent = false;
  std::array<double, 4> diffuse{}, ambient{}, specular{};
};

// Nodes in depth-first order; top-level nodes are those reached by following `end`.
struct SceneSpec {
  std::vector<SpecNode> nodes;
  std::uint32_t ballNode = 0;               // the ball's TRF
  std::vector<std::uint32_t> sphereBodies;  // each sphere's body TRF, in agent order
};

std::array<double, 16> toSlt(const Eigen::Isometry3d& pose);

// The empty field for `field` (36 top-level nodes, the ball last), ball at its resting height.
SceneSpec makeFieldScene(const FieldGeometry& field);
// Appends a sphere agent container: body TRF with a StdUnitSphere of `radius_m` and, as the
// server's bodies have, a hidden selection marker. Materials carry matNum<unum> and
// matLeft|matRight once the agent has a side; before that the server's "default".
void appendSphereAgent(SceneSpec& scene, PlayerId id, double radius_m);

}  // namespace scorpius::protocol
