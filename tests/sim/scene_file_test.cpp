// The sphere-agent scene for a stock rcssserver3d (assets/scenes/sphere-agent.rsg), read with the
// project's own S-expression reader: every effector and perceptor the embedded server offers has
// its node, and the values agree with the profile that describes a stock 0.7.3 running it
// (assets/profiles/rcssserver3d-0.7.3-sphere.json) and with the measured body
// (simspark-protocols.md sections 5.3, 5.5.1; fixtures README section 5).

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "protocol/agent_effectors.h"
#include "protocol/sexpr.h"
#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// RSG is Lisp-like: ';' starts a comment to the end of the line. Comments are blanked with
// spaces so byte offsets in errors still point into the file.
std::string withoutComments(std::string text) {
  bool comment = false;
  for (char& c : text) {
    if (c == '\n') comment = false;
    if (c == ';') comment = true;
    if (comment) c = ' ';
  }
  return text;
}

// The nodes of the scene: class name -> its method calls, with $variables resolved.
struct Scene {
  std::map<std::string, std::string> defs;
  std::map<std::string, std::vector<protocol::SExpr>> nodes;  // by class
  std::map<std::string, std::string> parentOf;                // class -> enclosing nd class
  std::map<std::string, std::string> nameOf;                  // class -> its setName

  double number(protocol::SExpr e, std::size_t i) const {
    std::string atom(e.child(i).atom());
    if (auto it = defs.find(atom); it != defs.end()) atom = it->second;
    return std::stod(atom);
  }
  // The call `method` of the first node of class `cls`; invalid when absent.
  protocol::SExpr call(const std::string& cls, std::string_view method) const {
    auto it = nodes.find(cls);
    return it == nodes.end() ? protocol::SExpr{} : it->second.front().find(method);
  }
  double arg(const std::string& cls, std::string_view method, std::size_t i = 1) const {
    const protocol::SExpr c = call(cls, method);
    EXPECT_TRUE(c.valid()) << cls << " has no (" << method << " ...)";
    return c.valid() ? number(c, i) : -1.0;
  }
};

void collect(Scene& scene, protocol::SExpr e, const std::string& parent) {
  if (!e.isList()) return;
  if (e.head() == "def") {
    scene.defs[std::string(e.child(1).atom())] = std::string(e.child(2).atom());
    return;
  }
  std::string here = parent;
  if (e.head() == "nd") {
    here = std::string(e.child(1).atom());
    scene.nodes[here].push_back(e);
    scene.parentOf.emplace(here, parent);
    if (const auto n = e.find("setName"); n.valid()) scene.nameOf[here] = n.child(1).atom();
  }
  for (protocol::SExpr child : e) collect(scene, child, here);
}

// The scene node that serves each effector the embedded server accepts; the variant visit makes
// a new effector fail to compile here until it has a node.
std::string nodeFor(const protocol::Effector& e) {
  struct {
    std::string operator()(const protocol::SceneCommand&) { return "AgentAspect"; }
    std::string operator()(const protocol::InitCommand&) { return "SingleMatInitEffector"; }
    std::string operator()(const protocol::BeamCommand&) { return "BeamEffector"; }
    std::string operator()(const protocol::DriveCommand&) { return "DriveEffector"; }
    std::string operator()(const protocol::KickCommand&) { return "KickEffector"; }
    std::string operator()(const protocol::PanTiltCommand&) { return "PanTiltEffector"; }
    std::string operator()(const protocol::SayCommand&) { return "SayEffector"; }
    std::string operator()(const protocol::CatchCommand&) { return "CatchEffector"; }
    std::string operator()(const protocol::SynCommand&) { return "AgentSyncEffector"; }
    // Nao hinges: the sphere body has none, and the embedded server only counts them.
    std::string operator()(const protocol::JointCommand&) { return ""; }
  } visitor;
  return std::visit(visitor, e);
}

class SceneFile : public ::testing::Test {
 protected:
  void SetUp() override {
    text_ = withoutComments(readFile(std::string(SCORPIUS_ASSET_DIR) + "/" + profile_.body.scene));
    ASSERT_FALSE(text_.empty()) << profile_.body.scene;
    auto tree = protocol::parseSExpr(text_, {"sphere-agent.rsg"});
    ASSERT_TRUE(tree.ok()) << tree.error().message;
    tree_ = std::move(tree).value();
    for (protocol::SExpr e : tree_.root()) collect(scene_, e, "");
  }
  ServerProfile profile_ = testing::profileNamed("rcssserver3d-0.7.3-sphere");
  std::string text_;
  protocol::SExprTree tree_;
  Scene scene_;
};

