// The encoder against the real server's output (fixture messages 0-11 byte for byte) and
// against our decoder (a moving sphere-agent match decodes back to the state we encoded).
#include "protocol/monitor_encoder.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "fixture_replay.h"
#include "protocol/sexpr.h"

namespace scorpius::protocol {
namespace {

const MonitorCapture& sample() {
  static const MonitorCapture c = [] {
    auto r = readMonitorCapture(test::fixturePath("rcssserver3d-monitor-sample.txt"));
    return r.ok() ? std::move(*r) : MonitorCapture{};
  }();
  return c;
}

MonitorScene emptyField() {
  MonitorScene s;
  s.ball = Eigen::Translation3d(0, 0, 0.0402764);  // resting height in fixture message 0
  return s;
}

std::set<std::string> predicateNames(std::string_view payload) {
  auto tree = parseSExpr(payload);
  std::set<std::string> names;
  if (!tree) return names;
  for (SExpr p : tree->root().child(0)) names.emplace(p.head());
  return names;
}

TEST(MonitorEncoder, EmptyFieldIsTheRealServersStreamByteForByte) {
  MonitorEncoder enc;
  const MonitorScene scene = emptyField();
  for (std::size_t i = 0; i < 12; ++i) {
    const std::string ours(enc.encode(scene));
    EXPECT_EQ(enc.lastWasFull(), i == 0);
    EXPECT_EQ(ours, sample().messages.at(i).payload) << "message " << i;
  }
}

TEST(MonitorEncoder, FullStateHasTheFixturesShapeAndPredicates) {
  MonitorEncoder enc;
  const std::string ours(enc.encode(emptyField()));
  MonitorDecoder d;
  ASSERT_TRUE(d.decode(ours).ok());
  EXPECT_EQ(d.scene().topLevelCount(), 36u);
  EXPECT_EQ(predicateNames(ours), predicateNames(sample().messages.at(0).payload));
  EXPECT_EQ(predicateNames(ours).size(), 23u);
}

// A seeded sphere-agent match: agents join, get sides, move; the ball rolls; the game state
// changes now and then.
class SphereMatch {
 public:
  explicit SphereMatch(unsigned seed) : rng_(seed) {
    scene_.game.teamLeft = "SphL";
    scene_.game.teamRight = "SphR";
  }
  MonitorScene& step(int k) {
    scene_.simTime_s = 0.02 * k;
    if (k == 5) scene_.spheres.push_back({PlayerId{}, pose(0, -1), 0.22});
    if (k == 8) scene_.spheres[0].id = PlayerId{Side::Left, 1};
    if (k == 12) scene_.spheres.push_back({PlayerId{Side::Right, 1}, pose(5, 5), 0.22});
    if (k == 15) scene_.spheres.push_back({PlayerId{Side::Left, 2}, pose(-3, 9), 0.22});
    if (k == 30) scene_.game.playMode = PlayMode::KickOffLeft;
    if (k >= 30) scene_.game.time_s = 0.02 * (k - 29);
    if (k == 60) scene_.game.playMode = PlayMode::PlayOn;
    if (k == 90) scene_.game.scoreLeft = 1;
    if (k == 100) scene_.foul = FoulEvent{1, 4, Side::Right, 1, 0};
    if (k == 101) scene_.foul.reset();
    std::normal_distribution<double> n(0.0, 0.01);
    for (auto& s : scene_.spheres) {
      s.pose.translation() += Eigen::Vector3d(n(rng_), n(rng_), 0);
      s.pose.rotate(Eigen::AngleAxisd(n(rng_), Eigen::Vector3d::UnitZ()));
    }
    scene_.ball.translation() += Eigen::Vector3d(0.007, -0.003, 0);
    return scene_;
  }

 private:
  static Eigen::Isometry3d pose(double x, double y) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, y, 0.22));
  }
  std::mt19937 rng_;
  MonitorScene scene_;
};

