#include "render/scene_instances.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include <Eigen/Geometry>

#include "render/palette.h"

namespace scorpius::render {
namespace {

constexpr float kPostRadius_m = 0.05f;  // goal posts and crossbar, 0.1 m thick
constexpr float kBackBarRadius_m = 0.02f;

Eigen::Matrix4f translateScale(const Eigen::Vector3f& t, const Eigen::Vector3f& s) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = s.asDiagonal();
  m.block<3, 1>(0, 3) = t;
  return m;
}

// A unit cylinder (axis z, length 1) stretched from a to b with radius r.
Eigen::Matrix4f rod(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r) {
  const Eigen::Vector3f axis = b - a;
  const Eigen::Quaternionf q = Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitZ(), axis);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = q.toRotationMatrix() * Eigen::Vector3f(r, r, axis.norm()).asDiagonal();
  m.block<3, 1>(0, 3) = (a + b) / 2.0f;
  return m;
}

// "StdCapsule 0.015 0.08" / "StdUnitCylinder 1 1": radius and length from the wire's load
// arguments, which the sSc scale then multiplies. Without arguments a capsule is the Nao's
// neck (StdCapsule 0.015 0.08 in rcssserver3d's nao_hetero.rsg, the only capsule the server
// sends) and a cylinder is the unit one.
Eigen::Vector3f cylinderDimensions(std::string_view mesh) {
  float values[2] = {1.0f, 1.0f};
  const std::size_t space = mesh.find(' ');
  if (space == std::string_view::npos) {
    return mesh.starts_with("StdCapsule") ? Eigen::Vector3f(0.015f, 0.015f, 0.08f)
                                          : Eigen::Vector3f(1.0f, 1.0f, 1.0f);
  }
  const char* p = mesh.data() + space;
  const char* end = mesh.data() + mesh.size();
  for (float& value : values) {
    while (p < end && *p == ' ') ++p;
    float parsed = 0.0f;
    const auto [next, ec] = std::from_chars(p, end, parsed);
    if (ec != std::errc() || parsed <= 0.0f) break;
    value = parsed;
    p = next;
  }
  return {values[0], values[0], values[1]};
}

struct PartLook {
  Model model;
  Rgba colour;
};

PartLook lookOf(const BodyPart& part, const Rgba& team) {
  switch (part.shape) {
    case PartShape::NaoTorso:
      return {Model::NaoTorso, team};
    case PartShape::NaoHead:
      return {Model::NaoHead, palette::kRobotWhite};
    case PartShape::NaoUpperArm:
      return {Model::NaoUpperArm, team};
    case PartShape::NaoLowerArm:
      return {Model::NaoLowerArm, palette::kRobotWhite};
    case PartShape::NaoThigh:
      return {Model::NaoThigh, team};
    case PartShape::NaoShank:
      return {Model::NaoShank, palette::kRobotWhite};
    case PartShape::NaoFoot:
      return {Model::NaoFoot, palette::kRobotDark};
    case PartShape::Box:
      return {Model::UnitBox, palette::kRobotWhite};
    case PartShape::Sphere:
      return {Model::UnitSphere, palette::kJoint};
    case PartShape::Cylinder:
      return {Model::UnitCylinder, palette::kRobotDark};
    case PartShape::Other:
      break;
  }
  return {Model::UnitBox, palette::kRobotDark};
}

void appendNao(const Player& player, std::vector<MeshInstance>& out) {
  const Rgba team = palette::teamColour(player.id.side);
  if (player.parts.empty()) {  // a source without body parts: a torso-sized box at the torso
    out.push_back({Model::UnitBox,
                   translateScale(player.pos_m.cast<float>(), Eigen::Vector3f(0.14f, 0.14f, 0.3f)),
                   team});
    return;
  }
  for (const BodyPart& part : player.parts) {
    const PartLook look = lookOf(part, team);
    Eigen::Vector3f scale = part.scale.cast<float>();
    if (part.shape == PartShape::Cylinder)
      scale = scale.cwiseProduct(cylinderDimensions(part.mesh));
    if (part.shape == PartShape::Other) scale = Eigen::Vector3f::Constant(0.04f);  // a marker box
    Eigen::Matrix4f world = part.world.matrix().cast<float>();
    world.block<3, 3>(0, 0) *= scale.asDiagonal();
    out.push_back({look.model, world, look.colour});
  }
}