TEST_F(SceneFile, HasTheRsgHeaderAndOneAgentAspect) {
  const protocol::SExpr header = tree_.root().child(0);
  EXPECT_EQ(header.head(), "RSG");
  EXPECT_EQ(header.number(1), 0);
  EXPECT_EQ(header.number(2), 1);
  ASSERT_EQ(scene_.nodes["AgentAspect"].size(), 1u);
}

TEST_F(SceneFile, EveryEffectorAndPerceptorOfTheEmbeddedServerHasItsNode) {
  const std::vector<protocol::Effector> offered = {
      protocol::SceneCommand{}, protocol::InitCommand{},  protocol::BeamCommand{},
      protocol::DriveCommand{}, protocol::KickCommand{},  protocol::PanTiltCommand{},
      protocol::SayCommand{},   protocol::CatchCommand{}, protocol::SynCommand{}};
  EXPECT_EQ(offered.size() + 1, std::variant_size_v<protocol::Effector>);  // + Nao joints
  for (const auto& e : offered) {
    const std::string node = nodeFor(e);
    EXPECT_EQ(scene_.nodes.count(node), 1u) << "missing effector node " << node;
  }
  // time, GS, hear, AgentState, See: the perceptors of the embedded server (perceptors.h).
  for (const char* p : {"TimePerceptor", "GameStatePerceptor", "HearPerceptor",
                        "AgentStatePerceptor", "RestrictedVisionPerceptor"}) {
    EXPECT_EQ(scene_.nodes.count(p), 1u) << "missing perceptor node " << p;
  }
  // GS and hear read the AgentState they sit under (as in the Nao's scene).
  EXPECT_EQ(scene_.parentOf["GameStatePerceptor"], "AgentState");
  EXPECT_EQ(scene_.parentOf["HearPerceptor"], "AgentState");
  // Without a robot type the 0.7.3 server crashes in InsertRobotType (section 5.1).
  EXPECT_EQ(scene_.arg("AgentState", "setRobotType"), 0);
  for (const char* n : {"RigidBody", "SphereCollider"}) {
    EXPECT_EQ(scene_.parentOf[n], "AgentAspect") << n;
  }
  EXPECT_EQ(scene_.nameOf["RigidBody"], "physics");
  EXPECT_EQ(scene_.nameOf["SphereCollider"], "geometry");
}

TEST_F(SceneFile, BodyAgreesWithTheProfileAndTheMeasuredSphere) {
  const BodyProfile& b = profile_.body;
  EXPECT_DOUBLE_EQ(scene_.arg("SphereCollider", "setRadius"), b.radius_m);
  EXPECT_DOUBLE_EQ(scene_.arg("Sphere", "setRadius"), b.radius_m);
  EXPECT_DOUBLE_EQ(scene_.arg("RigidBody", "setSphereTotal", 1), b.mass_kg);
  EXPECT_DOUBLE_EQ(scene_.arg("RigidBody", "setSphereTotal", 2), b.radius_m);
  EXPECT_DOUBLE_EQ(scene_.arg("DragController", "setLinearDrag"), b.linearDrag_Nspm);
  EXPECT_DOUBLE_EQ(scene_.arg("DragController", "setAngularDrag"), b.angularDrag_Nmsprad);
  // The measured body: 0.22 m, 75 kg, drag 12 (section 5.5.1); the real capture shows its mesh
  // as a StdUnitSphere scaled 0.22 (fixtures README section 5).
  EXPECT_DOUBLE_EQ(b.radius_m, 0.22);
  EXPECT_DOUBLE_EQ(b.mass_kg, 75);
  const std::string capture =
      readFile(std::string(SCORPIUS_FIXTURE_DIR) + "/rcssserver3d-sphere-kicks-monitor.txt");
  EXPECT_NE(capture.find("(load StdUnitSphere) (sSc 0.22 0.22 0.22)"), std::string::npos);
  // The embedded server's body has the same size and mass.
  EXPECT_DOUBLE_EQ(defaultSimParams().agent.radius_m, b.radius_m);
  EXPECT_DOUBLE_EQ(defaultSimParams().agent.mass_kg, b.mass_kg);
}