TEST(MonitorEncoder, DecodingGivesBackTheEncodedMatch) {
  SphereMatch match(42);
  MonitorEncoder enc;
  MonitorDecoder dec;
  std::size_t fulls = 0;
  for (int k = 0; k < 150; ++k) {
    const MonitorScene& truth = match.step(k);
    ASSERT_TRUE(dec.decode(enc.encode(truth)).ok()) << "step " << k;
    fulls += enc.lastWasFull();
    const Frame f = dec.frame();
    // Deltas resend an SLT only after a 0.005 change; full states are exact to 6 digits.
    const double tol = enc.lastWasFull() ? 1e-4 : 0.005 + 1e-4;
    EXPECT_LT((f.ball.pos_m - truth.ball.translation()).cwiseAbs().maxCoeff(), tol) << k;
    ASSERT_EQ(f.players.size(), truth.spheres.size()) << "step " << k;
    for (std::size_t i = 0; i < f.players.size(); ++i) {
      const Player& p = f.players[i];
      EXPECT_EQ(p.kind, BodyKind::Sphere);
      EXPECT_EQ(p.id, truth.spheres[i].id) << "step " << k;
      EXPECT_NEAR(p.radius_m, 0.22, 1e-6);
      EXPECT_LT((p.pos_m - truth.spheres[i].pose.translation()).cwiseAbs().maxCoeff(), tol);
    }
    EXPECT_EQ(f.game.playMode, truth.game.playMode) << "step " << k;
    EXPECT_EQ(f.game.scoreLeft, truth.game.scoreLeft);
    EXPECT_EQ(f.game.teamLeft, "SphL");
    EXPECT_EQ(f.game.teamRight, "SphR");
    EXPECT_NEAR(f.game.time_s, truth.game.time_s, 1e-5);
  }
  // First message, the join (container then side), two more joins: five full states.
  EXPECT_EQ(fulls, 5u);
  ASSERT_TRUE(dec.state().lastFoul.has_value());
  EXPECT_EQ(dec.state().lastFoul->side, Side::Right);
  EXPECT_EQ(dec.state().lastFoul->type, 4);
}

TEST(MonitorEncoder, DeltasCarryOnlyChangesAndHonourTheHysteresis) {
  MonitorEncoder enc;
  MonitorScene s = emptyField();
  s.spheres.push_back(
      {PlayerId{Side::Left, 3}, Eigen::Isometry3d(Eigen::Translation3d(1, 2, 0.22)), 0.22});
  const std::string full(enc.encode(s));
  EXPECT_NE(full.find("(resetMaterials matNum3 matLeft)"), std::string::npos);
  const std::string first(enc.encode(s));
  EXPECT_NE(first.find("(nd StaticMesh (setVisible 1))"), std::string::npos);
  EXPECT_NE(first.find("(nd SMN (setVisible 0))"), std::string::npos);
  s.ball.translation().x() += 0.004;  // under the threshold: no SLT
  const std::string small(enc.encode(s));
  EXPECT_EQ(small.find("SLT"), std::string::npos);
  EXPECT_EQ(small.find("setVisible"), std::string::npos);
  s.ball.translation().x() += 0.002;  // 0.006 from what was sent
  s.game.playMode = PlayMode::PlayOn;
  const std::string moved(enc.encode(s));
  EXPECT_EQ(moved.rfind("((time 0)(play_mode 3))(RDS 0 1)(", 0), 0u) << moved.substr(0, 60);
  EXPECT_NE(moved.find("(nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0.006 0 0.0402764 1)(nd StaticMesh))"),
            std::string::npos);
  const std::string again(enc.encode(s));
  EXPECT_EQ(again.find("play_mode"), std::string::npos);
  EXPECT_EQ(again.find("SLT"), std::string::npos);
  enc.requestFullState();
  EXPECT_EQ(std::string(enc.encode(s)).substr(0, 14), "((FieldLength ");
}

TEST(MonitorEncoder, PeriodicFullStatesLikeTheServersLogger) {
  MonitorEncoder enc({.fullStateInterval_s = 3.0});
  MonitorScene s = emptyField();
  std::vector<int> fulls;
  for (int k = 0; k < 50; ++k) {
    s.simTime_s = 0.2 * k;  // sparkmonitor.log step
    enc.encode(s);
    if (enc.lastWasFull()) fulls.push_back(k);
  }
  // "more than 3 s since the last full state": 16 records apart, as records 0 and 16 of the
  // real log (fixtures README section 2.3).
  EXPECT_EQ(fulls, (std::vector<int>{0, 16, 32, 48}));
}

TEST(MonitorEncoder, EmbeddedServerLogReplaysThroughTheLogReader) {
  const auto dir = std::filesystem::path(SCORPIUS_BINARY_DIR) / "test-scratch" / "protocol";
  std::filesystem::create_directories(dir);
  const auto path = dir / "embedded.log.gz";
  SphereMatch match(3);
  MonitorEncoder enc({.fullStateInterval_s = 3.0});
  auto writer = SparkMonitorLogWriter::create(path, true);
  ASSERT_TRUE(writer.ok());
  for (int k = 0; k < 120; ++k) ASSERT_TRUE(writer->write(enc.encode(match.step(k))).ok());
  ASSERT_TRUE(writer->close().ok());
  const test::Replay r = test::replayLog(path.string());
  EXPECT_TRUE(r.errors.empty());
  ASSERT_EQ(r.snapshots.size(), 120u);
  EXPECT_EQ(r.snapshots.back().frame.players.size(), 3u);
  EXPECT_EQ(r.snapshots.back().frame.game.playMode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace scorpius::protocol
