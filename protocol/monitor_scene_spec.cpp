#include "protocol/monitor_scene_spec.h"

namespace scorpius::protocol {
namespace {

// The Y-up -> Z-up rotation rcssserver3d writes for the field and sky meshes, and the goal
// mesh wrapper's rotation, exactly as the float values it prints (fixture message 0).
constexpr std::array<double, 12> kFieldRotation = {
    -1, -8.74228e-08, -3.82137e-15, 0, 0, -4.37114e-08, 1, 0, -8.74228e-08, 1, 4.37114e-08, -0.0};
constexpr std::array<double, 12> kGoalMeshRotation = {
    -4.37114e-08, 1, 4.37114e-08, 0, 0, -4.37114e-08, 1, 0, 1, 4.37114e-08, 1.91069e-15, 0};
constexpr std::array<double, 12> kRightGoalRotation = {
    -1, -8.74228e-08, -0.0, -0.0, 8.74228e-08, -1, 0, 0, 0, 0, 1, 0};
constexpr double kBallRestZ_m = 0.0402764;  // soft contact on the grass, fixture message 0

std::array<double, 16> slt(const std::array<double, 12>& rotation, double x, double y, double z) {
  std::array<double, 16> m{};
  for (std::size_t i = 0; i < 12; ++i) m[i] = rotation[i];
  m[12] = x;
  m[13] = y;
  m[14] = z;
  m[15] = 1;
  return m;
}
std::array<double, 16> at(double x, double y, double z) {
  return slt({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, x, y, z);
}

class Builder {
 public:
  explicit Builder(SceneSpec& s) : s_(s) {}
  // Opens a node; close() ends its subtree.
  std::uint32_t open(SceneNodeKind kind) {
    const auto i = static_cast<std::uint32_t>(s_.nodes.size());
    s_.nodes.emplace_back().kind = kind;
    stack_.push_back(i);
    return i;
  }
  std::uint32_t transform(const std::array<double, 16>& m) {
    const std::uint32_t i = open(SceneNodeKind::Transform);
    s_.nodes[i].slt = m;
    return i;
  }
  void close() {
    s_.nodes[stack_.back()].end = static_cast<std::uint32_t>(s_.nodes.size());
    stack_.pop_back();
  }
  void leaf(const std::array<double, 16>& m) {
    transform(m);
    close();
  }
  void mesh(SceneNodeKind kind, std::string mesh, std::array<double, 3> scale,
            std::string materials, bool transparent = false, bool visible = true) {
    SpecNode& n = s_.nodes[open(kind)];
    n.mesh = std::move(mesh);
    n.scale = scale;
    n.materials = std::move(materials);
    n.transparent = transparent;
    n.visible = visible;
    close();
  }
  void light(double x, double y, double ambient) {
    transform(at(x, y, 10));
    SpecNode& n = s_.nodes[open(SceneNodeKind::Light)];
    n.diffuse = {1, 1, 1, 1};
    n.ambient = {ambient, ambient, ambient, 1};
    n.specular = {0.1, 0.1, 0.1, 1};
    close();
    close();
  }

 private:
  SceneSpec& s_;
  std::vector<std::uint32_t> stack_;
};

void goal(Builder& b, const FieldGeometry& f, bool left) {
  const double x = f.halfLength() + f.goalDepth_m / 2.0;
  const double hw = f.goalWidth_m / 2.0, hd = f.goalDepth_m / 2.0, hh = f.goalHeight_m / 2.0;
  b.transform(left ? at(-x, 0, hh) : slt(kRightGoalRotation, x, 0, hh));
  b.transform(slt(kGoalMeshRotation, hd, 0, -hh));
  b.mesh(SceneNodeKind::StaticMesh,
         left ? "models/leftsoccergoal.obj" : "models/rightsoccergoal.obj", {2.18, 0.88, 0.68},
         left ? "naogoalnet yellow" : "naogoalnet sky-blue", true);
  b.close();
  // Collider frames of the goal (posts, back, bar) as the server lists them: 0.02 m walls.
  b.leaf(at(0, -(hw + 0.02), 0));
  b.leaf(at(0, hw + 0.02, 0));
  b.leaf(at(-(hd - 0.02), 0, 0));
  b.leaf(at(0, 0, hh + 0.02));
  b.leaf(at(hd, hw, hh));
  b.leaf(at(hd, -hw, hh));
  b.close();
}

}  // namespace

std::array<double, 16> toSlt(const Eigen::Isometry3d& pose) {
  std::array<double, 16> m{};
  Eigen::Map<Eigen::Matrix4d>(m.data()) = pose.matrix();
  return m;
}

SceneSpec makeFieldScene(const FieldGeometry& f) {
  SceneSpec s;
  Builder b(s);
  b.light(-10, 10, 0.8);
  b.light(10, -10, 0);
  b.transform(slt(kFieldRotation, 0, 0, 0));
  b.mesh(SceneNodeKind::StaticMesh, "models/naosoccerfield.obj", {2.5, 1, 2.5},
         "None_rcs-naofield.png");
  b.close();
  b.transform(slt(kFieldRotation, 0, 0, 0));
  b.mesh(SceneNodeKind::StaticMesh, "models/skybox.obj", {10, 10, 10},
         "Material_skyrender_0001.tif Material_skyrender_0002.tif Material_skyrender_0003.tif "
         "Material_skyrender_0004.tif Material_skyrender_0005.tif Material_skyrender_0006.tif");
  b.close();
  goal(b, f, true);
  goal(b, f, false);
  // Far walls (simspark-protocols.md section 7.1): fixed, not scaled with the field.
  const std::array<std::array<double, 5>, 4> walls = {
      {{-24.99, 0, 1, 51, 1}, {24.99, 0, 1, 51, 1}, {0, 25, 50.98, 1, 1}, {0, -25, 50.98, 1, 1}}};
  for (const auto& w : walls) {
    b.transform(at(w[0], w[1], 0));
    b.mesh(SceneNodeKind::SingleMaterialMesh, "StdUnitBox", {w[2], w[3], w[4]}, "matGrey");
    b.close();
  }
  for (double x : {-f.halfLength(), f.halfLength()}) {
    b.leaf(at(x, f.halfWidth(), 0));
    b.leaf(at(x, -f.halfWidth(), 0));
  }
  for (int i = 0; i < 21; ++i) b.leaf(at(0, 0, 0));  // field lines and markers: no meshes
  s.ballNode = b.transform(at(0, 0, kBallRestZ_m));
  b.mesh(SceneNodeKind::StaticMesh, "models/soccerball.obj", {0.042, 0.042, 0.042},
         "soccerball_rcs-soccerball.png");
  b.close();
  return s;
}

void appendSphereAgent(SceneSpec& s, PlayerId id, double radius_m) {
  Builder b(s);
  b.transform(at(0, 0, 0));  // the agent container (AgentAspect), identity
  s.sphereBodies.push_back(b.transform(at(0, 0, radius_m)));
  std::string materials = "default";
  if (id.side != Side::Unknown) {
    materials =
        "matNum" + std::to_string(id.unum) + (id.side == Side::Left ? " matLeft" : " matRight");
  }
  b.mesh(SceneNodeKind::StaticMesh, "StdUnitSphere", {radius_m, radius_m, radius_m}, materials);
  b.transform(at(0, 0, 0));
  b.mesh(SceneNodeKind::SingleMaterialMesh, "StdUnitCylinder 1 1", {0.2, 0.2, 0.02}, "matSelect",
         true, false);
  b.close();
  b.close();
  b.close();
}

}  // namespace scorpius::protocol