TEST_F(SceneFile, TeamMaterialsAreTheOnesAMonitorReads) {
  // SingleMatInitEffector paints the SingleMatNode under the node named "body" on (init ...).
  EXPECT_EQ(scene_.parentOf["Sphere"], "Transform");
  EXPECT_EQ(scene_.nameOf["Transform"], "body");
  EXPECT_EQ(scene_.call("Sphere", "setMaterial").child(1).atom(), "matGrey");
  EXPECT_EQ(profile_.body.materialLeft, "matLeft");
  EXPECT_EQ(profile_.body.materialRight, "matRight");
  // Those are the side materials of a real 0.7.3 scene (Nao torsos in the monitor sample).
  const std::string sample =
      readFile(std::string(SCORPIUS_FIXTURE_DIR) + "/rcssserver3d-monitor-sample.txt");
  EXPECT_NE(sample.find(profile_.body.materialLeft), std::string::npos);
  EXPECT_NE(sample.find(profile_.body.materialRight), std::string::npos);
  // The embedded profile names the same scene and body.
  const ServerProfile embedded = testing::profileNamed("embedded");
  EXPECT_EQ(embedded.body.scene, profile_.body.scene);
  EXPECT_DOUBLE_EQ(embedded.body.radius_m, profile_.body.radius_m);
}

TEST_F(SceneFile, EffectorSettingsAgreeWithTheStockProfile) {
  const KickProfile& k = profile_.kick;
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setKickMargin"), k.margin_m);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setForceFactor"), k.forcePerPower_N);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setTorqueFactor"), k.torqueFactor);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setSteps"), k.steps);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setMaxPower"), k.maxPower);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setAngleRange", 1), k.minElevation_deg);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setAngleRange", 2), k.maxElevation_deg);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setNoiseParams", 1), k.powerSigma);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setNoiseParams", 2), k.directionSigma_rad);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setNoiseParams", 3), k.elevationSigmaEnd_deg);
  EXPECT_DOUBLE_EQ(scene_.arg("KickEffector", "setNoiseParams", 4), k.elevationSigmaMid_deg);

  const DriveProfile& d = profile_.drive;
  EXPECT_DOUBLE_EQ(scene_.arg("DriveEffector", "setMaxPower"), d.maxPower);
  EXPECT_DOUBLE_EQ(scene_.arg("DriveEffector", "setSigma"), d.sigma);
  // Battery per power unit and step = force factor / consumption (section 5.5.4).
  const double perStep =
      scene_.arg("DriveEffector", "setForceFactor") / scene_.arg("DriveEffector", "setConsumption");
  EXPECT_NEAR(perStep, d.batteryPerPowerStep, 1e-3 * d.batteryPerPowerStep);

  EXPECT_DOUBLE_EQ(scene_.arg("CatchEffector", "setCatchMargin"), profile_.catching.margin_m);

  const PanTiltProfile& t = profile_.panTilt;
  EXPECT_DOUBLE_EQ(scene_.arg("PanTiltEffector", "setMaxPanAngleDelta"), t.maxDeltaPan_deg);
  EXPECT_DOUBLE_EQ(scene_.arg("PanTiltEffector", "setMaxTiltAngleDelta"), t.maxDeltaTilt_deg);
  EXPECT_DOUBLE_EQ(scene_.arg("PanTiltEffector", "setSigma"), t.sigma_deg);
}

TEST_F(SceneFile, VisionIsTheStaticPanTiltCameraOfTheProfile) {
  const VisionProfile& v = profile_.vision;
  const std::string rv = "RestrictedVisionPerceptor";
  EXPECT_DOUBLE_EQ(scene_.arg(rv, "setViewCones", 1), v.halfAngleH_deg);
  EXPECT_DOUBLE_EQ(scene_.arg(rv, "setViewCones", 2), v.halfAngleV_deg);
  EXPECT_EQ(scene_.call(rv, "setStaticSenseAxis").child(1).atom(), "true");
  EXPECT_EQ(scene_.call(rv, "addNoise").child(1).atom(), v.noise ? "true" : "false");
  EXPECT_EQ(scene_.call(rv, "setSenseMyPos").child(1).atom(), v.senseMyPos ? "true" : "false");
  EXPECT_DOUBLE_EQ(scene_.arg(rv, "setPanRange", 1), profile_.panTilt.panMin_deg);
  EXPECT_DOUBLE_EQ(scene_.arg(rv, "setPanRange", 2), profile_.panTilt.panMax_deg);
  EXPECT_DOUBLE_EQ(scene_.arg(rv, "setTiltRange", 1), profile_.panTilt.tiltMin_deg);
  EXPECT_DOUBLE_EQ(scene_.arg(rv, "setTiltRange", 2), profile_.panTilt.tiltMax_deg);
  // No setInterval: the perceptor's default, every cycle, as the profile says.
  EXPECT_FALSE(scene_.call(rv, "setInterval").valid());
  EXPECT_EQ(v.intervalCycles, 1);
  // No ObjectState in the body, so a stock server lists no other spheres (section 5.5.7).
  EXPECT_EQ(scene_.nodes.count("ObjectState"), 0u);
  EXPECT_FALSE(v.seePlayers);
}

}  // namespace
}  // namespace scorpius::sim
