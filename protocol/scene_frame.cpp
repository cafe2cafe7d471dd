#include "protocol/scene_frame.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace scorpius::protocol {
namespace {

constexpr std::string_view kBallMesh = "models/soccerball.obj";
constexpr std::string_view kNaoTorsoPrefix = "models/naobody";
constexpr std::string_view kSphereMesh = "StdUnitSphere";

bool isMesh(const SceneNode& n) {
  return n.kind == SceneNodeKind::StaticMesh || n.kind == SceneNodeKind::SingleMaterialMesh;
}

// Digits after a prefix ("matNum7" -> 7); -1 for the bare name the server uses before init.
int numberAfter(std::string_view name, std::string_view prefix) {
  int v = -1;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  if (first >= last) return -1;
  auto [ptr, ec] = std::from_chars(first, last, v);
  return (ec == std::errc() && ptr == last) ? v : -1;
}

// The first mesh in node `first`'s subtree, or kNoParent.
std::uint32_t firstMeshIn(const std::vector<SceneNode>& nodes, std::uint32_t first) {
  for (std::uint32_t j = first; j < nodes[first].end; ++j) {
    if (isMesh(nodes[j])) return j;
  }
  return kNoParent;
}

template <typename T>
T& slot(std::vector<T>& v, std::size_t i) {
  if (i == v.size()) v.emplace_back();
  return v[i];
}

void readIdentity(const SceneGraph& g, const SceneNode& mesh, PlayerId& id, int& robotType) {
  for (std::uint32_t m = 0; m < mesh.materialCount; ++m) {
    const std::string_view name = g.material(mesh, m);
    if (name == "matLeft") {
      id.side = Side::Left;
    } else if (name == "matRight") {
      id.side = Side::Right;
    } else if (name.starts_with("matNum")) {
      const int n = numberAfter(name, "matNum");
      id.unum = static_cast<std::uint8_t>(n > 0 && n < 256 ? n : 0);
    } else if (name.starts_with("matType")) {
      const int t = numberAfter(name, "matType");
      if (t >= 0) robotType = t;
    }
  }
}

}  // namespace

PartShape partShapeFromMesh(std::string_view mesh) {
  if (mesh == "StdUnitBox") return PartShape::Box;
  if (mesh == "StdUnitSphere") return PartShape::Sphere;
  if (mesh == "StdUnitCylinder" || mesh == "StdCapsule") return PartShape::Cylinder;
  if (!mesh.starts_with("models/")) return PartShape::Other;
  mesh.remove_prefix(7);
  if (mesh.starts_with("naobody")) return PartShape::NaoTorso;
  if (mesh.starts_with("naohead")) return PartShape::NaoHead;
  if (mesh.size() > 1 && (mesh[0] == 'l' || mesh[0] == 'r')) mesh.remove_prefix(1);
  if (mesh.starts_with("upperarm")) return PartShape::NaoUpperArm;
  if (mesh.starts_with("lowerarm")) return PartShape::NaoLowerArm;
  if (mesh.starts_with("thigh")) return PartShape::NaoThigh;
  if (mesh.starts_with("shank")) return PartShape::NaoShank;
  if (mesh.starts_with("foot")) return PartShape::NaoFoot;
  return PartShape::Other;
}

void SceneObjects::classify(const SceneGraph& scene) {
  const auto& nodes = scene.nodes();
  ball_ = kNoParent;
  bodies_.clear();
  for (std::uint32_t i = 0; i < nodes.size(); i = nodes[i].end) {
    const SceneNode& top = nodes[i];
    if (top.kind != SceneNodeKind::Transform || top.childCount == 0) continue;
    const std::uint32_t first = i + 1;
    if (isMesh(nodes[first])) {
      if (scene.text(nodes[first].mesh) == kBallMesh) ball_ = i;
      continue;
    }
    if (nodes[first].kind != SceneNodeKind::Transform) continue;
    const std::uint32_t meshIndex = firstMeshIn(nodes, first);
    if (meshIndex == kNoParent) continue;
    const SceneNode& mesh = nodes[meshIndex];
    const std::string_view meshName = scene.text(mesh.mesh);
    const bool nao = meshName.starts_with(kNaoTorsoPrefix);
    if (!nao && meshName != kSphereMesh) continue;
    Body& b = bodies_.emplace_back();
    b.torso = first;
    b.kind = nao ? BodyKind::Nao : BodyKind::Sphere;
    if (nao) {
      b.robotType =
          std::max(0, numberAfter(meshName.substr(0, meshName.find('.')), kNaoTorsoPrefix));
      for (std::uint32_t j = i + 1; j < top.end; ++j) {
        if (isMesh(nodes[j])) b.parts.push_back({j, partShapeFromMesh(scene.text(nodes[j].mesh))});
      }
    } else {
      b.radius_m = mesh.scale[0];
    }
    readIdentity(scene, mesh, b.id, b.robotType);
  }
  generation_ = scene.generation();
}

std::size_t SceneObjects::bodyCount(const SceneGraph& scene) {
  if (scene.generation() != generation_) classify(scene);
  return bodies_.size();
}

void SceneObjects::extract(SceneGraph& scene, Frame& frame) {
  if (scene.generation() != generation_) classify(scene);
  const std::vector<Eigen::Isometry3d>& world = scene.worldPoses();
  const auto& nodes = scene.nodes();
  frame.ball = BallState{};
  if (ball_ != kNoParent) frame.ball.pos_m = world[ball_].translation();
  frame.players.resize(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const Body& b = bodies_[k];
    Player& p = frame.players[k];
    const Eigen::Isometry3d& torso = world[b.torso];
    const auto& m = torso.matrix();
    p.id = b.id;
    p.kind = b.kind;
    p.robotType = b.robotType;
    p.radius_m = b.radius_m;
    p.pos_m = torso.translation();
    // A Nao faces its torso's local +y (column 1); a sphere's forward is its local +x.
    p.heading_rad =
        b.kind == BodyKind::Nao ? std::atan2(m(1, 1), m(0, 1)) : std::atan2(m(1, 0), m(0, 0));
    std::size_t count = 0;
    for (const PartRef& ref : b.parts) {
      const SceneNode& n = nodes[ref.mesh];
      if (!n.visible) continue;  // the hidden selection marker is not drawn
      BodyPart& part = slot(p.parts, count++);
      part.shape = ref.shape;
      part.mesh.assign(scene.text(n.mesh));
      part.world = world[ref.mesh];
      part.scale = Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]);
    }
    p.parts.resize(count);
  }
}

}  // namespace scorpius::protocol
