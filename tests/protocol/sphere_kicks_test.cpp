// The real monitor stream of three sphere agents and seven kicks (fixtures/README.md section 5).
#include <gtest/gtest.h>

#include <cmath>

#include "fixture_replay.h"

namespace scorpius::protocol {
namespace {

using test::Replay;
using test::Snapshot;

class SphereKicks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    replay_ = new Replay(test::replayCapture("rcssserver3d-sphere-kicks-monitor.txt"));
  }
  static void TearDownTestSuite() {
    delete replay_;
    replay_ = nullptr;
  }
  static Replay* replay_;
};
Replay* SphereKicks::replay_ = nullptr;

bool atKickSpot(const Eigen::Vector3d& p) {  // (ball (pos -11.78 -4 0.042)) before each kick
  return std::hypot(p.x() + 11.78, p.y() + 4.0) < 0.002;
}

// Peak horizontal ball speed of each kick: the trainer puts the ball on the spot, SphL 1 kicks
// it, and the kick pushes for 10 steps (0.2 s), so the peak comes within a dozen messages.
std::vector<double> kickSpeeds(const std::vector<Snapshot>& s) {
  std::vector<double> speeds;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (!atKickSpot(s[i].frame.ball.pos_m) || atKickSpot(s[i - 1].frame.ball.pos_m)) continue;
    std::size_t onset = i;
    while (onset + 1 < s.size() && atKickSpot(s[onset + 1].frame.ball.pos_m)) ++onset;
    double peak = 0.0;
    for (std::size_t k = onset + 1; k < s.size() && k <= onset + 12; ++k) {
      const double dt = s[k].frame.game.time_s - s[k - 1].frame.game.time_s;
      if (dt <= 0.0) continue;
      const Eigen::Vector3d d = s[k].frame.ball.pos_m - s[k - 1].frame.ball.pos_m;
      peak = std::max(peak, d.head<2>().norm() / dt);
    }
    speeds.push_back(peak);
    i = onset;
  }
  return speeds;
}

TEST_F(SphereKicks, ThreeSphereAgentsAndABall) {
  EXPECT_TRUE(replay_->errors.empty()) << replay_->errors.front();
  ASSERT_EQ(replay_->snapshots.size(), 863u);
  std::size_t full = 0;
  for (const auto& s : replay_->snapshots) full += s.kind == MonitorMessageKind::Full;
  EXPECT_EQ(full, 5u);
  const Frame& last = replay_->snapshots.back().frame;
  ASSERT_EQ(last.players.size(), 3u);
  for (const Player& p : last.players) {
    EXPECT_EQ(p.kind, BodyKind::Sphere);
    EXPECT_NEAR(p.radius_m, 0.22, 1e-6);
    EXPECT_EQ(p.id.side, Side::Unknown);  // a stock server's spheres carry no team material
    EXPECT_TRUE(p.parts.empty());
  }
  // Trainer placements: SphL 1 at (-12, -4), SphR 1 at (12, 8), SphL 2 at (-3, 9), z 0.22.
  EXPECT_NEAR(last.players[0].pos_m.x(), -12.0, 0.01);
  EXPECT_NEAR(last.players[0].pos_m.y(), -4.0, 0.01);
  EXPECT_NEAR(last.players[1].pos_m.x(), 12.0, 0.01);
  EXPECT_NEAR(last.players[2].pos_m.y(), 9.0, 0.01);
  EXPECT_NEAR(last.players[2].pos_m.z(), 0.22, 0.01);
}

TEST_F(SphereKicks, PositionsStayFinite) {
  for (const auto& s : replay_->snapshots) {
    EXPECT_TRUE(s.frame.ball.pos_m.allFinite());
    for (const Player& p : s.frame.players) EXPECT_TRUE(p.pos_m.allFinite());
  }
}

TEST_F(SphereKicks, BallSpeedAfterEachKickGrowsWithPower) {
  const std::vector<double> powers = {1, 2, 5, 10, 20, 50, 100};
  const std::vector<double> speeds = kickSpeeds(replay_->snapshots);
  ASSERT_EQ(speeds.size(), powers.size());
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (k > 0) {
      EXPECT_GT(speeds[k], speeds[k - 1]) << "kick " << k;
    }
    // About 4.8 m/s per power unit on this server (simspark-protocols.md section 5.5.3).
    EXPECT_GT(speeds[k] / powers[k], 3.0) << "kick " << k << " speed " << speeds[k];
    EXPECT_LT(speeds[k] / powers[k], 6.5) << "kick " << k << " speed " << speeds[k];
  }
}

}  // namespace
}  // namespace scorpius::protocol