void appendSphereAgent(const Player& player, std::vector<MeshInstance>& out) {
  const auto r = static_cast<float>(player.radius_m);
  const Eigen::Vector3f centre = player.pos_m.cast<float>();
  out.push_back({Model::UnitSphere, translateScale(centre, Eigen::Vector3f::Constant(r)),
                 palette::teamColour(player.id.side)});
  // A dark "nose" on the equator shows the heading.
  const auto h = static_cast<float>(player.heading_rad);
  const Eigen::Vector3f nose =
      centre + Eigen::Vector3f(std::cos(h), std::sin(h), 0.0f) * (r * 0.9f);
  out.push_back({Model::Ball, translateScale(nose, Eigen::Vector3f::Constant(r * 0.28f)),
                 palette::kRobotDark});  // the ball's coarser sphere: a quarter of the triangles
}

}  // namespace

void appendGoalFrames(const FieldGeometry& field, std::vector<MeshInstance>& out) {
  const auto hl = static_cast<float>(field.halfLength());
  const auto gw = static_cast<float>(field.goalWidth_m) / 2,
             gd = static_cast<float>(field.goalDepth_m);
  const auto gh = static_cast<float>(field.goalHeight_m);
  using V = Eigen::Vector3f;
  for (const float side : {-1.0f, 1.0f}) {
    const float front = side * hl, back = side * (hl + gd);
    const auto add = [&](const V& a, const V& b, float r) {
      out.push_back({Model::UnitCylinder, rod(a, b, r), palette::kGoalFrame});
    };
    add(V(front, -gw, 0), V(front, -gw, gh + kPostRadius_m), kPostRadius_m);
    add(V(front, gw, 0), V(front, gw, gh + kPostRadius_m), kPostRadius_m);
    add(V(front, -gw - kPostRadius_m, gh), V(front, gw + kPostRadius_m, gh), kPostRadius_m);
    add(V(back, -gw, 0), V(back, -gw, gh), kBackBarRadius_m);
    add(V(back, gw, 0), V(back, gw, gh), kBackBarRadius_m);
    add(V(back, -gw, gh), V(back, gw, gh), kBackBarRadius_m);
    add(V(front, -gw, gh), V(back, -gw, gh), kBackBarRadius_m);
    add(V(front, gw, gh), V(back, gw, gh), kBackBarRadius_m);
  }
}

void appendBall(const Frame& frame, const CameraView& camera, std::vector<MeshInstance>& out) {
  const Eigen::Vector3f centre = frame.ball.pos_m.cast<float>();
  const float distance = camera.orthographic ? 1.0f : std::max((centre - camera.eye).norm(), 0.1f);
  const float pxPerMetre = camera.pixelsPerMetreAtUnitDistance / distance;
  const auto trueRadius = static_cast<float>(frame.field.ballRadius_m);
  const float radius = std::max(trueRadius, kMinBallRadius_px / pxPerMetre);
  // An enlarged ball keeps resting on the grass instead of sinking into it.
  const Eigen::Vector3f drawn = centre + Eigen::Vector3f(0, 0, radius - trueRadius);
  out.push_back(
      {Model::Ball, translateScale(drawn, Eigen::Vector3f::Constant(radius)), palette::kBall});
}

void appendPlayers(const Frame& frame, std::vector<MeshInstance>& out) {
  for (const Player& player : frame.players) {
    if (player.kind == BodyKind::Sphere) {
      appendSphereAgent(player, out);
    } else {
      appendNao(player, out);
    }
  }
}

}  // namespace scorpius::render
