#pragma once
// Frame: one moment of a match as every source (live server, embedded match, log) delivers it.
// Plain data; serialisation lives in protocol/.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "soccer/field_geometry.h"
#include "soccer/game_state.h"
#include "soccer/side.h"

namespace scorpius {

struct BallState {
  Eigen::Vector3d pos_m{0.0, 0.0, 0.042};  // field frame, origin at the centre spot, z up
  Eigen::Vector3d vel_mps = Eigen::Vector3d::Zero();  // zero when the source does not know it
};

// What a body part's mesh is, as far as the renderer needs to know.
enum class PartShape : std::uint8_t {
  Box,       // StdUnitBox, scaled
  Sphere,    // StdUnitSphere, scaled
  Cylinder,  // StdUnitCylinder / StdCapsule, scaled
  NaoTorso,
  NaoHead,
  NaoUpperArm,
  NaoLowerArm,
  NaoThigh,
  NaoShank,
  NaoFoot,
  Other,  // a mesh the renderer has no model for: drawn as a small box
};

struct BodyPart {
  PartShape shape = PartShape::Other;
  std::string mesh;  // as loaded on the wire, e.g. "models/rthigh.obj"
  Eigen::Isometry3d world = Eigen::Isometry3d::Identity();  // world pose of the mesh, metres
  Eigen::Vector3d scale{1.0, 1.0, 1.0};                     // the mesh's sSc
};

enum class BodyKind : std::uint8_t { Nao, Sphere };

struct Player {
  PlayerId id;  // side Unknown / unum 0 until the server assigns them
  BodyKind kind = BodyKind::Nao;
  int robotType = 0;                                // Nao heterogeneous type 0..4 (matType<t>)
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();  // torso (Nao) or sphere centre, world
  double heading_rad = 0.0;                         // facing direction in the field plane, 0 = +x
  double radius_m = 0.22;                           // sphere agents only
  std::vector<BodyPart> parts;  // world poses of every drawn part (empty for spheres)
};

struct Frame {
  std::uint64_t index = 0;  // message or cycle number within its source
  GameState game;
  FieldGeometry field;
  BallState ball;
  std::vector<Player> players;
};

}  // namespace scorpius
